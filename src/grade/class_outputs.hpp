// The files `lightlab grade SUBMISSIONS --out DIR` writes from one
// ClassResults (grades.csv, Moodle's grading worksheet, junit.xml,
// results.json, report.html), and the ones `lightlab check DIR --gradescope
// FILE --junit FILE` writes for one student (docs/grading.md). Pure
// functions returning the text: no files, no GL; the page is
// grade/class_report_html.cpp, the others grade/class_outputs.cpp. The data
// is grade/class_results.hpp; the texts of the steps are exercise/report.hpp's,
// in the class's language (results.language) or, for one student, the
// report's.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/report.hpp"
#include "grade/class_results.hpp"

#include <string>
#include <vector>

namespace lightlab {

// One step's cell in the class table, grades.csv and the summary: "pass",
// "fail" (a judged wrong picture), "waiting", "n/a", or "error" (the step
// could not be judged: StepResult::failure, the shaders did not build or
// finish).
const char* step_cell(const StepResult& step);

// A student's score: report_score() of a graded student's report, 0 when
// not graded. Every output and `grade`'s summary line use it, so none can
// disagree with the steps it shows.
double student_score(const Exercise& exercise, const StudentResult& student);

// A score as the CSV and the page write it: up to 3 decimals, no trailing
// zeros ("7", "7.5", "0.333").
std::string format_score(double score);

// RFC 4180 (CRLF, quoted where needed), UTF-8 without a BOM: one row per
// student, "name,id,identifier,folder,score,max,status,<step ids>,mistakes,problem".
std::string grades_csv(const Exercise& exercise, const ClassResults& results);
// Moodle's offline grading worksheet, for the assignment's "Upload grading
// worksheet" (assignfeedback_offline): RFC 4180 as grades_csv, with the
// columns "Identifier" ("Participant 123456"), "Full name", "Grade" (the
// score; 0 when not graded), "Maximum Grade", "Last modified (grade)"
// (empty) and "Feedback comments" (one line in results.language: the score,
// the failed steps with their mistakes, the waiting ones, or the problem).
// One row per student with an id: without Moodle's participant number a
// row cannot be matched. Moodle finds the columns by its own words in the
// teacher's language: these are English Moodle's, so a teacher whose
// Moodle speaks another language switches it to English to upload, and the
// comments column is read only where the assignment has feedback comments.
std::string moodle_worksheet_csv(const Exercise& exercise, const ClassResults& results);
// JUnit XML: one <testsuite> per student, one <testcase> per step.
std::string junit_xml(const Exercise& exercise, const ClassResults& results);
// The same for one student (`check --junit`), in the report's language.
std::string junit_xml(const Exercise& exercise, const StudentResult& student);
// Everything, for tools: identical bytes for the same results except in "timing".
std::string results_json(const Exercise& exercise, const ClassResults& results);
// One self-contained page (no network) for the teacher: the summary, the
// class table, identical submissions, a section per student.
std::string report_html(const Exercise& exercise, const ClassResults& results);
// Gradescope's autograder results.json for one student, in the report's language.
std::string gradescope_json(const Exercise& exercise, const StudentResult& student);

// Per-step counts over the graded students and the commonest mistakes,
// used by the HTML and the JSON.
struct StepSummary {
    std::string id;
    int passed = 0, failed = 0, waiting = 0, not_applicable = 0, error = 0;
};
// A mistake and how many graded students made it (once per student,
// whichever steps it failed): most frequent first, then by id.
struct MistakeCount {
    std::string id;
    int count = 0;
};
struct ClassSummary {
    std::vector<StepSummary> steps;  // the exercise's, in its order
    std::vector<MistakeCount> mistakes;
    int graded = 0, not_graded = 0;
};
ClassSummary summarize(const Exercise& exercise, const ClassResults& results);

}  // namespace lightlab
