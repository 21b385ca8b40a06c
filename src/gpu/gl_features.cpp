// The context's kind and the shader header it takes.
#include "gpu/gl_features.hpp"

#include <cstdlib>
#include <cstring>

namespace lightlab {

bool gl_is_es() {
    const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return v && std::strncmp(v, "OpenGL ES", 9) == 0;
}

bool gl_has_geometry_shaders() { return !gl_is_es(); }

bool gl_has_texture_buffers() {
    const char* rows = std::getenv("LIGHTLAB_TEXTURE_ROWS");
    return !gl_is_es() && !(rows && std::strcmp(rows, "1") == 0);
}

void gl_tex_buffer(GLenum internal_format, GLuint buffer) {
#ifdef GL_TEXTURE_BUFFER
    glTexBuffer(GL_TEXTURE_BUFFER, internal_format, buffer);
#else
    (void)internal_format;
    (void)buffer;
#endif
}

const std::string& glsl_header() {
    static const std::string desktop = "#version 330 core\n";
    // ES 3.00 has no default precision for floats in fragment shaders, nor
    // for the integer and shadow samplers; highp everywhere, as desktop GL.
    static const std::string es =
        "#version 300 es\n"
        "precision highp float;\n"
        "precision highp int;\n"
        "precision highp sampler2D;\n"
        "precision highp usampler2D;\n"
        "precision highp sampler2DShadow;\n"
        "precision highp samplerCube;\n";
    return gl_is_es() ? es : desktop;
}

std::string with_glsl_header(const std::string& source) {
    const std::size_t v = source.find("#version");
    if (v == std::string::npos) return source;
    const std::size_t eol = source.find('\n', v);
    // GLSL ES wants #version on the very first line; the files' opening
    // comments come first, so the line moves to the top (the #line after
    // it keeps the messages' line numbers those of the file).
    std::string out = source;
    out.erase(v, eol == std::string::npos ? std::string::npos : eol + 1 - v);
    return glsl_header() + out;
}

}  // namespace lightlab
