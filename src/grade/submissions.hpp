// A class's submissions for `lightlab grade SUBMISSIONS --out DIR`
// (docs/grading.md): Moodle's "Download all submissions" zip or a folder
// of one folder per student, read with limits (zips from memory, never
// extracted), each student's vertex and fragment shader chosen by name and
// copied alone into a folder of their own. The input is hostile: nothing in
// it makes us read the grader's files or write outside the work folder.
// See also grade/class_results.hpp (what the grading reports), no GL here.
#pragma once

#include "exercise/student_files.hpp"
#include "grade/class_results.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

// SUBMISSIONS is no class (missing, neither a folder nor a zip, an
// unreadable zip, a class zip over the limits); what() is one line,
// "path: problem".
struct SubmissionError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Each archive (the class zip, each zip inside) is refused whole beyond
// these; so is each zip inside once one student's zips together pass them
// (zips of zips cannot multiply the work), and a student's folder in the
// folder input is read no further. Only what is read counts: candidates
// and zips; other files are listed, never unpacked.
struct SubmissionLimits {
    std::uint64_t max_unpacked_bytes = 64ull << 20;  // per archive (the class zip, and each zip inside): refused beyond
    std::size_t max_entries = 10000;                 // per archive
    // A bigger file is skipped with a note; never read past it (a zip
    // header's size is not trusted).
    std::uint64_t max_file_bytes = kMaxShaderBytes;
    int max_nesting = 3;  // zips inside zips
};

struct Submission {
    std::string name, id, folder;  // as in StudentResult (grade/class_results.hpp)
    // A folder made under the work folder holding exactly the exercise's
    // vertex_file and fragment_file, with the chosen shaders' bytes; empty
    // when the submission cannot be graded.
    std::string dir;
    // The chosen vertex then fragment shader (both, or none when `dir` is
    // empty): the path relative to the submission, the SHA-256 of its bytes.
    std::vector<CheckedFile> files;
    std::string problem;             // one line: why it cannot be graded; empty when `dir` is set
    std::vector<std::string> notes;  // one line each: what was refused or skipped, a choice among candidates
    std::string fingerprint;         // shader_fingerprint() of the two texts; empty when not gradable
};

struct ClassSubmissions {
    std::vector<Submission> students;  // sorted by name, then id, then folder
    std::vector<std::string> notes;    // the class's own: an entry outside any student, the folder descended into
};

// SUBMISSIONS: a folder with one folder per student, or a .zip of that
// (Moodle's, with or without its "folders" option; a zip whose root is one
// folder that is no student's is descended into). Each gradable student's
// two shaders are written to work_dir/<NNN-name[-id]>/<vertex_file,
// fragment_file> (work_dir is made when missing). Throws SubmissionError.
ClassSubmissions collect_submissions(const std::string& submissions, const std::string& work_dir,
                                     const std::string& vertex_file, const std::string& fragment_file,
                                     const SubmissionLimits& limits = {});

// Moodle's names: the folder "Full Name_123456_assignsubmission_file_"
// (also _onlinetext_ and the other plugins), or with "folders" off the file
// "Full Name_123456_assignsubmission_file_lights.frag". Any other name is
// the student's name, with an empty id.
struct StudentName {
    std::string name, id;
};
StudentName parse_student_name(const std::string& entry);

// The SHA-256 of `bytes`, 64 lower-case hex digits.
std::string sha256_hex(std::string_view bytes);

// The SHA-256 of the two texts with comments (without_comments), a leading
// byte-order mark and all whitespace removed: equal for the same program
// written out differently.
std::string shader_fingerprint(const std::string& vertex_text, const std::string& fragment_text);

// The groups of 2 or more students with the same non-empty fingerprint:
// indices into `students` in order, groups in the order of their first.
std::vector<IdenticalGroup> identical_groups(const std::vector<Submission>& students);

}  // namespace lightlab
