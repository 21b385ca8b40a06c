// Internal to the grading outputs (grade/class_outputs.hpp is their
// interface): what the files that write them share. The text hygiene, for
// every text a student controls (valid UTF-8, XML/HTML escapes, CSV
// fields), is defined in grade/output_text.cpp; a student's steps as the
// outputs read them in grade/class_outputs.cpp. Included by those two and
// grade/class_report_html.cpp only.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/report.hpp"
#include "grade/class_results.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::output_text {

inline bool hungarian(Language l) { return l == Language::Hungarian; }
inline const char* language_code(Language l) { return hungarian(l) ? "hu" : "en"; }

// --- Text hygiene (output_text.cpp) ---------------------------------------

// The code point at `at`, moving `at` past it; U+FFFD for a byte that does
// not start a valid shortest-form sequence (that byte alone is consumed, so
// a Latin-1 or CP437 name from an old zip keeps its ASCII letters).
char32_t next_code_point(std::string_view text, std::size_t& at);
void append_utf8(std::string& out, char32_t cp);
// What XML 1.0 forbids (C0 controls but tab, LF, CR; U+FFFE, U+FFFF), and
// DEL and the C1 controls, which no name or message means and HTML calls
// parse errors.
bool markup_forbidden(char32_t cp);

// Valid UTF-8 escaped for XML and HTML alike: &<>"' as references, the
// forbidden characters dropped; in an attribute, tab, LF and CR as
// references too (a parser would turn them into spaces).
std::string escape_markup(std::string_view text, bool attribute = false);
inline std::string attr(std::string_view text) { return escape_markup(text, true); }

// A student's text in a CSV field: a leading = + - @ (or tab, CR) would
// make a spreadsheet read a name as a formula (CSV injection), so it gets
// a ' in front, as the spreadsheets' own escape; our own fields never start so.
std::string spreadsheet_safe(const std::string& text);
// One CSV record as RFC 4180 writes it: valid UTF-8, each field quoted when
// it holds a comma, a quote or a line break (quotes doubled), CRLF after.
std::string csv_row(const std::vector<std::string>& fields);

// --- A student's steps (class_outputs.cpp) --------------------------------

enum class Cell { Empty, Pass, Fail, Waiting, NotApplicable, Error };

Cell cell_of(const StepResult& step);
// The result of the exercise's step `index` in a graded report: the report's
// steps are the exercise's in order (read_report_json checks it), found by
// id should one be missing. Null when not graded or not there.
const StepResult* step_of(const Exercise& exercise, const StudentResult& student, std::size_t index);

// "file:line: message" (no line for the file as a whole), the checker's own
// messages in `language`; log_text is one such line per message.
std::string log_line(const ShaderMessage& m, Language language);
std::string log_text(const std::vector<ShaderMessage>& log, Language language);
// Why a graded student's steps were not judged, one line: the first error
// step's message ("the shaders did not build"); empty when none.
std::string graded_problem(const Exercise& exercise, const StudentResult& student, Language language);
// A score in a sentence or on the page: 4.5 / 4,5 as each language writes it
// (the CSV, the JSON and the JUnit properties keep the point).
std::string score_text(double score, Language language);
// "Kovács Éva (123456)": the name (or the folder) and the id when there is one.
std::string display_name(const StudentResult& student);

}  // namespace lightlab::output_text
