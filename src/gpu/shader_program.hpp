// GLSL programs built from files under shaders/, with `#include "file"`
// resolved by us (GLSL 3.30 has none) and compile errors reported as
// "shaders/phong.frag:12: error ..." for the file the line really is in.
#pragma once

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace lightlab {

struct ShaderError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ShaderSource {
    GLenum stage;       // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
    std::string path;   // file under the shader folder
};

// One stage given as text, compiled exactly as it is: no file is read, no
// #include expanded, no header put in (a student's shaders: StudentProgram).
struct ShaderText {
    GLenum stage;
    std::string text;
};

// A vertex input's location, bound by name before linking
// (glBindAttribLocation); a layout(location = ...) in the shader wins, and
// a name the shader does not declare is ignored.
struct AttributeLocation {
    std::string name;
    GLuint location;
};

// What failed in a build from texts: the driver's own logs, as they are.
struct ShaderBuildError : ShaderError {
    ShaderBuildError(std::vector<std::string> compile, std::string link);
    std::vector<std::string> compile_logs;  // one per stage, in order: "" where it compiled
    std::string link_log;                   // set when every stage compiled and the link failed
};

class ShaderProgram {
public:
    ShaderProgram() = default;
    // Compiles and links; throws ShaderError with every message mapped to
    // file:line. `shader_dir` is where sources and includes live. `defines`
    // ("#define X 1\n" lines) go right after each stage's #version line, for
    // specialised variants of the same files.
    ShaderProgram(const std::string& shader_dir, const std::vector<ShaderSource>& sources,
                  const std::string& defines = "");
    // Compiles every stage from its text (all of them, so that each log is
    // there), binds the attribute locations, links. Throws ShaderBuildError.
    static ShaderProgram from_texts(const std::vector<ShaderText>& stages,
                                    const std::vector<AttributeLocation>& attributes);
    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& o) noexcept;
    ShaderProgram& operator=(ShaderProgram&& o) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    bool valid() const { return program_ != 0; }
    GLuint id() const { return program_; }
    void use() const { glUseProgram(program_); }

    // Every file the program was built from, includes too (for hot reload).
    const std::vector<std::string>& files() const { return files_; }

    // Named setters; a name the linker removed is silently skipped (as GL does).
    GLint location(const char* name);
    void set(const char* name, int v) { glUniform1i(location(name), v); }
    void set(const char* name, bool v) { glUniform1i(location(name), v ? 1 : 0); }
    void set(const char* name, float v) { glUniform1f(location(name), v); }
    void set(const char* name, const glm::vec3& v) { glUniform3f(location(name), v.x, v.y, v.z); }
    void set(const char* name, const glm::vec4& v) { glUniform4f(location(name), v.x, v.y, v.z, v.w); }
    void set(const char* name, const glm::mat4& m) { glUniformMatrix4fv(location(name), 1, GL_FALSE, &m[0][0]); }
    void bind_uniform_block(const char* name, GLuint binding);

private:
    GLuint program_ = 0;
    std::vector<std::string> files_;
    std::unordered_map<std::string, GLint> locations_;  // cached: no lookups per frame
};

// Exposed for tests: expand includes of `path`, recording in `files` the file
// of each source-string number used in the emitted #line directives.
std::string expand_includes(const std::string& shader_dir, const std::string& path,
                            std::vector<std::string>& files);

// Exposed for tests: rewrite a driver log's "N:L(C)" / "N(L)" positions as
// "file:L" using the file list of expand_includes.
std::string map_log_to_files(const std::string& log, const std::vector<std::string>& files);

}  // namespace lightlab
