// Building the student's two shaders from their text (issue 20): read and
// checked (exercise/student_files.hpp: no BOM, no #include, a #version),
// each stage compiled on its own so that its driver log is read with its
// own file name (exercise/shader_log.hpp), the vertex inputs bound by name,
// linked. Never through ShaderProgram's files and #include: nothing of the
// checking machine's files reaches the compiler or the log. Used by
// StudentProgram (student_program.hpp), which then checks the interface.
#pragma once

#include "exercise/exercise.hpp"
#include "exercise/student_files.hpp"
#include "gpu/shader_program.hpp"

#include <string>
#include <vector>

namespace lightlab {

struct StudentBuild {
    ShaderProgram program;                // valid() when it built
    std::vector<ShaderMessage> log;       // why not: the files, the compile or the link
    std::vector<ShaderMessage> warnings;  // built as another text than written (no #version, ...)
    std::string vertex_text, fragment_text;  // the student's texts, lines as in the files (no BOM, LF)
};

// The vertex inputs bound by name before linking (every name the
// interface accepts, at its mesh attribute's location): a file without
// layout(location = ...) still gets the mesh's positions, normals and
// texture coordinates, as the course's C++ binds them.
std::vector<AttributeLocation> attribute_locations(const ExerciseInterface& interface);

// Two files as read (read_shader_file: a problem is the log) built.
// Needs a current GL context.
StudentBuild build_student_files(const ShaderFile& vertex, const ShaderFile& fragment,
                                 const std::vector<AttributeLocation>& locations);

// The two texts (the student's, or a copy of them: the loop guard's) built
// the same way; throws ShaderBuildError, or ShaderError for a text that
// prepare_shader_text refuses.
ShaderProgram build_student_texts(const std::string& vertex_file, const std::string& vertex_text,
                                  const std::string& fragment_file, const std::string& fragment_text,
                                  const std::vector<AttributeLocation>& locations);

}  // namespace lightlab
