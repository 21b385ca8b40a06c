// The grading outputs: grades.csv, junit.xml, results.json, report.html and
// Gradescope's results.json, as text (see class_outputs.hpp). Every text a
// student controls (names, folders, file paths, compile logs) is made valid
// UTF-8 and escaped for the format it goes into.
#include "grade/class_outputs.hpp"

#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <string_view>
#include <utility>

namespace lightlab {

namespace {

bool hungarian(Language l) { return l == Language::Hungarian; }
const char* language_code(Language l) { return hungarian(l) ? "hu" : "en"; }

// --- Text hygiene ---------------------------------------------------------

// The code point at `at`, moving `at` past it; U+FFFD for a byte that does
// not start a valid shortest-form sequence (that byte alone is consumed, so
// a Latin-1 or CP437 name from an old zip keeps its ASCII letters).
char32_t next_code_point(std::string_view text, std::size_t& at) {
    const unsigned char c = static_cast<unsigned char>(text[at]);
    if (c < 0x80) return ++at, c;
    std::size_t length = 0;
    char32_t cp = 0, least = 0;
    if ((c & 0xE0) == 0xC0) length = 2, cp = c & 0x1F, least = 0x80;
    else if ((c & 0xF0) == 0xE0) length = 3, cp = c & 0x0F, least = 0x800;
    else if ((c & 0xF8) == 0xF0) length = 4, cp = c & 0x07, least = 0x10000;
    else return ++at, 0xFFFD;
    if (text.size() - at < length) return ++at, 0xFFFD;
    for (std::size_t i = 1; i < length; ++i) {
        const unsigned char d = static_cast<unsigned char>(text[at + i]);
        if ((d & 0xC0) != 0x80) return ++at, 0xFFFD;
        cp = (cp << 6) | (d & 0x3F);
    }
    if (cp < least || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return ++at, 0xFFFD;
    at += length;
    return cp;
}

void append_utf8(std::string& out, char32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

// What XML 1.0 forbids (C0 controls but tab, LF, CR; U+FFFE, U+FFFF), and
// DEL and the C1 controls, which no name or message means and HTML calls
// parse errors.
bool markup_forbidden(char32_t cp) {
    return (cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r') || (cp >= 0x7F && cp <= 0x9F) || cp == 0xFFFE ||
           cp == 0xFFFF;
}

// Valid UTF-8: invalid bytes replaced by U+FFFD.
std::string valid_utf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t at = 0; at < text.size();) append_utf8(out, next_code_point(text, at));
    return out;
}

// Valid UTF-8 escaped for XML and HTML alike: &<>"' as references, the
// forbidden characters dropped; in an attribute, tab, LF and CR as
// references too (a parser would turn them into spaces).
std::string escape_markup(std::string_view text, bool attribute = false) {
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (std::size_t at = 0; at < text.size();) {
        const char32_t cp = next_code_point(text, at);
        if (markup_forbidden(cp)) continue;
        switch (cp) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            case '\t': out += attribute ? "&#9;" : "\t"; break;
            case '\n': out += attribute ? "&#10;" : "\n"; break;
            case '\r': out += attribute ? "&#13;" : "\r"; break;
            default: append_utf8(out, cp);
        }
    }
    return out;
}
std::string attr(std::string_view text) { return escape_markup(text, true); }

// A student's text in a CSV field: a leading = + - @ (or tab, CR) would
// make a spreadsheet read a name as a formula (CSV injection), so it gets
// a ' in front, as the spreadsheets' own escape; our own fields never start so.
std::string spreadsheet_safe(const std::string& text) {
    if (!text.empty() && std::string_view("=+-@\t\r").find(text[0]) != std::string_view::npos) return "'" + text;
    return text;
}

// RFC 4180: quoted when it holds a comma, a quote or a line break, quotes doubled.
std::string csv_field(std::string_view text) {
    const std::string clean = valid_utf8(text);
    if (clean.find_first_of(",\"\r\n") == std::string::npos) return clean;
    std::string out = "\"";
    for (char c : clean) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string base64(const std::string& bytes) {
    std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');  // EVP_EncodeBlock writes a NUL after
    const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                  reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()));
    out.resize(n < 0 ? 0 : static_cast<std::size_t>(n));
    return out;
}

// --- A student's steps ----------------------------------------------------

enum class Cell { Empty, Pass, Fail, Waiting, NotApplicable, Error };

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

// The result of the exercise's step `index` in a graded report: the report's
// steps are the exercise's in order (read_report_json checks it), found by
// id should one be missing. Null when not graded or not there.
const StepResult* step_of(const Exercise& exercise, const StudentResult& student, std::size_t index) {
    if (!student.graded || index >= exercise.steps.size()) return nullptr;
    const std::vector<StepResult>& steps = student.report.steps;
    const std::string& id = exercise.steps[index].id;
    if (index < steps.size() && steps[index].id == id) return &steps[index];
    for (const StepResult& s : steps)
        if (s.id == id) return &s;
    return nullptr;
}

Cell student_cell(const Exercise& exercise, const StudentResult& student, std::size_t index) {
    const StepResult* step = step_of(exercise, student, index);
    return step ? cell_of(*step) : Cell::Empty;
}

double student_score(const Exercise& exercise, const StudentResult& student) {
    return student.graded ? report_score(exercise, student.report) : 0.0;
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

const ExerciseMistake* find_mistake(const Exercise& exercise, const std::string& id) {
    for (const ExerciseMistake& m : exercise.mistakes)
        if (m.id == id) return &m;
    return nullptr;
}

// "file:line: message" (no line for the file as a whole), the checker's own
// messages in `language`.
std::string log_line(const ShaderMessage& m, Language language) {
    return m.file + (m.line > 0 ? ":" + std::to_string(m.line) : "") + ": " + log_message_text(m.message, language);
}

std::string log_text(const std::vector<ShaderMessage>& log, Language language) {
    std::string out;
    for (const ShaderMessage& m : log) out += log_line(m, language) + "\n";
    return out;
}

// Why a graded student's steps were not judged, one line: the first error
// step's message ("the shaders did not build"); empty when none.
std::string graded_problem(const Exercise& exercise, const StudentResult& student, Language language) {
    for (std::size_t i = 0; i < exercise.steps.size(); ++i)
        if (const StepResult* step = step_of(exercise, student, i); step && cell_of(*step) == Cell::Error)
            return step_message(exercise, *step, language);
    return "";
}

// A score in a sentence or on the page: 4.5 / 4,5 as each language writes it
// (the CSV, the JSON and the JUnit properties keep the point).
std::string score_text(double score, Language language) {
    std::string out = format_score(score);
    if (hungarian(language)) std::replace(out.begin(), out.end(), '.', ',');
    return out;
}

std::string display_name(const StudentResult& student) {
    const std::string& name = student.name.empty() ? student.folder : student.name;
    return student.id.empty() ? name : name + " (" + student.id + ")";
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

std::string grades_csv(const Exercise& exercise, const ClassResults& results) {
    auto row = [](const std::vector<std::string>& fields) {
        std::string line;
        for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csv_field(fields[i]);
        return line + "\r\n";
    };
    std::vector<std::string> header{"name", "id", "identifier", "folder", "score", "max", "status"};
    for (const ExerciseStep& step : exercise.steps) header.push_back(step.id);
    header.insert(header.end(), {"mistakes", "problem"});
    std::string out = row(header);
    const std::string max = format_score(max_score(exercise));
    for (const StudentResult& student : results.students) {
        // Moodle's grading worksheet names a student "Participant 123456" in
        // its "Identifier" column, which its upload matches on.
        std::vector<std::string> fields{spreadsheet_safe(student.name),
                                        student.id,
                                        student.id.empty() ? "" : "Participant " + student.id,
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
        out += row(fields);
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

// --- report.html ----------------------------------------------------------

namespace {

// The page's own words in the two languages.
struct Chrome {
    const char *submissions, *graded, *not_graded, *summary, *passed_each, *commonest, *no_mistakes;
    const char *student, *students_word, *class_table, *name, *id, *score, *problem, *sort_hint;
    const char *identical, *identical_hint, *none_identical, *students, *failed_steps, *hint, *compile_log;
    const char *unfinished, *warnings, *not_judged, *notes, *files, *folder, *all_passed;
    const char *student_pic, *reference_pic, *difference_pic, *scene, *renderer, *source;
    const char* cells[6];  // by Cell: empty, pass, fail, waiting, n/a, error
};

constexpr Chrome kEnglish{
    .submissions = "submissions", .graded = "graded", .not_graded = "not graded", .summary = "Summary",
    .passed_each = "Students who passed each step", .commonest = "Commonest mistakes",
    .no_mistakes = "No named mistake in this class.", .student = "student", .students_word = "students",
    .class_table = "The class", .name = "Name", .id = "ID", .score = "Score", .problem = "Problem",
    .sort_hint = "Click a heading to sort.", .identical = "Identical submissions",
    .identical_hint = "The same shaders once comments and spaces are removed: a hint, not a verdict.",
    .none_identical = "No two submissions are the same.", .students = "Students", .failed_steps = "Failed steps",
    .hint = "Hint", .compile_log = "Compile log", .unfinished = "The shaders did not finish", .warnings = "Warnings",
    .not_judged = "Not judged", .notes = "Notes", .files = "Files checked", .folder = "folder",
    .all_passed = "Every step passes.", .student_pic = "student", .reference_pic = "reference",
    .difference_pic = "difference", .scene = "scene", .renderer = "renderer", .source = "from",
    .cells = {"", "pass", "fail", "waiting", "n/a", "error"}};
constexpr Chrome kHungarian{
    .submissions = "beadás", .graded = "értékelve", .not_graded = "nincs értékelve", .summary = "Összefoglaló",
    .passed_each = "Az egyes lépéseket teljesítő hallgatók", .commonest = "Leggyakoribb hibák",
    .no_mistakes = "Nincs megnevezett hiba ebben a csoportban.", .student = "hallgató", .students_word = "hallgató",
    .class_table = "A csoport", .name = "Név", .id = "Azonosító", .score = "Pont", .problem = "Probléma",
    .sort_hint = "Rendezéshez kattints egy fejlécre.", .identical = "Azonos beadások",
    .identical_hint = "Megjegyzések és szóközök nélkül ugyanazok a shaderek: tipp, nem ítélet.",
    .none_identical = "Nincs két egyforma beadás.", .students = "Hallgatók", .failed_steps = "Hibás lépések",
    .hint = "Tipp", .compile_log = "Fordítási napló", .unfinished = "A shaderek nem futottak le",
    .warnings = "Figyelmeztetések", .not_judged = "Nem értékelt lépések", .notes = "Megjegyzések",
    .files = "Ellenőrzött fájlok", .folder = "mappa", .all_passed = "Minden lépés kész.", .student_pic = "hallgató",
    .reference_pic = "referencia", .difference_pic = "eltérés", .scene = "jelenet", .renderer = "renderer",
    .source = "forrás", .cells = {"", "kész", "hibás", "vár", "n/a", "hiba"}};

const Chrome& chrome(Language l) { return hungarian(l) ? kHungarian : kEnglish; }

// The cell's sort key in the table: done first, then the ones to look at.
int cell_rank(Cell cell) {
    switch (cell) {
        case Cell::Pass: return 0;
        case Cell::NotApplicable: return 1;
        case Cell::Waiting: return 2;
        case Cell::Fail: return 3;
        case Cell::Error: return 4;
        case Cell::Empty: return 5;
    }
    return 5;
}
const char* cell_class(Cell cell) {
    switch (cell) {
        case Cell::Pass: return "pass";
        case Cell::Fail: return "fail";
        case Cell::Waiting: return "waiting";
        case Cell::NotApplicable: return "na";
        case Cell::Error: return "error";
        case Cell::Empty: return "empty";
    }
    return "empty";
}
const char* cell_mark(Cell cell) {
    switch (cell) {
        case Cell::Pass: return "✓";
        case Cell::Fail: return "✗";
        case Cell::Waiting: return "…";
        case Cell::NotApplicable: return "–";
        case Cell::Error: return "!";
        case Cell::Empty: return "";
    }
    return "";
}

constexpr const char* kStyle = R"(
body { font: 15px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 72rem; padding: 1rem 1.5rem; color: #222; }
h1 { font-size: 1.5rem; margin-bottom: .2rem; } h2 { margin-top: 2rem; border-bottom: 1px solid #ccc; }
.meta { color: #555; margin: .2rem 0; } code, pre { font: 13px ui-monospace, monospace; }
pre { background: #f5f5f5; padding: .5rem; overflow-x: auto; white-space: pre-wrap; }
.bars { display: grid; grid-template-columns: minmax(12rem, 22rem) 1fr 4rem; gap: .3rem .8rem; align-items: center; }
.bar { display: flex; height: 1.1rem; background: #eee; border-radius: 3px; overflow: hidden; }
.bar span { display: block; height: 100%; } .count { text-align: right; font-variant-numeric: tabular-nums; }
.pass { background: #4caf50; } .fail { background: #e53935; } .waiting { background: #fbc02d; }
.na { background: #bdbdbd; } .error { background: #8e24aa; } .empty { background: #fff; }
td.pass, td.fail, td.waiting, td.na, td.error { color: #fff; text-align: center; font-weight: bold; }
td.waiting, td.na { color: #222; }
.legend span { display: inline-block; padding: 0 .4rem; margin-right: .3rem; border-radius: 3px; color: #fff; }
.legend .waiting, .legend .na { color: #222; }
table { border-collapse: collapse; } th, td { border: 1px solid #ddd; padding: .2rem .45rem; }
#class-table th { cursor: pointer; background: #fafafa; position: sticky; top: 0; }
#class-table td.num { text-align: right; font-variant-numeric: tabular-nums; }
.student { border-top: 1px solid #ddd; margin-top: 1.5rem; } .problem { color: #b71c1c; }
.step { margin: .8rem 0 1.2rem 1rem; } .pictures { display: flex; gap: 1rem; flex-wrap: wrap; }
figure { margin: 0; text-align: center; } figcaption { color: #555; font-size: 13px; }
img { width: 192px; height: auto; image-rendering: pixelated; border: 1px solid #ccc; }
)";

// Click a heading to sort by its column (numbers by value; the step cells'
// values are their rank); click again for the other way.
constexpr const char* kScript = R"(
document.querySelectorAll('#class-table thead th').forEach(function (th, col) {
  th.addEventListener('click', function () {
    var body = document.querySelector('#class-table tbody');
    var numeric = th.dataset.type === 'number';
    var dir = th.dataset.dir === 'asc' ? -1 : 1;
    th.dataset.dir = dir === 1 ? 'asc' : 'desc';
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var x = a.cells[col].dataset.value, y = b.cells[col].dataset.value;
      return dir * (numeric ? parseFloat(x) - parseFloat(y) : x.localeCompare(y, document.documentElement.lang));
    });
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
)";

std::string percent(int part, int whole) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f%%", whole > 0 ? 100.0 * part / whole : 0.0);
    return buf;
}

std::string html_header(const Exercise& exercise, const ClassResults& results, const ClassSummary& summary) {
    const Chrome& c = chrome(results.language);
    const std::string title = escape_markup(exercise.title.in(results.language));
    return std::string("<!DOCTYPE html>\n<html lang=\"") + language_code(results.language) +
           "\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
           "<title>" + title + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<header>\n<h1>" + title + "</h1>\n" +
           "<p class=\"meta\">" + std::to_string(results.students.size()) + " " + c.submissions + ": " +
           std::to_string(summary.graded) + " " + c.graded + ", " + std::to_string(summary.not_graded) + " " + c.not_graded +
           "</p>\n<p class=\"meta\">LightLab " + escape_markup(results.lightlab_version) + " · " + c.renderer + " " +
           escape_markup(results.gl_renderer) + " · " + c.source + " <code>" + escape_markup(results.submissions) +
           "</code> · <code>" + escape_markup(results.exercise_file) + "</code></p>\n</header>\n";
}

std::string html_legend(Language language) {
    const Chrome& c = chrome(language);
    std::string out = "<p class=\"legend\">";
    for (Cell cell : {Cell::Pass, Cell::Fail, Cell::Error, Cell::Waiting, Cell::NotApplicable})
        out += std::string("<span class=\"") + cell_class(cell) + "\">" + cell_mark(cell) + " " +
               c.cells[static_cast<int>(cell)] + "</span>";
    return out + "</p>\n";
}

// The slide a teacher shows: a bar per step (its parts by state), then the
// commonest mistakes with what they are.
std::string html_summary(const Exercise& exercise, const ClassSummary& summary, Language language) {
    const Chrome& c = chrome(language);
    std::string out = std::string("<section id=\"summary\">\n<h2>") + c.summary + "</h2>\n<h3>" + c.passed_each + "</h3>\n" +
                      html_legend(language) + "<div class=\"bars\">\n";
    for (std::size_t i = 0; i < summary.steps.size() && i < exercise.steps.size(); ++i) {
        const StepSummary& s = summary.steps[i];
        out += "<div>" + escape_markup(exercise.steps[i].title.in(language)) + " <code>" + escape_markup(s.id) +
               "</code></div>\n<div class=\"bar\">";
        for (const auto& [cell, n] : {std::pair{Cell::Pass, s.passed}, std::pair{Cell::Fail, s.failed},
                                      std::pair{Cell::Error, s.error}, std::pair{Cell::Waiting, s.waiting},
                                      std::pair{Cell::NotApplicable, s.not_applicable}})
            if (n > 0)
                out += std::string("<span class=\"") + cell_class(cell) + "\" style=\"width:" + percent(n, summary.graded) +
                       "\" title=\"" + c.cells[static_cast<int>(cell)] + ": " + std::to_string(n) + "\"></span>";
        out += "</div>\n<div class=\"count\">" + std::to_string(s.passed) + " / " + std::to_string(summary.graded) + "</div>\n";
    }
    out += std::string("</div>\n<h3>") + c.commonest + "</h3>\n";
    if (summary.mistakes.empty()) return out + "<p>" + c.no_mistakes + "</p>\n</section>\n";
    out += "<ol>\n";
    for (const MistakeCount& m : summary.mistakes) {
        const ExerciseMistake* mistake = find_mistake(exercise, m.id);
        out += "<li><code>" + escape_markup(m.id) + "</code> — " + std::to_string(m.count) + " " +
               (m.count == 1 ? c.student : c.students_word) +
               (mistake ? ": " + escape_markup(mistake->explanation.in(language)) : "") + "</li>\n";
    }
    return out + "</ol>\n</section>\n";
}

std::string td(const std::string& value, const std::string& html, const std::string& cls = "", const std::string& title = "") {
    return "<td" + (cls.empty() ? "" : " class=\"" + cls + "\"") + (title.empty() ? "" : " title=\"" + attr(title) + "\"") +
           " data-value=\"" + attr(value) + "\">" + html + "</td>";
}

std::string html_table(const Exercise& exercise, const ClassResults& results) {
    const Chrome& c = chrome(results.language);
    const Language language = results.language;
    std::string out = std::string("<section id=\"class\">\n<h2>") + c.class_table + "</h2>\n<p class=\"meta\">" + c.sort_hint +
                      "</p>\n<table id=\"class-table\">\n<thead><tr><th>" + c.name + "</th><th>" + c.id +
                      "</th><th data-type=\"number\">" + c.score + "</th>";
    for (const ExerciseStep& step : exercise.steps)
        out += "<th data-type=\"number\" title=\"" + attr(step.title.in(language)) + "\">" + escape_markup(step.id) + "</th>";
    out += std::string("<th>") + c.problem + "</th></tr></thead>\n<tbody>\n";
    const std::string max = score_text(max_score(exercise), language);
    for (std::size_t n = 0; n < results.students.size(); ++n) {
        const StudentResult& s = results.students[n];
        const std::string score = format_score(student_score(exercise, s));
        const std::string name = s.name.empty() ? s.folder : s.name;
        out += "<tr data-name=\"" + attr(name) + "\" data-id=\"" + attr(s.id) + "\" data-folder=\"" + attr(s.folder) +
               "\" data-score=\"" + score + "\" data-graded=\"" + (s.graded ? "true" : "false") + "\">";
        out += td(name, "<a href=\"#student-" + std::to_string(n + 1) + "\">" + escape_markup(name) + "</a>");
        out += td(s.id, escape_markup(s.id));
        out += td(s.graded ? score : "-1", s.graded ? score_text(student_score(exercise, s), language) + " / " + max : "", "num");
        for (std::size_t i = 0; i < exercise.steps.size(); ++i) {
            const StepResult* step = step_of(exercise, s, i);
            const Cell cell = step ? cell_of(*step) : Cell::Empty;
            out += td(std::to_string(cell_rank(cell)), cell_mark(cell), cell_class(cell),
                      step ? exercise.steps[i].id + ": " + step_message(exercise, *step, language) : "");
        }
        const std::string problem = s.graded ? graded_problem(exercise, s, language) : s.problem;
        out += td(problem, escape_markup(problem), problem.empty() ? "" : "problem") + "</tr>\n";
    }
    return out + "</tbody>\n</table>\n</section>\n";
}

std::string html_identical(const ClassResults& results) {
    const Chrome& c = chrome(results.language);
    std::string out = std::string("<section id=\"identical\">\n<h2>") + c.identical + "</h2>\n<p class=\"meta\">" +
                      c.identical_hint + "</p>\n";
    if (results.identical.empty()) return out + "<p>" + c.none_identical + "</p>\n</section>\n";
    out += "<ul>\n";
    for (const IdenticalGroup& group : results.identical) {
        std::string names;
        for (std::size_t i : group.students)
            if (i < results.students.size())
                names += (names.empty() ? "" : ", ") + std::string("<a href=\"#student-") + std::to_string(i + 1) + "\">" +
                         escape_markup(display_name(results.students[i])) + "</a>";
        out += "<li>" + names + "</li>\n";
    }
    return out + "</ul>\n</section>\n";
}

std::string html_pictures(const StudentResult& student, const std::string& step, Language language) {
    const Chrome& c = chrome(language);
    std::string out;
    for (const StepPictures& p : student.pictures) {
        if (p.step != step) continue;
        out += "<div class=\"pictures\">\n";
        for (const auto& [png, caption] : {std::pair{&p.student_png, c.student_pic}, std::pair{&p.reference_png, c.reference_pic},
                                           std::pair{&p.difference_png, c.difference_pic}})
            if (!png->empty())
                out += "<figure><img alt=\"" + attr(std::string(caption) + " " + p.scene) + "\" src=\"data:image/png;base64," +
                       base64(*png) + "\"><figcaption>" + caption + " · " + c.scene + " " + escape_markup(p.scene) +
                       "</figcaption></figure>\n";
        out += "</div>\n";
    }
    return out;
}

std::string html_failed_step(const Exercise& exercise, const StudentResult& student, std::size_t index,
                             const StepResult& result, Language language) {
    const Chrome& c = chrome(language);
    const ExerciseStep& step = exercise.steps[index];
    std::string out = "<div class=\"step\">\n<h5>" + escape_markup(step.title.in(language)) + " <code>" +
                      escape_markup(step.id) + "</code></h5>\n<p>" + escape_markup(step_message(exercise, result, language)) +
                      "</p>\n";
    if (!step.hint.in(language).empty())
        out += std::string("<p><b>") + c.hint + ":</b> " + escape_markup(step.hint.in(language)) + "</p>\n";
    if (!result.mistakes.empty()) {
        out += "<ul>\n";
        for (std::size_t m : result.mistakes)
            if (m < exercise.mistakes.size())
                out += "<li><code>" + escape_markup(exercise.mistakes[m].id) + "</code>: " +
                       escape_markup(exercise.mistakes[m].explanation.in(language)) + "</li>\n";
        out += "</ul>\n";
    }
    return out + html_pictures(student, step.id, language) + "</div>\n";
}

std::string html_list(const char* heading, const std::vector<std::string>& items) {
    if (items.empty()) return "";
    std::string out = std::string("<h4>") + heading + "</h4>\n<ul>\n";
    for (const std::string& item : items) out += "<li>" + escape_markup(item) + "</li>\n";
    return out + "</ul>\n";
}

// What went wrong in the checked shaders: the compile log or the time-out,
// the warnings, each failed step with its pictures, the steps not judged.
std::string html_steps(const Exercise& exercise, const StudentResult& s, Language language) {
    const Chrome& c = chrome(language);
    const CheckReport& report = s.report;
    std::string out;
    if (!report.compiled)
        out += std::string("<h4>") + c.compile_log + "</h4>\n<pre>" + escape_markup(log_text(report.log, language)) + "</pre>\n";
    else if (!report.finished)
        out += std::string("<p class=\"problem\">") + c.unfinished + ": " +
               escape_markup(graded_problem(exercise, s, language)) + "</p>\n";
    std::vector<std::string> warnings, not_judged;
    for (const ShaderMessage& w : report.warnings) warnings.push_back(log_line(w, language));
    out += html_list(c.warnings, warnings);
    std::string failed;
    bool all_passed = report.compiled && report.finished;
    for (std::size_t i = 0; i < exercise.steps.size(); ++i) {
        const StepResult* step = step_of(exercise, s, i);
        const Cell cell = step ? cell_of(*step) : Cell::Empty;
        all_passed = all_passed && (cell == Cell::Pass || cell == Cell::NotApplicable);
        if (cell == Cell::Fail) failed += html_failed_step(exercise, s, i, *step, language);
        // Every step is an error when the shaders did not build or finish: said once, above.
        const bool said = cell == Cell::Error && (!report.compiled || !report.finished);
        if ((cell == Cell::Waiting || cell == Cell::NotApplicable || cell == Cell::Error) && !said)
            not_judged.push_back(exercise.steps[i].id + ": " + step_message(exercise, *step, language));
    }
    if (!failed.empty()) out += std::string("<h4>") + c.failed_steps + "</h4>\n" + failed;
    out += html_list(c.not_judged, not_judged);
    if (all_passed) out += std::string("<p>") + c.all_passed + "</p>\n";
    return out;
}

std::string html_student(const Exercise& exercise, const StudentResult& s, std::size_t n, Language language) {
    const Chrome& c = chrome(language);
    std::string out = "<section class=\"student\" id=\"student-" + std::to_string(n + 1) + "\">\n<h3>" +
                      escape_markup(display_name(s)) + "</h3>\n<p class=\"meta\">" + c.score + " " +
                      score_text(student_score(exercise, s), language) + " / " + score_text(max_score(exercise), language) +
                      " · " + c.folder +
                      " <code>" + escape_markup(s.folder) + "</code></p>\n";
    if (!s.graded) out += std::string("<p class=\"problem\">") + c.not_graded + ": " + escape_markup(s.problem) + "</p>\n";
    else out += html_steps(exercise, s, language);
    out += html_list(c.notes, s.notes);
    if (!s.files.empty()) {
        out += std::string("<h4>") + c.files + "</h4>\n<table>\n";
        for (const CheckedFile& f : s.files)
            out += "<tr><td><code>" + escape_markup(f.path) + "</code></td><td><code>" + escape_markup(f.sha256) +
                   "</code></td></tr>\n";
        out += "</table>\n";
    }
    return out + "</section>\n";
}

}  // namespace

std::string report_html(const Exercise& exercise, const ClassResults& results) {
    const ClassSummary summary = summarize(exercise, results);
    std::string out = html_header(exercise, results, summary) + "<main>\n" + html_summary(exercise, summary, results.language) +
                      html_table(exercise, results) + html_identical(results) + "<section id=\"students\">\n<h2>" +
                      chrome(results.language).students + "</h2>\n";
    for (std::size_t n = 0; n < results.students.size(); ++n)
        out += html_student(exercise, results.students[n], n, results.language);
    return out + "</section>\n</main>\n<script>" + kScript + "</script>\n</body>\n</html>\n";
}

}  // namespace lightlab
