// What the current GL context is and offers, asked once per context kind:
// desktop OpenGL 3.3 core (Mesa, the lab machines) or OpenGL ES 3.0 (WebGL2
// in a browser, docs/web.md). The shaders are written once as GLSL 3.30;
// under ES their header becomes "#version 300 es" with default precisions,
// and the two things ES 3.0 lacks take another route:
//   - geometry shaders: flat shading lights each triangle in the vertex
//     stage from its three corners (shaders/flat_corners.vert), on an
//     unindexed copy of the mesh (gpu/mesh_buffer.hpp);
//   - texture buffers: none needed on either (gpu/texture_buffer.hpp keeps
//     its lists in 2D textures).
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

// True when the current context is OpenGL ES (GL_VERSION "OpenGL ES ...").
bool gl_is_es();

// True where geometry shaders exist (desktop GL 3.2 and later).
bool gl_has_geometry_shaders();

// The first line(s) every shader starts with in this context: "#version
// 330 core", or "#version 300 es" and the default precisions ES needs
// (highp throughout: the lab's numbers must match the CPU reference).
const std::string& glsl_header();

// `source` with its "#version ..." line replaced by glsl_header(), at the top.
std::string with_glsl_header(const std::string& source);

}  // namespace lightlab
