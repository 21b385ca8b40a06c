// `lightlab grade SUBMISSIONS --out DIR`: a whole class checked, N
// students at a time, each in a child process with a time limit
// (app/student_draw.hpp), the CPU references drawn once for the run; the
// submissions found by grade/submissions.hpp, the outputs (grades.csv,
// moodle_worksheet.csv, report.html, junit.xml, results.json) written by
// grade/class_outputs.hpp.
// docs/grading.md is the teacher's page.
#pragma once

#include "scene/language.hpp"

#include <string>

namespace CLI {
class App;
}

namespace lightlab {

struct GradeConfig {
    std::string submissions;    // a folder of students' folders, or a .zip of it (Moodle's export)
    std::string out_dir;        // DIR: the outputs, the shaders checked, the failed steps' pictures
    std::string exercise_path;  // empty: data_dir()/exercises/lights.json
    int jobs = 0;               // students checked at once; 0: the machine's cores
    double timeout_seconds = 10.0;  // per student
    Language language = Language::English;
};

CLI::App* add_grade_command(CLI::App& app, GradeConfig& cfg);

// 0: every submission was graded (whatever the scores); 1: some could not
// be graded (no shaders, several candidates, a refused archive: listed);
// 2: a bad command line or input (no such SUBMISSIONS, a bad exercise
// file, a DIR that cannot be written or holds something else).
int run_grade(const GradeConfig& cfg);

}  // namespace lightlab
