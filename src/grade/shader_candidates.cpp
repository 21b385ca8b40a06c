// Which of a student's files are their shaders (see shader_candidates.hpp):
// a candidate by its name, refused when its bytes are no text, and one
// vertex and one fragment shader chosen only when the choice is clear.
#include "grade/shader_candidates.hpp"

#include "exercise/student_files.hpp"
#include "grade/submission_text.hpp"

#include <algorithm>

namespace lightlab::grade_detail {

namespace {

// Why a file with these bytes is no shader text: binary (check_shader_text's
// test: a control byte or not UTF-8), or a NUL; none when it is text.
std::optional<std::string> binary_problem(const std::string& file, const std::string& bytes) {
    if (bytes.find('\0') != std::string::npos) return "not a text file (a NUL byte)";
    const std::optional<ShaderMessage> m = check_shader_text(file, bytes);
    if (m && m->message.rfind("not a text file", 0) == 0) return m->message;
    return std::nullopt;
}

}  // namespace

std::optional<Stage> candidate_stage(const std::string& file_name) {
    const std::string name = lower(file_name);
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0) return std::nullopt;
    const std::string ext = name.substr(dot + 1), stem = name.substr(0, dot);
    if (ext == "vert" || ext == "vs" || ext == "vsh") return Stage::Vertex;
    if (ext == "frag" || ext == "fs" || ext == "fsh") return Stage::Fragment;
    if (ext != "glsl") return std::nullopt;
    const bool vertex = stem.find("vert") != std::string::npos || ends_with(stem, "vs");
    const bool fragment =
        stem.find("frag") != std::string::npos || stem.find("pixel") != std::string::npos || ends_with(stem, "fs");
    if (vertex == fragment) return std::nullopt;
    return vertex ? Stage::Vertex : Stage::Fragment;
}

void check_candidate(Entry& e) {
    if (auto why = binary_problem(e.parts.back(), e.bytes)) {
        e.refused = *why + ", skipped";
        e.bytes.clear();
        e.has_bytes = false;
    }
}

Choice choose(Stage stage, const std::vector<Entry>& entries, const std::string& exercise_file) {
    const char* what = stage == Stage::Vertex ? "vertex shader" : "fragment shader";
    std::vector<const Entry*> candidates;
    std::vector<std::string> refused;
    for (const Entry& e : entries) {
        if (e.folder || candidate_stage(e.parts.back()) != stage) continue;
        if (e.has_bytes && !e.refused)
            candidates.push_back(&e);
        else
            refused.push_back(e.shown);
    }
    std::sort(candidates.begin(), candidates.end(), [](const Entry* a, const Entry* b) { return a->shown < b->shown; });
    std::vector<std::string> names;
    for (const Entry* c : candidates) names.push_back(c->shown);
    const std::size_t dot = exercise_file.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : " (" + exercise_file.substr(dot) + ")";
    Choice out;
    if (candidates.empty()) {
        out.none = true;
        out.problem = refused.empty() ? "no " + std::string(what) + ext + " found"
                                      : "no usable " + std::string(what) + ext + " found (refused: " +
                                            listed(refused) + ", see the notes)";
        return out;
    }
    const auto same_bytes = [](const std::vector<const Entry*>& list) {
        return std::all_of(list.begin(), list.end(), [&](const Entry* c) { return c->bytes == list[0]->bytes; });
    };
    if (same_bytes(candidates)) {
        out.chosen = candidates[0];
        if (candidates.size() > 1)
            out.note = "used " + names[0] + " (the same bytes as " +
                       listed(std::vector<std::string>(names.begin() + 1, names.end())) + ")";
        return out;
    }
    std::vector<const Entry*> named;  // named exactly as the exercise names it, in any folder
    for (const Entry* c : candidates)
        if (lower(c->parts.back()) == lower(exercise_file)) named.push_back(c);
    if (!named.empty() && same_bytes(named)) {
        out.chosen = named[0];
        out.note = "chose " + named[0]->shown + " among " + listed(names);
        return out;
    }
    out.problem = "several " + std::string(what) + "s: " + listed(names) + " (rename or remove all but one)";
    return out;
}

}  // namespace lightlab::grade_detail
