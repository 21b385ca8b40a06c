// An indexed triangle mesh: what every shape generator and model loader
// produces and what the GPU and the CPU reference rasterizer consume.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace lightlab {

struct Vertex {
    glm::vec3 position{0.0f};  // object space
    glm::vec3 normal{0.0f, 1.0f, 0.0f};  // object space, unit
    glm::vec2 uv{0.0f};
    // Normal mapping: the direction of increasing u on the surface (object
    // space, unit), w = +-1 the handedness of (tangent, bitangent, normal).
    // Zero unless the part has a normal map (compute_tangents).
    glm::vec4 tangent{0.0f};
};

// Triangles are counter-clockwise seen from the front (the side the normals
// point to), as OpenGL's default front face.
struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // three per triangle

    std::size_t triangle_count() const { return indices.size() / 3; }
};

// An axis-aligned box; empty (lo > hi) until a point is added.
struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{std::numeric_limits<float>::lowest()};

    void add(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    bool empty() const { return lo.x > hi.x; }
    glm::vec3 centre() const { return (lo + hi) * 0.5f; }
    glm::vec3 size() const { return hi - lo; }
};

// The box of all the mesh's vertex positions (object space); empty for no vertices.
inline Box bounds(const Mesh& mesh) {
    Box box;
    for (const Vertex& v : mesh.vertices) box.add(v.position);
    return box;
}

// Per-vertex tangents from the UV layout (Lengyel's method), orthogonalized
// against each vertex normal (scene/geometry.cpp).
void compute_tangents(Mesh& mesh);

}  // namespace lightlab
