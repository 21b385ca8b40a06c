// Mesh upload and draw.
#include "gpu/mesh_buffer.hpp"

#include "gpu/gl_features.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace lightlab {

namespace {

// One corner of a triangle for flat_corners.vert: its position and uv, and
// the triangle's three corners in the triangle's order.
struct CornerVertex {
    glm::vec3 position;
    glm::vec2 uv;
    glm::vec3 corners[3];
};

void attribute(GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(CornerVertex), (void*)offset);
}

}  // namespace

MeshBuffer::MeshBuffer(const Mesh& mesh) : index_count_(GLsizei(mesh.indices.size())) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ebo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void*)offsetof(Vertex, position));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void*)offsetof(Vertex, normal));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void*)offsetof(Vertex, uv));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void*)offsetof(Vertex, tangent));
    glBindVertexArray(0);
    if (!gl_has_geometry_shaders()) upload_corners(mesh);
}

void MeshBuffer::upload_corners(const Mesh& mesh) {
    std::vector<CornerVertex> corners;
    corners.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3 tri[3] = {mesh.vertices[mesh.indices[t]].position, mesh.vertices[mesh.indices[t + 1]].position,
                                  mesh.vertices[mesh.indices[t + 2]].position};
        for (int k = 0; k < 3; ++k)
            corners.push_back({tri[k], mesh.vertices[mesh.indices[t + std::size_t(k)]].uv, {tri[0], tri[1], tri[2]}});
    }
    glGenVertexArrays(1, &corners_vao_);
    glGenBuffers(1, &corners_vbo_);
    glBindVertexArray(corners_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, corners_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners.size() * sizeof(CornerVertex)), corners.data(), GL_STATIC_DRAW);
    attribute(0, 3, offsetof(CornerVertex, position));
    attribute(2, 2, offsetof(CornerVertex, uv));
    for (GLuint k = 0; k < 3; ++k) attribute(4 + k, 3, offsetof(CornerVertex, corners) + k * sizeof(glm::vec3));
    glBindVertexArray(0);
}

MeshBuffer::~MeshBuffer() { release(); }

MeshBuffer& MeshBuffer::operator=(MeshBuffer&& o) noexcept {
    if (this != &o) {
        release();
        std::swap(vao_, o.vao_);
        std::swap(vbo_, o.vbo_);
        std::swap(ebo_, o.ebo_);
        std::swap(index_count_, o.index_count_);
        std::swap(corners_vao_, o.corners_vao_);
        std::swap(corners_vbo_, o.corners_vbo_);
    }
    return *this;
}

void MeshBuffer::release() {
    if (ebo_) glDeleteBuffers(1, &ebo_);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (corners_vbo_) glDeleteBuffers(1, &corners_vbo_);
    if (corners_vao_) glDeleteVertexArrays(1, &corners_vao_);
    vao_ = vbo_ = ebo_ = corners_vao_ = corners_vbo_ = 0;
    index_count_ = 0;
}

void MeshBuffer::draw(bool flat) const {
    if (flat && corners_vao_) {
        glBindVertexArray(corners_vao_);
        glDrawArrays(GL_TRIANGLES, 0, index_count_ - index_count_ % 3);
        return;
    }
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace lightlab
