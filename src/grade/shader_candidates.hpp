// Which of a student's files are their shaders, inside grade/ only: the
// vertex and fragment candidates by name, refused when binary, and exactly
// one of each chosen (with a note when among several), or the problem that
// says why none can be. See also grade/archive_listing.hpp (the entries).
#pragma once

#include "grade/archive_listing.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lightlab::grade_detail {

enum class Stage { Vertex, Fragment };

// Which stage a file's name says it is: .vert .vs .vsh / .frag .fs .fsh,
// or .glsl with "vert" in the stem or a stem ending in "vs" ("frag",
// "pixel", "fs" for a fragment shader); none when it says neither or both.
std::optional<Stage> candidate_stage(const std::string& file_name);

// After a candidate's bytes are read: refused when binary (a NUL, a
// control byte, not UTF-8), its bytes dropped.
void check_candidate(Entry& e);

struct Choice {
    const Entry* chosen = nullptr;
    std::string problem;  // none, or several that differ
    bool none = false;
    std::optional<std::string> note;
};

// One shader for `stage` among the usable candidates: the only one, or
// several with the same bytes, or the ones named as the exercise names its
// file (`exercise_file`) when those agree; otherwise a problem.
Choice choose(Stage stage, const std::vector<Entry>& entries, const std::string& exercise_file);

}  // namespace lightlab::grade_detail
