// The student's shaders built from their text (see student_build.hpp).
#include "gpu/student_build.hpp"

#include "exercise/shader_log.hpp"
#include "gpu/gl_features.hpp"
#include "gpu/glsl_header.hpp"

namespace lightlab {

namespace {

// The prepared text in this context: in a browser (OpenGL ES 3.0) every
// desktop #version the student may write becomes 300 es with its
// precisions, as the lab's own shaders do (gpu/glsl_header.hpp); the
// `#line 1` after it keeps the student's line numbers.
// Uniform initializers (the course's own shaders have them) are taken out
// there too: GLSL ES 3.00 has none.
std::string for_context(const PreparedShader& p) {
    return gl_is_es() ? with_glsl_header(without_uniform_initializers(p.compiled)) : p.compiled;
}

}  // namespace

std::vector<AttributeLocation> attribute_locations(const ExerciseInterface& interface) {
    std::vector<AttributeLocation> out;
    for (const InterfaceVariable& input : interface.inputs)
        for (const std::string& name : input.names) out.push_back({name, GLuint(input.location)});
    return out;
}

ShaderProgram build_student_texts(const std::string& vertex_file, const std::string& vertex_text,
                                  const std::string& fragment_file, const std::string& fragment_text,
                                  const std::vector<AttributeLocation>& locations) {
    const PreparedShader vs = prepare_shader_text(vertex_file, vertex_text);
    const PreparedShader fs = prepare_shader_text(fragment_file, fragment_text);
    for (const PreparedShader* p : {&vs, &fs})
        if (p->problem) throw ShaderError(p->problem->file + ":" + std::to_string(p->problem->line) + ": " + p->problem->message);
    return ShaderProgram::from_texts({{GL_VERTEX_SHADER, for_context(vs)}, {GL_FRAGMENT_SHADER, for_context(fs)}},
                                     locations);
}

StudentBuild build_student_files(const ShaderFile& vf, const ShaderFile& ff,
                                 const std::vector<AttributeLocation>& locations) {
    StudentBuild out;
    const std::string& vertex_file = vf.file;
    const std::string& fragment_file = ff.file;
    // --- The files as text: what is no shader, or reaches another file, stops here ---
    for (const ShaderFile* f : {&vf, &ff})
        if (f->problem) out.log.push_back(*f->problem);
    if (!out.log.empty()) return out;
    const PreparedShader vs = prepare_shader_text(vertex_file, vf.text);
    const PreparedShader fs = prepare_shader_text(fragment_file, ff.text);
    for (const PreparedShader* p : {&vs, &fs}) {
        if (p->problem) out.log.push_back(*p->problem);
        out.warnings.insert(out.warnings.end(), p->warnings.begin(), p->warnings.end());
    }
    out.vertex_text = vs.text;
    out.fragment_text = fs.text;
    if (!out.log.empty()) return out;

    // --- Compile each stage, then link ---
    try {
        out.program = ShaderProgram::from_texts({{GL_VERTEX_SHADER, for_context(vs)}, {GL_FRAGMENT_SHADER, for_context(fs)}},
                                                locations);
    } catch (const ShaderBuildError& e) {
        const std::string* files[] = {&vertex_file, &fragment_file};
        for (std::size_t i = 0; i < e.compile_logs.size() && i < 2; ++i)  // each log in its own file's name
            if (!e.compile_logs[i].empty()) {
                const std::vector<ShaderMessage> m = parse_compile_log(e.compile_logs[i], *files[i]);
                out.log.insert(out.log.end(), m.begin(), m.end());
            }
        if (!e.link_log.empty()) out.log = parse_link_log(e.link_log, vertex_file, fragment_file);
        if (out.log.empty()) out.log.push_back({fragment_file, 0, e.what()});
    }
    return out;
}

}  // namespace lightlab
