// A Mesh on the GPU: one VAO with interleaved position, normal, uv
// (attribute locations 0, 1, 2, 3 = tangent, as the shaders declare them).
// Where GL has no geometry shaders (WebGL2, gpu/gl_features.hpp) a second,
// unindexed VAO gives every corner its triangle's three corners
// (locations 4, 5, 6) for flat shading (shaders/flat_corners.vert).
#pragma once

#include "scene/mesh.hpp"

#include <epoxy/gl.h>

namespace lightlab {

class MeshBuffer {
public:
    MeshBuffer() = default;
    explicit MeshBuffer(const Mesh& mesh);
    ~MeshBuffer();
    MeshBuffer(MeshBuffer&& o) noexcept { *this = std::move(o); }
    MeshBuffer& operator=(MeshBuffer&& o) noexcept;
    MeshBuffer(const MeshBuffer&) = delete;
    MeshBuffer& operator=(const MeshBuffer&) = delete;

    // The triangles; `flat`: for the flat shading program (the corners' VAO
    // where there is one).
    void draw(bool flat = false) const;
    GLsizei index_count() const { return index_count_; }

private:
    void release();
    void upload_corners(const Mesh& mesh);
    GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
    GLsizei index_count_ = 0;
    GLuint corners_vao_ = 0, corners_vbo_ = 0;  // 0 where flat.geom runs
};

}  // namespace lightlab
