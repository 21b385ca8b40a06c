// The student's two shader files: reading them with clear messages for what
// would otherwise confuse the driver (empty, binary, absurdly long, no
// main), the compile log as file:line entries, the fixed interface's names
// and types, and the starting point `lightlab exercise new` writes. No GL.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace lightlab {

// One message of the compile log; line 0: the file as a whole (a link error).
struct ShaderMessage {
    std::string file;  // "lights.frag", as in the student's folder
    int line = 0;
    std::string message;
};

constexpr std::size_t kMaxShaderBytes = 256u << 10;  // a lab's shader is a few KiB

// A problem with the text itself, before any compiler sees it: empty,
// binary (a NUL or another control byte, or not UTF-8), longer than
// kMaxShaderBytes, or without a `void main(`. Empty when it may be compiled.
std::optional<ShaderMessage> check_shader_text(const std::string& file, const std::string& text);

// Read DIR/file. The message when it cannot be read (missing, a folder).
struct ShaderFile {
    std::string file, text;
    std::optional<ShaderMessage> problem;
};
ShaderFile read_shader_file(const std::string& dir, const std::string& file);

// The log of a failed compile or link as ShaderProgram reports it
// ("shaders/lights.frag:12: error: ...", or "A + B: link error: ...") split
// into messages; a link message names the stage's file where it says which.
std::vector<ShaderMessage> parse_shader_log(const std::string& log, const std::string& vertex_file,
                                            const std::string& fragment_file);

// The fixed interface (issue 12, docs/exercise.md): names and GLSL types.
struct InterfaceName {
    const char* name;
    const char* glsl_type;
    bool vertex;  // a vertex-stage name (else fragment)
    int location;  // vertex inputs' layout location; -1 otherwise
};
const std::vector<InterfaceName>& exercise_uniforms();
const std::vector<InterfaceName>& exercise_vertex_inputs();

// The first line (1-based) of `text` where `name` appears as a whole word
// outside comments; 0 when nowhere.
int find_name_line(const std::string& text, const std::string& name);

// The starting point (the sheet's example program): every uniform declared,
// only gl_Position and the texture coordinates in the vertex shader and only
// the texture in the fragment shader, with bilingual comments naming the steps.
std::string skeleton_vertex_shader();
std::string skeleton_fragment_shader();

}  // namespace lightlab
