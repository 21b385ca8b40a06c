// The context's kind and the shader header it takes.
#include "gpu/gl_features.hpp"

#include "gpu/glsl_header.hpp"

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

const std::string& glsl_header() { return glsl_header_text(gl_is_es()); }

// Whatever version the file's line says (a student's 130, 150 or 330 too):
// the context's header takes its place (gpu/glsl_header.hpp).
std::string with_glsl_header(const std::string& source) { return replace_glsl_version(source, glsl_header()); }

}  // namespace lightlab
