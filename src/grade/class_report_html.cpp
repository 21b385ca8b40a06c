// The teacher's report.html (report_html in grade/class_outputs.hpp): one
// self-contained page, no network, with its style, its sorting script and
// its words in the two languages. Every text a student controls is escaped
// (grade/output_text.hpp); the other outputs are grade/class_outputs.cpp.
#include "grade/class_outputs.hpp"
#include "grade/output_text.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <string>
#include <utility>

namespace lightlab {

using namespace output_text;

namespace {

std::string base64(const std::string& bytes) {
    std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');  // EVP_EncodeBlock writes a NUL after
    const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                  reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()));
    out.resize(n < 0 ? 0 : static_cast<std::size_t>(n));
    return out;
}

const ExerciseMistake* find_mistake(const Exercise& exercise, const std::string& id) {
    for (const ExerciseMistake& m : exercise.mistakes)
        if (m.id == id) return &m;
    return nullptr;
}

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
#class-table td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
#class { overflow-x: auto; } #class-table td.problem { min-width: 24rem; }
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

// What was refused in SUBMISSIONS outside any student's folder (an
// absolute path in the class zip): nothing when there is none.
std::string html_class_notes(const ClassResults& results) {
    if (results.notes.empty()) return {};
    const bool hu = results.language == Language::Hungarian;
    std::string out = std::string("<section id=\"class-notes\">\n<h2>") +
                      (hu ? "Egyik hallgatóhoz sem tartozó, elutasított bejegyzések" : "Refused outside any student's folder") +
                      "</h2>\n<ul>\n";
    for (const std::string& note : results.notes) out += "<li>" + escape_markup(note) + "</li>\n";
    return out + "</ul>\n</section>\n";
}

}  // namespace

std::string report_html(const Exercise& exercise, const ClassResults& results) {
    const ClassSummary summary = summarize(exercise, results);
    std::string out = html_header(exercise, results, summary) + "<main>\n" + html_summary(exercise, summary, results.language) +
                      html_table(exercise, results) + html_identical(results) + html_class_notes(results) + "<section id=\"students\">\n<h2>" +
                      chrome(results.language).students + "</h2>\n";
    for (std::size_t n = 0; n < results.students.size(); ++n)
        out += html_student(exercise, results.students[n], n, results.language);
    return out + "</section>\n</main>\n<script>" + kScript + "</script>\n</body>\n</html>\n";
}

}  // namespace lightlab
