// What `lightlab grade` found for a class (docs/grading.md): one result per
// student, as the outputs (grade/class_outputs.hpp) write it. The
// submissions are found and unpacked by grade/submissions.hpp, checked by
// the exercise checker (exercise/judge.hpp) in app/grade_command.cpp.
// No GL, no files read here.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/report.hpp"

#include <string>
#include <vector>

namespace lightlab {

// A shader file that was checked: where it was in the submission, and its
// SHA-256 (lower-case hex), so that the report says which files it judged.
struct CheckedFile {
    std::string path;    // relative to the student's submission ("week8/Lights.frag")
    std::string sha256;  // 64 hex digits
};

// The three pictures of one failed step in one scene, as PNG bytes (the
// HTML report embeds them; `grade` also writes them under DIR/pictures/).
struct StepPictures {
    std::string step;   // the step's id
    std::string scene;  // the scene's name
    std::string student_png, reference_png, difference_png;
};

struct StudentResult {
    std::string name;    // "Kovács Éva": from Moodle's folder name, or the folder's own name
    std::string id;      // Moodle's participant number ("123456"); empty when the name has none
    std::string folder;  // the student's folder or file prefix as it was in SUBMISSIONS
    // Graded: the checker ran (whatever it found: compile errors and time-outs
    // are graded, with score 0). Not graded: no shaders to check, several
    // candidates, or the submission refused; `problem` says why, one line.
    bool graded = false;
    std::string problem;
    // What was refused or skipped in the submission (an entry with "..", a
    // symlink, a binary file, ...), one line each, and which files were seen
    // when no single pair could be chosen.
    std::vector<std::string> notes;
    std::vector<CheckedFile> files;  // the vertex and the fragment shader, in that order, when found
    CheckReport report;              // when graded
    std::vector<StepPictures> pictures;  // judged failed steps
    double seconds = 0.0;                // this student's check: results.json's "timing" only
};

// Students whose two shaders are the same text once comments and whitespace
// are removed: a hint to the teacher, not a verdict.
struct IdenticalGroup {
    std::vector<std::size_t> students;  // into ClassResults::students, in their order
};

struct ClassResults {
    std::string exercise_id;       // Exercise::name
    std::string exercise_file;     // the exercise file used
    std::string lightlab_version;  // LIGHTLAB_VERSION
    std::string gl_renderer;       // GL_RENDERER of the checking context ("llvmpipe (LLVM 15.0.6, 256 bits)")
    std::string submissions;       // SUBMISSIONS as given
    Language language = Language::English;
    std::vector<StudentResult> students;  // sorted by name, then id, then folder
    std::vector<IdenticalGroup> identical;
    // What was refused in SUBMISSIONS outside any student's folder (an
    // absolute path in the class zip), one line each.
    std::vector<std::string> notes;
    double seconds = 0.0;  // the whole run: "timing" only
    int jobs = 1;          // "timing" only
};

}  // namespace lightlab
