// The grading outputs but the HTML page: grades.csv, Moodle's grading
// worksheet, junit.xml, results.json and Gradescope's results.json, as text
// (see class_outputs.hpp); report.html is grade/class_report_html.cpp. Every
// text a student controls is made valid UTF-8 and escaped for the format it
// goes into (grade/output_text.hpp).
#include "grade/class_outputs.hpp"
#include "grade/output_text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <string_view>
#include <utility>

namespace lightlab {

using namespace output_text;

// --- A student's steps ----------------------------------------------------

namespace output_text {

Cell cell_of(const StepResult& step) {
    if (!step.failure.empty()) return Cell::Error;
    switch (step.state()) {
        case StepResult::State::Passed: return Cell::Pass;
        case StepResult::State::Failed: return Cell::Fail;
        case StepResult::State::Waiting: return Cell::Waiting;
        case StepResult::State::NotApplicable: return Cell::NotApplicable;
    }
    return Cell::Fail;
}

const StepResult* step_of(const Exercise& exercise, const StudentResult& student, std::size_t index) {
    if (!student.graded || index >= exercise.steps.size()) return nullptr;
    const std::vector<StepResult>& steps = student.report.steps;
    const std::string& id = exercise.steps[index].id;
    if (index < steps.size() && steps[index].id == id) return &steps[index];
    for (const StepResult& s : steps)
        if (s.id == id) return &s;
    return nullptr;
}

std::string log_line(const ShaderMessage& m, Language language) {
    return m.file + (m.line > 0 ? ":" + std::to_string(m.line) : "") + ": " + log_message_text(m.message, language);
}

std::string log_text(const std::vector<ShaderMessage>& log, Language language) {
    std::string out;
    for (const ShaderMessage& m : log) out += log_line(m, language) + "\n";
    return out;
}

std::string graded_problem(const Exercise& exercise, const StudentResult& student, Language language) {
    for (std::size_t i = 0; i < exercise.steps.size(); ++i)
        if (const StepResult* step = step_of(exercise, student, i); step && cell_of(*step) == Cell::Error)
            return step_message(exercise, *step, language);
    return "";
}

std::string score_text(double score, Language language) {
    std::string out = format_score(score);
    if (hungarian(language)) std::replace(out.begin(), out.end(), '.', ',');
    return out;
}

std::string display_name(const StudentResult& student) {
    const std::string& name = student.name.empty() ? student.folder : student.name;
    return student.id.empty() ? name : name + " (" + student.id + ")";
}

}  // namespace output_text

namespace {

const char* cell_name(Cell cell) {
    switch (cell) {
        case Cell::Empty: return "";
        case Cell::Pass: return "pass";
        case Cell::Fail: return "fail";
        case Cell::Waiting: return "waiting";
        case Cell::NotApplicable: return "n/a";
        case Cell::Error: return "error";
    }
    return "";
}

Cell student_cell(const Exercise& exercise, const StudentResult& student, std::size_t index) {
    const StepResult* step = step_of(exercise, student, index);
    return step ? cell_of(*step) : Cell::Empty;
}

// The mistakes the judged failed steps look like, as (step, mistake) ids.
std::vector<std::pair<std::string, std::string>> student_mistakes(const Exercise& exercise, const StudentResult& student) {
    std::vector<std::pair<std::string, std::string>> out;
    for (std::size_t i = 0; i < exercise.steps.size(); ++i)
        if (const StepResult* step = step_of(exercise, student, i); step && cell_of(*step) == Cell::Fail)
            for (std::size_t m : step->mistakes)
                if (m < exercise.mistakes.size()) out.emplace_back(step->id, exercise.mistakes[m].id);
    return out;
}

}  // namespace

const char* step_cell(const StepResult& step) { return cell_name(cell_of(step)); }

std::string format_score(double score) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", score);  // points are a teacher's scale: halves, quarters, thirds
    std::string out = buf;
    out.erase(out.find_last_not_of('0') + 1);
    if (!out.empty() && out.back() == '.') out.pop_back();
    return out == "-0" ? "0" : out;
}

// --- The summary ----------------------------------------------------------

ClassSummary summarize(const Exercise& exercise, const ClassResults& results) {
    ClassSummary out;
    for (const ExerciseStep& step : exercise.steps) out.steps.push_back({step.id});
    std::map<std::string, int> counts;
    for (const StudentResult& student : results.students) {
        if (!student.graded) {
            ++out.not_graded;
            continue;
        }
        ++out.graded;
        for (std::size_t i = 0; i < exercise.steps.size(); ++i) {
            StepSummary& s = out.steps[i];
            switch (student_cell(exercise, student, i)) {
                case Cell::Pass: ++s.passed; break;
                case Cell::Fail: ++s.failed; break;
                case Cell::Waiting: ++s.waiting; break;
                case Cell::NotApplicable: ++s.not_applicable; break;
                case Cell::Error: ++s.error; break;
                case Cell::Empty: break;
            }
        }
        std::set<std::string> seen;  // a student counts once per mistake
        for (const auto& [step, mistake] : student_mistakes(exercise, student))
            if (seen.insert(mistake).second) ++counts[mistake];
    }
    for (const auto& [id, count] : counts) out.mistakes.push_back({id, count});
    std::stable_sort(out.mistakes.begin(), out.mistakes.end(),  // the map gave them by id
                     [](const MistakeCount& a, const MistakeCount& b) { return a.count > b.count; });
    return out;
}

// --- grades.csv -----------------------------------------------------------

namespace {

// "Participant 123456": how Moodle's grading worksheet names a student in
// its "Identifier" column, which its upload matches on (Moodle strips its
// word "Participant " and looks the number up); empty without an id.
std::string participant(const std::string& id) { return id.empty() ? "" : "Participant " + id; }

}  // namespace

std::string grades_csv(const Exercise& exercise, const ClassResults& results) {
    std::vector<std::string> header{"name", "id", "identifier", "folder", "score", "max", "status"};
    for (const ExerciseStep& step : exercise.steps) header.push_back(step.id);
    header.insert(header.end(), {"mistakes", "problem"});
    std::string out = csv_row(header);
    const std::string max = format_score(max_score(exercise));
    for (const StudentResult& student : results.students) {
        std::vector<std::string> fields{spreadsheet_safe(student.name),
                                        student.id,
                                        participant(student.id),
                                        spreadsheet_safe(student.folder),
                                        format_score(student_score(exercise, student)),
                                        max,
                                        student.graded ? "graded" : "not graded"};
        for (std::size_t i = 0; i < exercise.steps.size(); ++i) fields.push_back(cell_name(student_cell(exercise, student, i)));
        std::string mistakes;
        for (const auto& [step, mistake] : student_mistakes(exercise, student))
            mistakes += (mistakes.empty() ? "" : "; ") + step + ":" + mistake;
        fields.push_back(mistakes);
        fields.push_back(spreadsheet_safe(student.graded ? graded_problem(exercise, student, results.language) : student.problem));
        out += csv_row(fields);
    }
    return out;
}

// --- Moodle's grading worksheet -------------------------------------------

namespace {

// "failed ambient (no_ambient), specular": `word`, then the steps in `cell`,
// a failed one with the mistakes it looks like; empty when there are none.
std::string steps_in(const Exercise& exercise, const StudentResult& student, Cell cell, const char* word) {
    std::string out;
    for (std::size_t i = 0; i < exercise.steps.size(); ++i) {
        const StepResult* step = step_of(exercise, student, i);
        if (!step || cell_of(*step) != cell) continue;
        std::string mistakes;
        for (std::size_t m : step->mistakes)
            if (cell == Cell::Fail && m < exercise.mistakes.size())
                mistakes += (mistakes.empty() ? "" : ", ") + exercise.mistakes[m].id;
        out += (out.empty() ? std::string(word) + " " : ", ") + step->id + (mistakes.empty() ? "" : " (" + mistakes + ")");
    }
    return out;
}

// The line a student reads in Moodle: "7/10: failed ambient (no_ambient),
// specular; waiting together"; the reason when the shaders did not build
// or finish (every step is an error then), the problem when not graded.
std::string feedback_line(const Exercise& exercise, const StudentResult& student, Language language) {
    const bool hu = hungarian(language);
    if (!student.graded) return (hu ? "Nincs értékelve: " : "Not graded: ") + student.problem;
    const std::string score =
        score_text(student_score(exercise, student), language) + "/" + score_text(max_score(exercise), language) + ": ";
    if (!student.report.compiled || !student.report.finished) return score + graded_problem(exercise, student, language);
    std::string steps;
    for (const auto& [cell, word] : {std::pair{Cell::Fail, hu ? "hibás" : "failed"},
                                     std::pair{Cell::Error, hu ? "nem értékelt" : "not judged"},
                                     std::pair{Cell::Waiting, hu ? "vár" : "waiting"}})
        if (const std::string list = steps_in(exercise, student, cell, word); !list.empty())
            steps += (steps.empty() ? "" : "; ") + list;
    return score + (steps.empty() ? (hu ? "minden lépés kész" : "every step passes") : steps);
}

}  // namespace

std::string moodle_worksheet_csv(const Exercise& exercise, const ClassResults& results) {
    std::string out = csv_row({"Identifier", "Full name", "Grade", "Maximum Grade", "Last modified (grade)", "Feedback comments"});
    const std::string max = format_score(max_score(exercise));
    for (const StudentResult& student : results.students) {
        if (student.id.empty()) continue;  // no participant number: Moodle could not match the row
        const std::string& name = student.name.empty() ? student.folder : student.name;
        // "Last modified (grade)" is the worksheet's own column: Moodle
        // compares it with the time of the grade it holds and skips the row
        // when its grade is newer. Empty is older than any, so where Moodle
        // already holds grades the teacher ticks "Allow updating records that
        // have been modified more recently in Moodle than in the spreadsheet".
        // Moodle stores the comment as HTML (assignfeedback_comments: FORMAT_HTML):
        // escaped, a < in a file name stays text.
        out += csv_row({participant(student.id), spreadsheet_safe(name), format_score(student_score(exercise, student)), max,
                        "", escape_markup(feedback_line(exercise, student, results.language))});
    }
    return out;
}

// --- junit.xml ------------------------------------------------------------

namespace {

struct SuiteCounts {
    int tests = 0, failures = 0, errors = 0, skipped = 0;
    void add(const SuiteCounts& o) {
        tests += o.tests, failures += o.failures, errors += o.errors, skipped += o.skipped;
    }
    std::string attributes() const {
        return " tests=\"" + std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
               std::to_string(errors) + "\" skipped=\"" + std::to_string(skipped) + "\"";
    }
};

// A folder as one part of a dotted classname: letters (any script), digits,
// - and _ kept, everything else (dots, spaces, slashes) one _.
std::string classname_part(const std::string& folder) {
    std::string out;
    for (std::size_t at = 0; at < folder.size();) {
        const char32_t cp = next_code_point(folder, at);
        const bool keep = (cp >= 'a' && cp <= 'z') || (cp >= 'A' && cp <= 'Z') || (cp >= '0' && cp <= '9') || cp == '-' ||
                          cp == '_' || (cp >= 0xC0 && cp != 0xFFFD && !markup_forbidden(cp));
        if (keep) append_utf8(out, cp);
        else if (out.empty() || out.back() != '_') out += '_';
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    while (!out.empty() && out.front() == '_') out.erase(0, 1);
    return out.empty() ? "student" : out;
}

// The text under a wrong picture: the hint and what each mistake it looks like is.
std::string failure_text(const Exercise& exercise, const ExerciseStep& step, const StepResult& result, Language language) {
    std::string out;
    if (!step.hint.in(language).empty()) out += (hungarian(language) ? "Tipp: " : "Hint: ") + step.hint.in(language) + "\n";
    for (std::size_t m : result.mistakes)
        if (m < exercise.mistakes.size())
            out += exercise.mistakes[m].id + ": " + exercise.mistakes[m].explanation.in(language) + "\n";
    return out;
}

std::string junit_testcase(const Exercise& exercise, const CheckReport& report, const std::string& classname,
                           std::size_t index, const StepResult& result, Language language, SuiteCounts& counts) {
    const ExerciseStep& step = exercise.steps[index];
    const std::string message = attr(step_message(exercise, result, language));
    std::string out = "    <testcase classname=\"" + attr(classname) + "\" name=\"" +
                      attr(step.id + ": " + step.title.in(language)) + "\"";
    ++counts.tests;
    switch (cell_of(result)) {
        case Cell::Pass: return out + "/>\n";
        case Cell::Fail:
            ++counts.failures;
            return out + ">\n      <failure message=\"" + message + "\" type=\"wrong_picture\">" +
                   escape_markup(failure_text(exercise, step, result, language)) + "</failure>\n    </testcase>\n";
        case Cell::Error: {
            ++counts.errors;
            const bool timed_out = result.failure.rfind("the shaders did not finish", 0) == 0;
            const char* type = !report.compiled ? "build_error" : timed_out ? "timeout" : "check_error";
            return out + ">\n      <error message=\"" + message + "\" type=\"" + type + "\">" +
                   escape_markup(log_text(report.log, language)) + "</error>\n    </testcase>\n";
        }
        case Cell::Waiting:
        case Cell::NotApplicable:
        case Cell::Empty:
            ++counts.skipped;
            return out + ">\n      <skipped message=\"" + message + "\"/>\n    </testcase>\n";
    }
    return out + "/>\n";
}

// The lines a reader of the suite may want beside the cases: the folder,
// the files checked, the notes and the compile warnings.
std::string suite_system_out(const StudentResult& student, Language language) {
    std::string out = "folder: " + student.folder + "\n";
    for (const CheckedFile& f : student.files) out += "checked: " + f.path + " sha256 " + f.sha256 + "\n";
    for (const std::string& note : student.notes) out += "note: " + note + "\n";
    for (const ShaderMessage& w : student.report.warnings) out += "warning: " + log_line(w, language) + "\n";
    return "    <system-out>" + escape_markup(out) + "</system-out>\n";
}

std::string junit_suite(const Exercise& exercise, const StudentResult& student, Language language, SuiteCounts& total) {
    const std::string classname = exercise.name + "." + classname_part(student.folder);
    SuiteCounts counts;
    std::string cases;
    if (!student.graded) {
        ++counts.tests, ++counts.errors;
        std::string notes;
        for (const std::string& note : student.notes) notes += note + "\n";
        cases = "    <testcase classname=\"" + attr(classname) + "\" name=\"submission\">\n      <error message=\"" +
                attr(student.problem) + "\" type=\"not_graded\">" + escape_markup(notes) + "</error>\n    </testcase>\n";
    } else {
        for (std::size_t i = 0; i < exercise.steps.size(); ++i)
            if (const StepResult* step = step_of(exercise, student, i))
                cases += junit_testcase(exercise, student.report, classname, i, *step, language, counts);
    }
    total.add(counts);
    return "  <testsuite name=\"" + attr(display_name(student)) + "\"" + counts.attributes() + ">\n    <properties>\n" +
           "      <property name=\"score\" value=\"" + format_score(student_score(exercise, student)) + "\"/>\n" +
           "      <property name=\"max\" value=\"" + format_score(max_score(exercise)) + "\"/>\n    </properties>\n" + cases +
           suite_system_out(student, language) + "  </testsuite>\n";
}

std::string junit_document(const Exercise& exercise, const std::vector<const StudentResult*>& students, Language language) {
    SuiteCounts total;
    std::string suites;
    for (const StudentResult* s : students) suites += junit_suite(exercise, *s, language, total);
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"" + attr(exercise.name) + "\"" +
           total.attributes() + ">\n" + suites + "</testsuites>\n";
}

}  // namespace

std::string junit_xml(const Exercise& exercise, const ClassResults& results) {
    std::vector<const StudentResult*> students;
    for (const StudentResult& s : results.students) students.push_back(&s);
    return junit_document(exercise, students, results.language);
}

std::string junit_xml(const Exercise& exercise, const StudentResult& student) {
    return junit_document(exercise, {&student}, student.report.language);
}

// --- results.json ---------------------------------------------------------

namespace {

using ordered_json = nlohmann::ordered_json;

// nlohmann throws on invalid UTF-8 unless told: a folder name from an old
// zip may be Latin-1.
std::string dump(const ordered_json& j) { return j.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n"; }

ordered_json summary_json(const ClassSummary& summary) {
    ordered_json steps = ordered_json::array(), mistakes = ordered_json::array();
    for (const StepSummary& s : summary.steps)
        steps.push_back({{"id", s.id},
                         {"passed", s.passed},
                         {"failed", s.failed},
                         {"waiting", s.waiting},
                         {"not_applicable", s.not_applicable},
                         {"error", s.error}});
    for (const MistakeCount& m : summary.mistakes) mistakes.push_back({{"id", m.id}, {"count", m.count}});
    return {{"steps", steps}, {"mistakes", mistakes}, {"graded", summary.graded}, {"not_graded", summary.not_graded}};
}

ordered_json student_json(const Exercise& exercise, const StudentResult& student, Language language) {
    ordered_json files = ordered_json::array();
    for (const CheckedFile& f : student.files) files.push_back({{"path", f.path}, {"sha256", f.sha256}});
    ordered_json report = nullptr;
    if (student.graded) {
        CheckReport in_language = student.report;  // the whole file in the class's language
        in_language.language = language;
        report = ordered_json::parse(report_json(exercise, in_language));
    }
    return {{"name", student.name},
            {"id", student.id},
            {"folder", student.folder},
            {"graded", student.graded},
            {"problem", student.problem},
            {"notes", student.notes},
            {"files", files},
            {"score", student_score(exercise, student)},
            {"max_score", max_score(exercise)},
            {"report", report}};
}

}  // namespace

std::string results_json(const Exercise& exercise, const ClassResults& results) {
    ordered_json steps = ordered_json::array();
    for (const ExerciseStep& s : exercise.steps)
        steps.push_back({{"id", s.id}, {"title", s.title.in(results.language)}, {"points", s.points}});
    ordered_json students = ordered_json::array(), identical = ordered_json::array();
    ordered_json seconds = ordered_json::object();
    for (const StudentResult& s : results.students) {
        students.push_back(student_json(exercise, s, results.language));
        seconds[s.folder] = s.seconds;
    }
    for (const IdenticalGroup& group : results.identical) {
        ordered_json folders = ordered_json::array();
        for (std::size_t i : group.students)
            if (i < results.students.size()) folders.push_back(results.students[i].folder);
        identical.push_back(folders);
    }
    ordered_json out{
        {"version", 1},
        {"exercise",
         {{"id", exercise.name}, {"file", results.exercise_file}, {"max_score", max_score(exercise)}, {"steps", steps}}},
        {"lightlab_version", results.lightlab_version},
        {"gl_renderer", results.gl_renderer},
        {"language", language_code(results.language)},
        {"submissions", results.submissions},
        {"notes", results.notes},
        {"summary", summary_json(summarize(exercise, results))},
        {"students", students},
        {"identical", identical},
        {"timing", {{"seconds", results.seconds}, {"jobs", results.jobs}, {"students", seconds}}}};
    return dump(out);
}

// --- Gradescope's results.json --------------------------------------------

std::string gradescope_json(const Exercise& exercise, const StudentResult& student) {
    const Language language = student.report.language;
    const bool hu = hungarian(language);
    const double max = max_score(exercise);
    ordered_json tests = ordered_json::array();
    // Gradescope renders "output" as HTML-ish simple_format by default; the
    // compile log quotes the student's code, so everything is plain text.
    ordered_json out{{"score", 0.0}, {"output", ""}, {"output_format", "text"}, {"test_output_format", "text"},
                     {"test_name_format", "text"}};
    if (!student.graded) {
        std::string notes = student.problem;
        for (const std::string& note : student.notes) notes += "\n" + note;
        tests.push_back({{"name", "submission"}, {"score", 0.0}, {"max_score", max}, {"status", "failed"}, {"output", notes}});
        out["output"] = (hu ? "Nincs értékelve: " : "Not graded: ") + student.problem;
        out["tests"] = tests;
        return dump(out);
    }
    double total = 0.0;
    int passed = 0;
    for (std::size_t i = 0; i < exercise.steps.size(); ++i) {
        const StepResult* result = step_of(exercise, student, i);
        if (!result) continue;
        const ExerciseStep& step = exercise.steps[i];
        const Cell cell = cell_of(*result);
        const bool scores = cell == Cell::Pass || cell == Cell::NotApplicable;  // as report_score counts
        std::string output = step_message(exercise, *result, language);
        if (cell == Cell::Fail) output += "\n" + failure_text(exercise, step, *result, language);
        const double score = scores ? step.points : 0.0;
        total += score;
        passed += cell == Cell::Pass;
        tests.push_back({{"name", step.title.in(language)},
                         {"score", score},
                         {"max_score", step.points},
                         {"status", scores ? "passed" : "failed"},
                         {"output", output}});
    }
    const std::string n = std::to_string(exercise.steps.size());
    const std::string points = score_text(total, language), of = score_text(max, language);
    std::string line = hu ? std::to_string(passed) + " / " + n + " lépés kész: " + points + " / " + of + " pont"
                          : std::to_string(passed) + " of " + n + " steps pass: " + points + " of " + of + " points";
    // Every step fails alike when the shaders did not build: the log is what to read.
    if (!student.report.compiled) line += "\n" + log_text(student.report.log, language);
    else if (!student.report.finished) line += "\n" + graded_problem(exercise, student, language);
    out["score"] = total;
    out["output"] = line;
    out["tests"] = tests;
    return dump(out);
}

double student_score(const Exercise& exercise, const StudentResult& student) {
    return student.graded ? report_score(exercise, student.report) : 0.0;
}

}  // namespace lightlab
