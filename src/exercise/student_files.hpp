// The student's two shader files: reading them with clear messages for what
// would otherwise confuse the driver (empty, binary, absurdly long, no
// main), the compile log as file:line entries, the fixed interface's names
// and types, and the starting point `lightlab exercise new` writes. No GL.
#pragma once

#include <optional>
#include <string>
#include <utility>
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

// One of the student's files made ready for a compiler (issue 20), from
// its text as check_shader_text accepted it:
//   - a UTF-8 byte-order mark at the start is removed, CRLF becomes LF: the
//     lines stay the student's lines;
//   - nothing may reach another file: `#include`, an `#extension` of an
//     include extension (GL_ARB_shading_language_include,
//     GL_GOOGLE_include_directive) and `#line` (which could name one, and
//     would make the messages' lines another file's) are refused, one
//     message at the directive's line, before any compiler sees the text;
//   - the #version line goes first, with `#line 1` after it; a file without
//     one is compiled as `#version 330 core`, and a version the exercise's
//     OpenGL 3.3 core does not take as written (accepted_glsl_version) too,
//     each with a warning.
struct PreparedShader {
    std::string text;      // the student's text: no BOM, LF line ends, every line where it was
    std::string compiled;  // what the compiler is given (its #version replaced again in a browser)
    std::vector<ShaderMessage> warnings;
    std::optional<ShaderMessage> problem;  // refused: `compiled` is empty and nothing is compiled
};
PreparedShader prepare_shader_text(const std::string& file, const std::string& text);

// Whether `#version NUMBER PROFILE` (PROFILE may be empty) is compiled as the
// student wrote it in an OpenGL 3.3 core context: 140, 150 and 330, with no
// profile or `core`. Older versions are not offered by a core profile
// (Mesa: "GLSL 1.30 is not supported"), newer ones not by the exercise's
// OpenGL 3.3, ES ones not by a desktop context.
bool accepted_glsl_version(int number, const std::string& profile);

// The log of a failed compile or link as ShaderProgram reports it
// ("shaders/lights.frag:12: error: ...", or "A + B: link error: ...") split
// into messages; a link message names the stage's file where it says which.
std::vector<ShaderMessage> parse_shader_log(const std::string& log, const std::string& vertex_file,
                                            const std::string& fragment_file);

// `text` with its comments blanked, newlines kept (lines still count, and
// every offset is the same).
std::string without_comments(const std::string& text);

// The first line (1-based) of `text` where `name` appears as a whole word
// outside comments; 0 when nowhere.
int find_name_line(const std::string& text, const std::string& name);

// The starting point (the sheet's example program): every uniform declared,
// only gl_Position and the texture coordinates in the vertex shader and only
// the texture in the fragment shader, with bilingual comments naming the steps.
std::string skeleton_vertex_shader();
std::string skeleton_fragment_shader();

}  // namespace lightlab
