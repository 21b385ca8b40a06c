// A Mesh on the GPU: one VAO with interleaved position, normal, uv
// (attribute locations 0, 1, 2, 3 = tangent, as the shaders declare them).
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

    void draw() const;
    GLsizei index_count() const { return index_count_; }

private:
    void release();
    GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
    GLsizei index_count_ = 0;
};

}  // namespace lightlab
