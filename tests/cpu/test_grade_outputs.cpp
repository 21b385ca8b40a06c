// The grading outputs (grade/class_outputs.hpp) on a class built by hand
// with the real exercise (exercises/lights.json): a student who passes, one
// with wrong pictures (named mistakes, pictures), a compile failure, a
// time-out, one not graded, names with accents, with quotes, a comma and a
// newline, and with "<script>". grades.csv and Moodle's grading worksheet
// are read back with an RFC 4180 reader, junit.xml checked for balance,
// escapes and counts, results.json for its keys, sums and stable bytes, the
// HTML for escapes, embedded pictures and nothing to load, Gradescope's
// file for its sums.
#include "exercise/exercise.hpp"
#include "exercise/judge.hpp"
#include "exercise/report.hpp"
#include "grade/class_outputs.hpp"
#include "grade/class_results.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace lightlab;
using nlohmann::json;

namespace {

// --- The class ------------------------------------------------------------

std::size_t step_index(const Exercise& ex, const std::string& id) {
    for (std::size_t i = 0; i < ex.steps.size(); ++i)
        if (ex.steps[i].id == id) return i;
    ADD_FAILURE() << "no step " << id;
    return 0;
}

std::size_t mistake_index(const Exercise& ex, const std::string& id) {
    for (std::size_t i = 0; i < ex.mistakes.size(); ++i)
        if (ex.mistakes[i].id == id) return i;
    ADD_FAILURE() << "no mistake " << id;
    return 0;
}

// The lab's exercise with ambient worth 2.5 points, so that scores have a
// fraction: the maximum is 11.5.
Exercise lights() {
    Exercise ex = load_exercise_file(std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/exercises/lights.json");
    ex.steps[step_index(ex, "ambient")].points = 2.5;
    return ex;
}

// A report as the judge gives one: the steps in `failed` differ (with those
// mistakes), those in `not_applicable` do not apply, the others pass; a step
// one of whose needs does not pass (or apply) waits for the first such.
CheckReport judged_report(const Exercise& ex, const std::map<std::string, std::vector<std::string>>& failed,
                          const std::set<std::string>& not_applicable = {}) {
    CheckReport r;
    for (const ExerciseStep& step : ex.steps) {
        StepResult s;
        s.id = step.id;
        s.scene = step.scenes.front();
        for (std::size_t k : step.needs)
            if (const StepResult::State st = r.steps[k].state();
                st != StepResult::State::Passed && st != StepResult::State::NotApplicable) {
                s.waiting_for = ex.steps[k].id;
                break;
            }
        if (!s.waiting_for.empty()) {
        } else if (auto f = failed.find(step.id); f != failed.end()) {
            s.diff.mean = 12.5, s.diff.max = 140, s.diff.x = 30, s.diff.y = 40;
            for (const std::string& m : f->second) s.mistakes.push_back(mistake_index(ex, m));
        } else if (not_applicable.count(step.id)) {
            s.not_applicable = kOnlyPointLight;
        } else {
            s.passed = true;
            s.diff.mean = 0.1, s.diff.max = 1;
        }
        r.steps.push_back(s);
    }
    return r;
}

StudentResult student(const std::string& name, const std::string& id, const std::string& folder) {
    StudentResult s;
    s.name = name, s.id = id, s.folder = folder;
    s.graded = true;
    s.files = {{"week8/Lights.vert", std::string(64, 'a')}, {"week8/Lights.frag", std::string(63, 'b') + "c"}};
    s.seconds = 1.25;
    return s;
}

const char* const kQuotedName = "Smith, \"Bobby\"\nJr.";
const char* const kScriptName = "<script>alert(1)</script>";
const char* const kCompileLine = "error: 'vec5' : undeclared identifier";
const char* const kTimeout = "the shaders did not finish within 2.5 s (an endless loop?)";
const char* const kProblem = "no shaders: the submission holds no .vert or .frag file";

// 0 passes everything (accents), 1 fails world_normal and specular (named
// mistakes, pictures), 2 does not build, 3 does not finish, 4 is not
// graded, 5 has quotes, a comma and a newline in the name and a step that
// does not apply, 6 is "<script>" with two mistakes on specular and the
// same shaders as 1.
ClassResults the_class(const Exercise& ex) {
    ClassResults c;
    c.exercise_id = ex.name;
    c.exercise_file = "exercises/lights.json";
    c.lightlab_version = "0.9.0";
    c.gl_renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
    c.submissions = "class.zip";
    c.seconds = 12.5;
    c.jobs = 2;

    StudentResult eva = student("Kovács Éva", "123456", "Kovács Éva_123456_assignsubmission_file_");
    eva.report = judged_report(ex, {});

    StudentResult adam = student("Nagy Ádám", "234567", "Nagy Ádám_234567_assignsubmission_file_");
    adam.report = judged_report(ex, {{"world_normal", {"normal_with_world"}}, {"specular", {"reflect_sign"}}});
    adam.pictures = {{"world_normal", "ellipsoid", "student-png", "reference-png", "difference-png"},
                     {"specular", "highlight_plane", "spec-student", "reference-png", "difference-png"}};

    StudentResult peter = student("Szabó Péter", "345678", "Szabó Péter_345678_assignsubmission_file_");
    peter.report = compile_failure_report(ex, {{"lights.frag", 12, kCompileLine}, {"lights.vert", 0, "no main function"}});

    StudentResult anna = student("Tóth Anna", "456789", "Tóth Anna_456789_assignsubmission_file_");
    anna.report = unfinished_report(ex, kTimeout);

    StudentResult zsolt = student("Varga Zsolt", "567890", "Varga Zsolt_567890_assignsubmission_file_");
    zsolt.graded = false;
    zsolt.problem = kProblem;
    zsolt.notes = {"skipped ../evil.frag: an entry with \"..\""};
    zsolt.files.clear();

    StudentResult bobby = student(kQuotedName, "", "smith_bobby");
    bobby.report = judged_report(ex, {}, {"directional_light"});
    bobby.report.warnings = {{"lights.frag", 3, "uniform foo is not one LightLab sets"}};

    StudentResult script = student(kScriptName, "678901", "script_678901");
    script.report = judged_report(ex, {{"specular", {"reflect_sign", "eye_reversed"}}});

    c.students = {eva, adam, peter, anna, zsolt, bobby, script};
    c.identical = {{{1, 6}}};
    return c;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
bool contains(const json& text, const std::string& part) { return contains(text.get<std::string>(), part); }

int occurrences(const std::string& text, const std::string& part) {
    int n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
    return n;
}

// Valid UTF-8 (shortest forms, no surrogates) without the control
// characters XML forbids.
bool clean_utf8(const std::string& text) {
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return false;
        std::size_t n = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
        if (n == 0 || i + n > text.size() || (n == 2 && c < 0xC2)) return false;
        for (std::size_t k = 1; k < n; ++k)
            if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return false;
        i += n;
    }
    return true;
}

// --- An RFC 4180 reader -----------------------------------------------------

// Records must end in CRLF (a bare CR or LF outside quotes fails); a quote
// may open a field only at its start, and "" inside quotes is one quote.
std::vector<std::vector<std::string>> read_csv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    bool in_quotes = false, was_quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_quotes) {
            if (c != '"') field += c;
            else if (i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
            else in_quotes = false;
        } else if (c == '"') {
            EXPECT_TRUE(field.empty() && !was_quoted) << "a quote inside an unquoted field at " << i;
            in_quotes = was_quoted = true;
        } else if (c == ',') {
            row.push_back(field), field.clear(), was_quoted = false;
        } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            row.push_back(field), field.clear(), was_quoted = false;
            rows.push_back(row), row.clear();
            ++i;
        } else {
            EXPECT_FALSE(c == '\r' || c == '\n') << "a bare line break at " << i;
            EXPECT_FALSE(was_quoted) << "text after a closing quote at " << i;
            field += c;
        }
    }
    EXPECT_FALSE(in_quotes) << "an unclosed quote";
    EXPECT_TRUE(row.empty() && field.empty()) << "the last record does not end in CRLF";
    return rows;
}

// --- Well-formed enough XML ---------------------------------------------------

// Every & starts a reference this code writes, and no < or > is raw.
bool escaped_text(const std::string& text) {
    static const char* const references[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&#39;", "&#9;", "&#10;", "&#13;"};
    for (std::size_t at = text.find('&'); at != std::string::npos; at = text.find('&', at + 1))
        if (std::none_of(std::begin(references), std::end(references),
                         [&](const char* r) { return text.compare(at, std::strlen(r), r) == 0; }))
            return false;
    return text.find_first_of("<>") == std::string::npos;
}

// Tags balance under one root, attributes are quoted and escaped, the text
// between tags is escaped; the prolog is skipped.
::testing::AssertionResult well_formed(const std::string& xml) {
    std::size_t at = 0;
    if (xml.rfind("<?xml", 0) == 0) at = xml.find("?>") + 2;
    std::vector<std::string> open;
    int roots = 0;
    auto name_at = [&](std::size_t& i) {
        const std::size_t start = i;
        while (i < xml.size() && (std::isalnum(static_cast<unsigned char>(xml[i])) || xml[i] == '-' || xml[i] == '_')) ++i;
        return xml.substr(start, i - start);
    };
    while (at < xml.size()) {
        const std::size_t lt = xml.find('<', at);
        const std::string text = xml.substr(at, lt == std::string::npos ? std::string::npos : lt - at);
        if (!escaped_text(text)) return ::testing::AssertionFailure() << "unescaped text: " << text;
        if (!open.empty() || text.find_first_not_of(" \n") == std::string::npos) {
        } else {
            return ::testing::AssertionFailure() << "text outside the root: " << text;
        }
        if (lt == std::string::npos) break;
        std::size_t i = lt + 1;
        if (xml[i] == '/') {
            ++i;
            const std::string name = name_at(i);
            if (open.empty() || open.back() != name || xml[i] != '>')
                return ::testing::AssertionFailure() << "</" << name << "> closes " << (open.empty() ? "nothing" : open.back());
            open.pop_back();
            at = i + 1;
            continue;
        }
        const std::string name = name_at(i);
        if (name.empty()) return ::testing::AssertionFailure() << "a raw < at " << lt;
        if (open.empty() && ++roots > 1) return ::testing::AssertionFailure() << "a second root <" << name << ">";
        for (;;) {
            while (xml[i] == ' ') ++i;
            if (xml.compare(i, 2, "/>") == 0) {
                at = i + 2;
                break;
            }
            if (xml[i] == '>') {
                open.push_back(name);
                at = i + 1;
                break;
            }
            const std::string attribute = name_at(i);
            if (attribute.empty() || xml.compare(i, 2, "=\"") != 0)
                return ::testing::AssertionFailure() << "a bad attribute in <" << name << "> at " << i;
            const std::size_t end = xml.find('"', i + 2);
            if (end == std::string::npos || !escaped_text(xml.substr(i + 2, end - i - 2)))
                return ::testing::AssertionFailure() << "a bad value of " << attribute << " in <" << name << ">";
            i = end + 1;
        }
    }
    if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> is not closed";
    if (roots != 1) return ::testing::AssertionFailure() << roots << " roots";
    return ::testing::AssertionSuccess();
}

// The value of attribute `name` in the tag that starts at `at`.
std::string attribute(const std::string& xml, std::size_t at, const std::string& name) {
    const std::size_t end = xml.find('>', at);
    const std::size_t a = xml.find(" " + name + "=\"", at);
    if (a == std::string::npos || a > end) return "";
    const std::size_t start = a + name.size() + 3;
    return xml.substr(start, xml.find('"', start) - start);
}

struct Counts {
    int tests = 0, failures = 0, errors = 0, skipped = 0;
};

Counts counted(const std::string& xml) {
    return {occurrences(xml, "<testcase "), occurrences(xml, "<failure "), occurrences(xml, "<error "),
            occurrences(xml, "<skipped ")};
}

Counts declared(const std::string& xml, std::size_t tag) {
    return {std::stoi(attribute(xml, tag, "tests")), std::stoi(attribute(xml, tag, "failures")),
            std::stoi(attribute(xml, tag, "errors")), std::stoi(attribute(xml, tag, "skipped"))};
}

void expect_counts(const Counts& got, const Counts& want, const std::string& what) {
    EXPECT_EQ(got.tests, want.tests) << what;
    EXPECT_EQ(got.failures, want.failures) << what;
    EXPECT_EQ(got.errors, want.errors) << what;
    EXPECT_EQ(got.skipped, want.skipped) << what;
}

// Each <testsuite>'s declared counts are its own test cases'.
void expect_suites_add_up(const std::string& xml) {
    for (std::size_t at = xml.find("<testsuite "); at != std::string::npos; at = xml.find("<testsuite ", at + 1)) {
        const std::size_t end = xml.find("</testsuite>", at);
        ASSERT_NE(end, std::string::npos);
        expect_counts(counted(xml.substr(at, end - at)), declared(xml, at), attribute(xml, at, "name"));
    }
}

}  // namespace

// --- The summary and the numbers ----------------------------------------------

TEST(GradeOutputs, ScoresAreWrittenWithoutTrailingZeros) {
    EXPECT_EQ(format_score(7.0), "7");
    EXPECT_EQ(format_score(7.5), "7.5");
    EXPECT_EQ(format_score(11.25), "11.25");
    EXPECT_EQ(format_score(1.0 / 3.0), "0.333");
    EXPECT_EQ(format_score(0.0), "0");
    EXPECT_EQ(format_score(-0.0), "0");
    EXPECT_EQ(format_score(1000.0), "1000");
}

TEST(GradeOutputs, EachStepStateHasItsCell) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const std::vector<StepResult>& adam = c.students[1].report.steps;
    EXPECT_STREQ(step_cell(adam[step_index(ex, "world_position")]), "pass");
    EXPECT_STREQ(step_cell(adam[step_index(ex, "world_normal")]), "fail");
    EXPECT_STREQ(step_cell(adam[step_index(ex, "together")]), "waiting");
    EXPECT_STREQ(step_cell(c.students[5].report.steps[step_index(ex, "directional_light")]), "n/a");
    EXPECT_STREQ(step_cell(c.students[2].report.steps[0]), "error");
    EXPECT_STREQ(step_cell(c.students[3].report.steps[0]), "error");
}

TEST(GradeOutputs, SummaryCountsGradedStudentsAndRanksMistakes) {
    const Exercise ex = lights();
    const ClassSummary s = summarize(ex, the_class(ex));
    EXPECT_EQ(s.graded, 6);
    EXPECT_EQ(s.not_graded, 1);
    ASSERT_EQ(s.steps.size(), ex.steps.size());
    for (const StepSummary& step : s.steps)
        EXPECT_EQ(step.passed + step.failed + step.waiting + step.not_applicable + step.error, 6) << step.id;
    const StepSummary& normal = s.steps[step_index(ex, "world_normal")];
    EXPECT_EQ(normal.passed, 3);  // Éva, Bobby, script
    EXPECT_EQ(normal.failed, 1);  // Ádám
    EXPECT_EQ(normal.error, 2);   // no build, no finish
    const StepSummary& specular = s.steps[step_index(ex, "specular")];
    EXPECT_EQ(specular.failed, 2);
    const StepSummary& directional = s.steps[step_index(ex, "directional_light")];
    EXPECT_EQ(directional.passed, 1);
    EXPECT_EQ(directional.not_applicable, 1);
    EXPECT_EQ(directional.waiting, 2);
    // reflect_sign twice (Ádám, script), then the ones once, by id.
    ASSERT_EQ(s.mistakes.size(), 3u);
    EXPECT_EQ(s.mistakes[0].id, "reflect_sign");
    EXPECT_EQ(s.mistakes[0].count, 2);
    EXPECT_EQ(s.mistakes[1].id, "eye_reversed");
    EXPECT_EQ(s.mistakes[1].count, 1);
    EXPECT_EQ(s.mistakes[2].id, "normal_with_world");
}

TEST(GradeOutputs, AStudentCountsOncePerMistake) {
    const Exercise ex = lights();
    ClassResults c = the_class(ex);
    // Two judged steps of Éva's that look like the same mistake (as in an
    // exercise whose independent steps share one).
    for (const char* id : {"world_normal", "ambient"}) {
        StepResult& step = c.students[0].report.steps[step_index(ex, id)];
        step.passed = false;
        step.mistakes = {mistake_index(ex, "normal_with_world")};
    }
    const ClassSummary s = summarize(ex, c);
    ASSERT_EQ(s.mistakes.size(), 3u);
    EXPECT_EQ(s.mistakes[0].id, "normal_with_world");  // Éva and Ádám; before reflect_sign by id
    EXPECT_EQ(s.mistakes[0].count, 2);
    EXPECT_EQ(s.mistakes[1].id, "reflect_sign");
    EXPECT_EQ(s.mistakes[1].count, 2);
}

// --- grades.csv ---------------------------------------------------------------

TEST(GradeCsv, ReadsBackWithTheColumnsAndValues) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const std::string csv = grades_csv(ex, c);
    EXPECT_EQ(csv.rfind("name,", 0), 0u) << "no BOM, the header first";
    const auto rows = read_csv(csv);
    ASSERT_EQ(rows.size(), 1 + c.students.size());
    std::vector<std::string> header{"name", "id", "identifier", "folder", "score", "max", "status"};
    for (const ExerciseStep& step : ex.steps) header.push_back(step.id);
    header.insert(header.end(), {"mistakes", "problem"});
    EXPECT_EQ(rows[0], header);
    for (const auto& row : rows) EXPECT_EQ(row.size(), header.size());
    auto cell = [&](std::size_t student, const std::string& column) {
        const std::size_t k = std::find(header.begin(), header.end(), column) - header.begin();
        return rows.at(student + 1).at(k);
    };
    // Éva: accents intact, everything passes, 11.5 of 11.5.
    EXPECT_EQ(cell(0, "name"), "Kovács Éva");
    EXPECT_EQ(cell(0, "folder"), "Kovács Éva_123456_assignsubmission_file_");
    EXPECT_EQ(cell(0, "id"), "123456");
    EXPECT_EQ(cell(0, "identifier"), "Participant 123456");
    EXPECT_EQ(cell(0, "score"), "11.5");
    EXPECT_EQ(cell(0, "max"), "11.5");
    EXPECT_EQ(cell(0, "status"), "graded");
    for (const ExerciseStep& step : ex.steps) EXPECT_EQ(cell(0, step.id), "pass");
    EXPECT_EQ(cell(0, "mistakes"), "");
    EXPECT_EQ(cell(0, "problem"), "");
    // Ádám: world_position 1 + ambient 2.5 + diffuse 1.
    EXPECT_EQ(cell(1, "score"), "4.5");
    EXPECT_EQ(cell(1, "world_normal"), "fail");
    EXPECT_EQ(cell(1, "specular"), "fail");
    EXPECT_EQ(cell(1, "specular_gate"), "waiting");
    EXPECT_EQ(cell(1, "together"), "waiting");
    EXPECT_EQ(cell(1, "mistakes"), "world_normal:normal_with_world; specular:reflect_sign");
    // No build, no finish: graded, 0, every step an error, the reason.
    EXPECT_EQ(cell(2, "score"), "0");
    EXPECT_EQ(cell(2, "status"), "graded");
    EXPECT_EQ(cell(2, "ambient"), "error");
    EXPECT_EQ(cell(2, "problem"), "the shaders did not build");
    EXPECT_EQ(cell(3, "together"), "error");
    EXPECT_EQ(cell(3, "problem"), kTimeout);
    // Not graded: empty step cells, the problem.
    EXPECT_EQ(cell(4, "status"), "not graded");
    EXPECT_EQ(cell(4, "score"), "0");
    for (const ExerciseStep& step : ex.steps) EXPECT_EQ(cell(4, step.id), "");
    EXPECT_EQ(cell(4, "problem"), kProblem);
    // Quotes, a comma and a newline come back as they were; no id, no identifier;
    // a step that does not apply scores.
    EXPECT_EQ(cell(5, "name"), kQuotedName);
    EXPECT_EQ(cell(5, "id"), "");
    EXPECT_EQ(cell(5, "identifier"), "");
    EXPECT_EQ(cell(5, "directional_light"), "n/a");
    EXPECT_EQ(cell(5, "score"), "11.5");
    EXPECT_EQ(cell(6, "name"), kScriptName);
    EXPECT_EQ(cell(6, "score"), "5.5");
    EXPECT_EQ(cell(6, "mistakes"), "specular:reflect_sign; specular:eye_reversed");
}

TEST(GradeCsv, NamesAreNotReadAsFormulasAndBytesAreUtf8) {
    const Exercise ex = lights();
    ClassResults c = the_class(ex);
    c.students[0].name = "=HYPERLINK(\"x\")";
    c.students[1].name = "Bad\xff Name";
    c.students[2].name = "Two\r\nlines";
    const std::string csv = grades_csv(ex, c);
    EXPECT_TRUE(clean_utf8(csv));
    const auto rows = read_csv(csv);
    ASSERT_EQ(rows.size(), 1 + c.students.size());
    EXPECT_EQ(rows[1][0], "'=HYPERLINK(\"x\")");
    EXPECT_EQ(rows[2][0], "Bad\xEF\xBF\xBD Name");
    EXPECT_EQ(rows[3][0], "Two\r\nlines");
}

// --- Moodle's grading worksheet ------------------------------------------------

TEST(GradeMoodle, ReadsBackWithTheWorksheetColumns) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const std::string csv = moodle_worksheet_csv(ex, c);
    EXPECT_EQ(csv.rfind("Identifier,", 0), 0u) << "no BOM, the header first";
    const auto rows = read_csv(csv);
    const std::vector<std::string> header{"Identifier", "Full name", "Grade", "Maximum Grade", "Last modified (grade)",
                                          "Feedback comments"};
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0], header);
    // Bobby has no participant number: Moodle could not match him, so no row.
    ASSERT_EQ(rows.size(), 1 + c.students.size() - 1);
    std::vector<const StudentResult*> with_id;
    for (const StudentResult& s : c.students)
        if (!s.id.empty()) with_id.push_back(&s);
    ASSERT_EQ(with_id.size(), rows.size() - 1);
    for (std::size_t i = 0; i < with_id.size(); ++i) {
        const std::vector<std::string>& row = rows[i + 1];
        ASSERT_EQ(row.size(), header.size());
        EXPECT_EQ(row[0], "Participant " + with_id[i]->id);
        EXPECT_EQ(row[1], with_id[i]->name);
        const double score = with_id[i]->graded ? report_score(ex, with_id[i]->report) : 0.0;
        EXPECT_EQ(row[2], format_score(score)) << with_id[i]->name;
        EXPECT_EQ(row[3], "11.5");
        EXPECT_EQ(row[4], "") << "the worksheet's own column: no time of ours";
    }
    for (const auto& row : rows) EXPECT_NE(row[1], kQuotedName);
    auto feedback = [&](std::size_t row) { return rows.at(row).at(5); };
    EXPECT_EQ(feedback(1), "11.5/11.5: every step passes");  // Éva
    EXPECT_EQ(rows[2][2], "4.5");                               // Ádám
    EXPECT_EQ(feedback(2),
              "4.5/11.5: failed world_normal (normal_with_world), specular (reflect_sign); "
              "waiting specular_gate, texture, point_light, directional_light, together");
    EXPECT_EQ(feedback(3), "0/11.5: the shaders did not build");  // Péter
    EXPECT_EQ(feedback(4), std::string("0/11.5: ") + kTimeout);   // Anna
    EXPECT_EQ(rows[5][2], "0");                                   // Zsolt, not graded
    EXPECT_EQ(feedback(5), std::string("Not graded: ") + kProblem);
    EXPECT_EQ(rows[6][1], kScriptName);  // the CSV's text: Moodle does not read the name
    EXPECT_EQ(feedback(6),
              "5.5/11.5: failed specular (reflect_sign, eye_reversed); "
              "waiting specular_gate, texture, point_light, directional_light, together");
}

TEST(GradeMoodle, CommentsInTheClassLanguageEscapedForMoodlesHtml) {
    const Exercise ex = lights();
    ClassResults c = the_class(ex);
    c.language = Language::Hungarian;
    c.students[0].name = "=HYPERLINK(\"x\")";
    c.students[1].name = "Bad\xff Name";
    c.students[4].problem = "several candidates: <b>a.frag</b> & b.frag";
    // A step of Éva's that could not be judged although her shaders ran.
    StepResult& texture = c.students[0].report.steps[step_index(ex, "texture")];
    texture.passed = false;
    texture.failure = "the picture could not be read";
    const std::string csv = moodle_worksheet_csv(ex, c);
    EXPECT_TRUE(clean_utf8(csv));
    const auto rows = read_csv(csv);
    ASSERT_EQ(rows.size(), 7u);
    EXPECT_EQ(rows[1][1], "'=HYPERLINK(\"x\")");
    EXPECT_EQ(rows[2][1], "Bad\xEF\xBF\xBD Name");
    EXPECT_EQ(rows[2][2], "4.5") << "Grade keeps the point Moodle reads in any language";
    EXPECT_EQ(rows[2][5],
              "4,5/11,5: hibás world_normal (normal_with_world), specular (reflect_sign); "
              "vár specular_gate, texture, point_light, directional_light, together");
    EXPECT_EQ(rows[1][2], format_score(report_score(ex, c.students[0].report)));
    EXPECT_NE(rows[1][2], "11.5");
    EXPECT_NE(rows[1][5].find(": nem értékelt texture"), std::string::npos) << rows[1][5];
    EXPECT_EQ(rows[5][5], "Nincs értékelve: several candidates: &lt;b&gt;a.frag&lt;/b&gt; &amp; b.frag");
}

// --- junit.xml ------------------------------------------------------------------

TEST(GradeJunit, CountsMatchTheTestCases) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const std::string xml = junit_xml(ex, c);
    ASSERT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"lights\"", 0), 0u) << xml.substr(0, 200);
    EXPECT_TRUE(well_formed(xml));
    EXPECT_TRUE(clean_utf8(xml));
    // 6 graded x 10 steps + the not graded one's "submission"; failures:
    // Ádám 2, script 1; errors: 10 + 10 + 1; skipped: Ádám 5, Bobby's n/a, script 5.
    const Counts want{61, 3, 21, 11};
    expect_counts(counted(xml), want, "cases");
    expect_counts(declared(xml, xml.find("<testsuites ")), want, "testsuites");
    EXPECT_EQ(occurrences(xml, "<testsuite "), 7);
    expect_suites_add_up(xml);
}

TEST(GradeJunit, NamesMessagesAndLogsAreEscaped) {
    const Exercise ex = lights();
    const std::string xml = junit_xml(ex, the_class(ex));
    EXPECT_FALSE(contains(xml, "<script>"));
    EXPECT_TRUE(contains(xml, "name=\"&lt;script&gt;alert(1)&lt;/script&gt; (678901)\""));
    EXPECT_TRUE(contains(xml, "name=\"Smith, &quot;Bobby&quot;&#10;Jr.\""));
    EXPECT_TRUE(contains(xml, "<testsuite name=\"Kovács Éva (123456)\""));
    // The folder as a classname part: accents kept, spaces one _, no trailing _.
    EXPECT_TRUE(contains(xml, "classname=\"lights.Kovács_Éva_123456_assignsubmission_file\" "
                              "name=\"world_position: World position\""));
    // A wrong picture: the message, the hint and the mistake's explanation.
    const std::size_t failure = xml.find("<failure ");
    ASSERT_NE(failure, std::string::npos);
    EXPECT_TRUE(contains(attribute(xml, failure, "message"), "normal_with_world"));
    EXPECT_EQ(attribute(xml, failure, "type"), "wrong_picture");
    const std::string text = xml.substr(failure, xml.find("</failure>", failure) - failure);
    EXPECT_TRUE(contains(text, "Hint: "));
    EXPECT_TRUE(contains(text, "normal_with_world: "));
    // The compile log under each build error; a time-out says so.
    EXPECT_TRUE(contains(xml, "type=\"build_error\">lights.frag:12: error: &#39;vec5&#39; : undeclared identifier\n"
                              "lights.vert: no main function\n"));
    EXPECT_TRUE(contains(xml, "message=\"" + std::string(kTimeout) + "\" type=\"timeout\""));
    EXPECT_TRUE(contains(xml, "<testcase classname=\"lights.Varga_Zsolt_567890_assignsubmission_file\" name=\"submission\">"));
    EXPECT_TRUE(contains(xml, "message=\"" + std::string(kProblem) + "\" type=\"not_graded\""));
    // The title of specular_gate holds "<=".
    EXPECT_TRUE(contains(xml, "(di &lt;= 0)"));
}

TEST(GradeJunit, ForbiddenCharactersAreDroppedAndBadUtf8Replaced) {
    const Exercise ex = lights();
    ClassResults c = the_class(ex);
    c.students[0].name = "Bad\x01Na\x7fme\xff\xfe";
    c.students[0].folder = "bad\x01\x1b[31mfolder";
    c.students[0].report.warnings = {{"lights.frag", 1, "odd\x02 byte"}};
    const std::string xml = junit_xml(ex, c);
    EXPECT_TRUE(clean_utf8(xml));
    EXPECT_TRUE(well_formed(xml));
    EXPECT_TRUE(contains(xml, "<testsuite name=\"BadName\xEF\xBF\xBD\xEF\xBF\xBD (123456)\""));
    EXPECT_TRUE(contains(xml, "classname=\"lights.bad_31mfolder\""));
}

TEST(GradeJunit, OneStudentForCheck) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const std::string xml = junit_xml(ex, c.students[1]);
    EXPECT_TRUE(well_formed(xml));
    expect_counts(counted(xml), {10, 2, 0, 5}, "Ádám");
    expect_counts(declared(xml, xml.find("<testsuites ")), {10, 2, 0, 5}, "testsuites");
    EXPECT_TRUE(contains(xml, "<testsuite name=\"Nagy Ádám (234567)\""));
    EXPECT_TRUE(contains(xml, "<property name=\"score\" value=\"4.5\"/>"));
    EXPECT_TRUE(contains(xml, "<property name=\"max\" value=\"11.5\"/>"));
    // In the report's language.
    StudentResult hu = c.students[1];
    hu.report.language = Language::Hungarian;
    const std::string hu_xml = junit_xml(ex, hu);
    EXPECT_TRUE(contains(hu_xml, "name=\"ambient: Ambiens fény\""));
    EXPECT_TRUE(contains(hu_xml, "Tipp: "));
    const std::string not_graded = junit_xml(ex, c.students[4]);
    EXPECT_TRUE(well_formed(not_graded));
    expect_counts(counted(not_graded), {1, 0, 1, 0}, "not graded");
    expect_counts(declared(not_graded, not_graded.find("<testsuites ")), {1, 0, 1, 0}, "not graded");
}

// --- results.json ---------------------------------------------------------------

TEST(GradeResultsJson, HasTheSchemaInOrder) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const std::string text = results_json(ex, c);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    const nlohmann::ordered_json in_order = nlohmann::ordered_json::parse(text);
    std::vector<std::string> keys;
    for (const auto& [key, value] : in_order.items()) keys.push_back(key);
    const json j = json::parse(text);
    EXPECT_EQ(keys, (std::vector<std::string>{"version", "exercise", "lightlab_version", "gl_renderer", "language",
                                              "submissions", "notes", "summary", "students", "identical", "timing"}));
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["exercise"]["id"], "lights");
    EXPECT_EQ(j["exercise"]["file"], "exercises/lights.json");
    EXPECT_EQ(j["exercise"]["max_score"], 11.5);
    ASSERT_EQ(j["exercise"]["steps"].size(), ex.steps.size());
    EXPECT_EQ(j["exercise"]["steps"][2]["id"], "ambient");
    EXPECT_EQ(j["exercise"]["steps"][2]["title"], "Ambient light");
    EXPECT_EQ(j["exercise"]["steps"][2]["points"], 2.5);
    EXPECT_EQ(j["lightlab_version"], "0.9.0");
    EXPECT_EQ(j["language"], "en");
    EXPECT_EQ(j["summary"]["graded"], 6);
    EXPECT_EQ(j["summary"]["not_graded"], 1);
    EXPECT_EQ(j["summary"]["mistakes"][0], (json{{"id", "reflect_sign"}, {"count", 2}}));
    ASSERT_EQ(j["students"].size(), c.students.size());
    for (const auto& s : j["students"])
        for (const char* key : {"name", "id", "folder", "graded", "problem", "notes", "files", "score", "max_score", "report"})
            EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_EQ(j["students"][0]["name"], "Kovács Éva");
    EXPECT_EQ(j["students"][0]["files"][1]["path"], "week8/Lights.frag");
    EXPECT_EQ(j["students"][5]["name"], kQuotedName);
    EXPECT_TRUE(j["students"][4]["report"].is_null());
    EXPECT_EQ(j["students"][4]["problem"], kProblem);
    EXPECT_EQ(j["identical"], json::array({json::array({c.students[1].folder, c.students[6].folder})}));
    EXPECT_EQ(j["timing"]["jobs"], 2);
    EXPECT_EQ(j["timing"]["seconds"], 12.5);
    EXPECT_EQ(j["timing"]["students"].at(c.students[0].folder), 1.25);
}

TEST(GradeResultsJson, SumsAgree) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const json j = json::parse(results_json(ex, c));
    for (const auto& s : j["students"]) {
        if (!s["graded"].get<bool>()) {
            EXPECT_EQ(s["score"], 0.0);
            continue;
        }
        // The score is the points of the steps the report says pass or do not apply.
        const json& steps = s["report"]["steps"];
        ASSERT_EQ(steps.size(), ex.steps.size());
        double sum = 0.0;
        for (std::size_t i = 0; i < steps.size(); ++i)
            if (steps[i]["state"] == "passed" || steps[i]["state"] == "not_applicable") sum += ex.steps[i].points;
        EXPECT_DOUBLE_EQ(s["score"].get<double>(), sum) << s["name"];
        EXPECT_EQ(s["max_score"], 11.5);
    }
    // The summary's counts are the reports' states.
    for (std::size_t i = 0; i < ex.steps.size(); ++i) {
        const json& step = j["summary"]["steps"][i];
        int passed = 0;
        for (const auto& s : j["students"])
            passed += s["graded"].get<bool>() && s["report"]["steps"][i]["state"] == "passed";
        EXPECT_EQ(step["passed"], passed) << ex.steps[i].id;
        EXPECT_EQ(step["passed"].get<int>() + step["failed"].get<int>() + step["waiting"].get<int>() +
                      step["not_applicable"].get<int>() + step["error"].get<int>(),
                  6);
    }
}

TEST(GradeResultsJson, SameBytesTwiceAndOnlyTimingDiffers) {
    const Exercise ex = lights();
    ClassResults c = the_class(ex);
    const std::string first = results_json(ex, c);
    EXPECT_EQ(first, results_json(ex, c));
    c.seconds = 99.0;
    c.jobs = 8;
    for (StudentResult& s : c.students) s.seconds *= 3.0;
    const std::string other = results_json(ex, c);
    EXPECT_NE(first, other);
    json a = json::parse(first), b = json::parse(other);
    a.erase("timing");
    b.erase("timing");
    EXPECT_EQ(a, b);
}

TEST(GradeResultsJson, InTheClassLanguageAndSafeWithBadBytes) {
    const Exercise ex = lights();
    ClassResults c = the_class(ex);
    c.language = Language::Hungarian;
    c.students[0].name = "Bad\xff";
    std::string text;
    ASSERT_NO_THROW(text = results_json(ex, c));
    EXPECT_TRUE(clean_utf8(text));
    const json j = json::parse(text);
    EXPECT_EQ(j["language"], "hu");
    EXPECT_EQ(j["exercise"]["steps"][2]["title"], "Ambiens fény");
    EXPECT_EQ(j["students"][0]["name"], "Bad\xEF\xBF\xBD");
    EXPECT_EQ(j["students"][1]["report"]["language"], "hu");  // the report in the class's language too
    EXPECT_EQ(j["students"][1]["report"]["steps"][2]["title"], "Ambiens fény");
}

// --- report.html ------------------------------------------------------------------

TEST(GradeHtml, EscapesEveryStudentText) {
    const Exercise ex = lights();
    ClassResults c = the_class(ex);
    c.students[2].report.log.push_back({"<b>.frag", 2, "expected '>' & found \"<\""});
    const std::string html = report_html(ex, c);
    EXPECT_TRUE(clean_utf8(html));
    EXPECT_FALSE(contains(html, "<script>alert"));
    EXPECT_TRUE(contains(html, "&lt;script&gt;alert(1)&lt;/script&gt;"));
    EXPECT_EQ(occurrences(html, "<script"), 1) << "the page's own sorting script only";
    EXPECT_TRUE(contains(html, "Smith, &quot;Bobby&quot;\nJr."));
    EXPECT_TRUE(contains(html, "&lt;b&gt;.frag:2: expected &#39;&gt;&#39; &amp; found &quot;&lt;&quot;"));
    EXPECT_FALSE(contains(html, "<b>.frag"));
    EXPECT_TRUE(contains(html, "Kovács Éva"));
    EXPECT_TRUE(contains(html, "(di &lt;= 0)"));
}

TEST(GradeHtml, HasTheTableSectionsAndNothingToLoad) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const std::string html = report_html(ex, c);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>\n<html lang=\"en\">", 0), 0u);
    EXPECT_TRUE(contains(html, "<meta charset=\"utf-8\">"));
    EXPECT_TRUE(contains(html, "<title>" + ex.title.en + "</title>"));
    EXPECT_TRUE(contains(html, "<table id=\"class-table\">"));
    EXPECT_TRUE(contains(html, "llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(contains(html, "0.9.0"));
    EXPECT_TRUE(contains(html, "7 submissions: 6 graded, 1 not graded"));
    // The summary comes before the table; its mistakes most frequent first, explained.
    const std::size_t summary = html.find("id=\"summary\""), table = html.find("id=\"class-table\"");
    ASSERT_NE(summary, std::string::npos);
    EXPECT_LT(summary, table);
    const std::size_t reflect = html.find("<code>reflect_sign</code> — 2"), eye = html.find("<code>eye_reversed</code> — 1"),
                      normal = html.find("<code>normal_with_world</code> — 1");
    ASSERT_NE(reflect, std::string::npos);
    EXPECT_LT(reflect, eye);
    EXPECT_LT(eye, normal);
    EXPECT_LT(normal, table);
    EXPECT_TRUE(contains(html, ex.mistakes[mistake_index(ex, "reflect_sign")].explanation.en));
    // A row per student with its data, a section per student the name links to.
    for (std::size_t n = 1; n <= c.students.size(); ++n) {
        EXPECT_TRUE(contains(html, "id=\"student-" + std::to_string(n) + "\"")) << n;
        EXPECT_TRUE(contains(html, "<a href=\"#student-" + std::to_string(n) + "\">")) << n;
    }
    EXPECT_TRUE(contains(html, "<tr data-name=\"Nagy Ádám\" data-id=\"234567\""));
    EXPECT_TRUE(contains(html, "data-score=\"4.5\""));
    EXPECT_TRUE(contains(html, "<td class=\"num\" data-value=\"4.5\">4.5 / 11.5</td>"));
    // The failed steps' three pictures, embedded; the compile log; the files.
    EXPECT_TRUE(contains(html, "src=\"data:image/png;base64,c3R1ZGVudC1wbmc=\""));
    EXPECT_TRUE(contains(html, "src=\"data:image/png;base64,cmVmZXJlbmNlLXBuZw==\""));
    EXPECT_TRUE(contains(html, "src=\"data:image/png;base64,ZGlmZmVyZW5jZS1wbmc=\""));
    EXPECT_TRUE(contains(html, "src=\"data:image/png;base64,c3BlYy1zdHVkZW50\""));
    EXPECT_TRUE(contains(html, "lights.frag:12: error: &#39;vec5&#39; : undeclared identifier"));
    EXPECT_TRUE(contains(html, kProblem));
    EXPECT_TRUE(contains(html, std::string(63, 'b') + "c"));
    EXPECT_TRUE(contains(html, "week8/Lights.vert"));
    EXPECT_TRUE(contains(html, "uniform foo is not one LightLab sets"));
    EXPECT_TRUE(contains(html, "a hint, not a verdict"));
    // Nothing from the network: no URL, every src a data: URL, every href an anchor.
    EXPECT_FALSE(contains(html, "http"));
    EXPECT_FALSE(contains(html, "url("));
    EXPECT_FALSE(contains(html, "@import"));
    for (const char* what : {" src=\"", " href=\""})
        for (std::size_t at = html.find(what); at != std::string::npos; at = html.find(what, at + 1)) {
            const std::string value = html.substr(at + std::strlen(what), 12);
            EXPECT_TRUE(value.rfind("data:image/", 0) == 0 || value.rfind("#student-", 0) == 0) << value;
        }
}

TEST(GradeHtml, SpeaksTheClassLanguage) {
    const Exercise ex = lights();
    ClassResults c = the_class(ex);
    c.language = Language::Hungarian;
    const std::string html = report_html(ex, c);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>\n<html lang=\"hu\">", 0), 0u);
    EXPECT_TRUE(contains(html, "<h1>" + ex.title.hu + "</h1>"));
    EXPECT_TRUE(contains(html, "Összefoglaló"));
    EXPECT_TRUE(contains(html, "Ambiens fény"));
    EXPECT_TRUE(contains(html, "a shaderek nem fordultak le"));
    EXPECT_FALSE(contains(html, "Summary"));
}

// --- Gradescope -------------------------------------------------------------------

TEST(GradeGradescope, ScoreIsTheSumOfTheTests) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    for (const StudentResult& s : c.students) {
        const json j = json::parse(gradescope_json(ex, s));
        ASSERT_TRUE(j["tests"].is_array()) << s.name;
        double sum = 0.0, max = 0.0;
        for (const auto& t : j["tests"]) {
            for (const char* key : {"name", "score", "max_score", "status", "output"}) EXPECT_TRUE(t.contains(key)) << key;
            EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed");
            EXPECT_EQ(t["status"] == "passed", t["score"] == t["max_score"]);
            sum += t["score"].get<double>();
            max += t["max_score"].get<double>();
        }
        EXPECT_DOUBLE_EQ(j["score"].get<double>(), sum) << s.name;
        EXPECT_DOUBLE_EQ(j["score"].get<double>(), s.graded ? report_score(ex, s.report) : 0.0) << s.name;
        EXPECT_DOUBLE_EQ(max, 11.5) << s.name;
        EXPECT_EQ(j["output_format"], "text");
        EXPECT_TRUE(j["output"].is_string());
    }
}

TEST(GradeGradescope, EachKindOfStudent) {
    const Exercise ex = lights();
    const ClassResults c = the_class(ex);
    const json eva = json::parse(gradescope_json(ex, c.students[0]));
    EXPECT_EQ(eva["score"], 11.5);
    ASSERT_EQ(eva["tests"].size(), ex.steps.size());
    EXPECT_EQ(eva["tests"][2]["name"], "Ambient light");
    EXPECT_EQ(eva["tests"][2]["max_score"], 2.5);
    EXPECT_EQ(eva["output"], "10 of 10 steps pass: 11.5 of 11.5 points");

    const json adam = json::parse(gradescope_json(ex, c.students[1]));
    const json& normal = adam["tests"][step_index(ex, "world_normal")];
    EXPECT_EQ(normal["status"], "failed");
    EXPECT_EQ(normal["score"], 0.0);
    EXPECT_TRUE(contains(normal["output"], "normal_with_world"));
    EXPECT_TRUE(contains(normal["output"], "Hint: " + ex.steps[step_index(ex, "world_normal")].hint.en));
    EXPECT_EQ(adam["tests"][step_index(ex, "together")]["status"], "failed");  // waiting scores 0

    const json peter = json::parse(gradescope_json(ex, c.students[2]));
    EXPECT_EQ(peter["score"], 0.0);
    for (const auto& t : peter["tests"]) EXPECT_EQ(t["status"], "failed");
    EXPECT_TRUE(contains(peter["output"], "lights.frag:12: error: 'vec5' : undeclared identifier"));

    const json anna = json::parse(gradescope_json(ex, c.students[3]));
    EXPECT_TRUE(contains(anna["output"], kTimeout));

    const json zsolt = json::parse(gradescope_json(ex, c.students[4]));
    EXPECT_EQ(zsolt["score"], 0.0);
    ASSERT_EQ(zsolt["tests"].size(), 1u);
    EXPECT_EQ(zsolt["tests"][0]["name"], "submission");
    EXPECT_EQ(zsolt["tests"][0]["status"], "failed");
    EXPECT_TRUE(contains(zsolt["tests"][0]["output"], kProblem));
    EXPECT_TRUE(contains(zsolt["output"], kProblem));

    const json bobby = json::parse(gradescope_json(ex, c.students[5]));
    const json& directional = bobby["tests"][step_index(ex, "directional_light")];
    EXPECT_EQ(directional["status"], "passed");  // does not apply: not marked down
    EXPECT_EQ(directional["score"], 1.0);

    StudentResult hu = c.students[1];
    hu.report.language = Language::Hungarian;
    const json hu_json = json::parse(gradescope_json(ex, hu));
    EXPECT_EQ(hu_json["tests"][2]["name"], "Ambiens fény");
    EXPECT_EQ(hu_json["output"], "3 / 10 lépés kész: 4,5 / 11,5 pont");
}
