// The names a student's shaders may use for the exercise's interface
// (Exercise::interface, the exercise file's "interface"): the course's own
// code writes vs_in_normal and vs_out_tex0 where the sheet writes
// vs_in_norm and vs_out_tex, a vec3 light_pos for a point light, or a
// light_dir for a directional one. Which of them a shader uses is read from
// its text here; the checker's own stages then use the student's names.
// Also: the names a shader declares that LightLab never sets, with the
// nearest known name (a warning, not a failure). No GL.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/student_files.hpp"

#include <string>
#include <vector>

namespace lightlab {

// One declaration of the shader's own (comments ignored): `storage` is
// "uniform", "in" or "out" (a layout qualifier before it is allowed).
struct Declaration {
    std::string storage, type, name;
    int line = 0;  // 1-based
};
std::vector<Declaration> declarations(const std::string& text);

// The name of `names` (one interface variable's accepted names) that
// `text` declares with `storage`; empty when none does.
std::string declared_name(const std::string& text, const std::string& storage, const std::vector<std::string>& names);

// `text` with every whole-word `from` replaced by `to`.
std::string rename_word(const std::string& text, const std::string& from, const std::string& to);

// The solution's vertex shader speaking the student fragment shader's
// names: each varying the fragment shader reads by another accepted name
// is renamed so in the solution's text.
std::string with_student_varyings(const std::string& solution_vertex, const std::string& student_fragment,
                                  const ExerciseInterface& interface);

// The name the student's vertex shader gives the output `sheet_name`
// (vs_out_pos, vs_out_norm) among its accepted names: the sheet's when none.
std::string student_varying(const std::string& student_vertex, const std::string& sheet_name,
                            const ExerciseInterface& interface);

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);

// Every uniform, input or output `text` declares that the interface does
// not know (LightLab never sets or reads it), as "file:line: `light_dr` is
// never set by LightLab: did you mean `light_dir`?". gl_ names and the
// fragment output are known.
std::vector<ShaderMessage> unknown_names(const std::string& file, const std::string& text, bool vertex,
                                         const ExerciseInterface& interface, Language language = Language::English);

}  // namespace lightlab
