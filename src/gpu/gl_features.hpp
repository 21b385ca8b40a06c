// What the current GL context is and offers, asked once per context kind:
// desktop OpenGL 3.3 core (Mesa, the lab machines) or OpenGL ES 3.0 (WebGL2
// in a browser, docs/web.md). The shaders are written once as GLSL 3.30;
// under ES their header becomes "#version 300 es" with default precisions,
// and the two things ES 3.0 lacks take another route:
//   - geometry shaders: flat shading lights each triangle in the vertex
//     stage from its three corners (shaders/flat_corners.vert), on an
//     unindexed copy of the mesh (gpu/mesh_buffer.hpp);
//   - texture buffers: the light data and cluster lists go into 2D
//     textures instead (gpu/texture_buffer.hpp).
#pragma once

#include <epoxy/gl.h>

#include <string>

namespace lightlab {

// GL_GEOMETRY_SHADER, which ES 3.0's headers do not declare; used only
// where gl_has_geometry_shaders().
#ifdef GL_GEOMETRY_SHADER
constexpr GLenum kGeometryShaderStage = GL_GEOMETRY_SHADER;
#else
constexpr GLenum kGeometryShaderStage = 0x8DD9;
#endif

// GL_TEXTURE_BUFFER and glTexBuffer, which ES 3.0's headers do not
// declare either; used only where gl_has_texture_buffers().
#ifdef GL_TEXTURE_BUFFER
constexpr GLenum kTextureBufferTarget = GL_TEXTURE_BUFFER;
constexpr GLenum kMaxTextureBufferSize = GL_MAX_TEXTURE_BUFFER_SIZE;
#else
constexpr GLenum kTextureBufferTarget = 0x8C2A;
constexpr GLenum kMaxTextureBufferSize = 0x8C2B;
#endif
void gl_tex_buffer(GLenum internal_format, GLuint buffer);

// True when the current context is OpenGL ES (GL_VERSION "OpenGL ES ...").
bool gl_is_es();

// True where geometry shaders exist (desktop GL 3.2 and later).
bool gl_has_geometry_shaders();

// True where texture buffers exist and are used: desktop GL 3.1 and later,
// unless LIGHTLAB_TEXTURE_ROWS=1 is set in the environment, which takes the
// browser's 2D-texture route on the desktop too, to test and measure it
// where no browser runs (docs/performance.md).
bool gl_has_texture_buffers();

// The first line(s) every shader starts with in this context: "#version
// 330 core", or "#version 300 es" and the default precisions ES needs
// (highp throughout: the lab's numbers must match the CPU reference);
// the text is gpu/glsl_header.hpp's.
const std::string& glsl_header();

// `source` with its "#version ..." line, whatever version it says, replaced
// by glsl_header(), at the top (gpu/glsl_header.hpp's replace_glsl_version).
std::string with_glsl_header(const std::string& source);

}  // namespace lightlab
