// Mesh clean-up steps (see mesh_repair.hpp).
#include "scene/mesh_repair.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <utility>

namespace lightlab {

namespace {

struct PositionKey {
    std::uint32_t bits[3];
    bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};

struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the three words
        for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
        return std::size_t(h);
    }
};

PositionKey key_of(glm::vec3 p) {
    PositionKey k;
    for (int i = 0; i < 3; ++i) {
        float v = p[i] == 0.0f ? 0.0f : p[i];  // -0 and +0 are the same place
        std::memcpy(&k.bits[i], &v, sizeof v);
    }
    return k;
}

// One id per distinct position: files often repeat a corner once per
// normal or uv, and the neighbours of a triangle are found through positions.
std::vector<std::uint32_t> weld_by_position(const Mesh& mesh) {
    std::unordered_map<PositionKey, std::uint32_t, PositionHash> ids;
    ids.reserve(mesh.vertices.size());
    std::vector<std::uint32_t> weld(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        weld[i] = ids.emplace(key_of(mesh.vertices[i].position), std::uint32_t(ids.size())).first->second;
    return weld;
}

glm::vec3 face_cross(const Mesh& m, std::size_t t) {  // |result| = 2 * area
    const glm::vec3& a = m.vertices[m.indices[3 * t]].position;
    const glm::vec3& b = m.vertices[m.indices[3 * t + 1]].position;
    const glm::vec3& c = m.vertices[m.indices[3 * t + 2]].position;
    return glm::cross(b - a, c - a);
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void reverse(Mesh& m, std::size_t t) { std::swap(m.indices[3 * t + 1], m.indices[3 * t + 2]); }

}  // namespace

DropCounts drop_bad_triangles(Mesh& mesh) {
    DropCounts counts;
    const std::size_t n = mesh.vertices.size();
    std::vector<std::uint32_t> kept;
    kept.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= n || i1 >= n || i2 >= n) {
            ++counts.out_of_range;
            continue;
        }
        glm::vec3 a = mesh.vertices[i0].position, b = mesh.vertices[i1].position, c = mesh.vertices[i2].position;
        if (!finite(a) || !finite(b) || !finite(c)) {
            ++counts.non_finite;
            continue;
        }
        // Relative test: |e1 x e2| <= 1e-6 |longest edge|^2 means the
        // triangle's smallest height is a millionth of its size (or less).
        glm::vec3 e1 = b - a, e2 = c - a, e3 = c - b;
        float longest2 = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
        float area2 = glm::length(glm::cross(e1, e2));
        if (i0 == i1 || i1 == i2 || i0 == i2 || !(area2 > 1e-6f * longest2) || !std::isfinite(area2)) {
            ++counts.degenerate;
            continue;
        }
        kept.insert(kept.end(), {i0, i1, i2});
    }
    mesh.indices = std::move(kept);
    return counts;
}

std::size_t orient_consistently(Mesh& mesh, bool trust_vertex_normals) {
    const std::size_t tris = mesh.triangle_count();
    std::size_t flipped = 0;
    if (trust_vertex_normals) {
        for (std::size_t t = 0; t < tris; ++t) {
            glm::vec3 s = mesh.vertices[mesh.indices[3 * t]].normal + mesh.vertices[mesh.indices[3 * t + 1]].normal +
                          mesh.vertices[mesh.indices[3 * t + 2]].normal;
            if (glm::dot(face_cross(mesh, t), s) < 0.0f) {
                reverse(mesh, t);
                ++flipped;
            }
        }
        return flipped;
    }

    // --- Edges by welded endpoints: which triangles use each, in which direction ---
    const std::vector<std::uint32_t> weld = weld_by_position(mesh);
    struct Use {
        std::uint32_t tri;
        bool forward;  // walks the edge from the smaller id to the larger
    };
    std::unordered_map<std::uint64_t, std::vector<Use>> edges;
    edges.reserve(tris * 2);
    auto edge_key = [](std::uint32_t a, std::uint32_t b) {
        return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    };
    auto corner = [&](std::size_t t, int k) { return weld[mesh.indices[3 * t + k]]; };
    for (std::size_t t = 0; t < tris; ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = corner(t, k), b = corner(t, (k + 1) % 3);
            edges[edge_key(a, b)].push_back({std::uint32_t(t), a < b});
        }

    // --- Flood each connected piece across manifold edges ---
    std::vector<std::int8_t> flip(tris, -1);  // -1 not reached, 0 keep, 1 reverse
    std::vector<std::uint32_t> piece, stack;
    for (std::size_t seed = 0; seed < tris; ++seed) {
        if (flip[seed] >= 0) continue;
        piece.clear();
        bool closed = true;
        flip[seed] = 0;
        stack.assign(1, std::uint32_t(seed));
        while (!stack.empty()) {
            std::uint32_t t = stack.back();
            stack.pop_back();
            piece.push_back(t);
            for (int k = 0; k < 3; ++k) {
                std::uint32_t a = corner(t, k), b = corner(t, (k + 1) % 3);
                const std::vector<Use>& uses = edges[edge_key(a, b)];
                if (uses.size() != 2) {  // a border, or non-manifold: nothing to agree with
                    closed = false;
                    continue;
                }
                const Use& self = uses[0].tri == t ? uses[0] : uses[1];
                const Use& other = uses[0].tri == t ? uses[1] : uses[0];
                if (other.tri == t) continue;
                // As drawn (after flips) the two must walk the edge in opposite directions.
                bool self_dir = self.forward != bool(flip[t]);
                std::int8_t want = std::int8_t(other.forward == self_dir ? 1 : 0);
                if (flip[other.tri] < 0) {
                    flip[other.tri] = want;
                    stack.push_back(other.tri);
                }
                // An already reached neighbour that disagrees means a
                // non-orientable piece (a Moebius strip): left as it is.
            }
        }
        // --- Choose the piece's outside ---
        bool invert;
        if (closed) {
            double volume6 = 0.0;  // six times the signed enclosed volume
            for (std::uint32_t t : piece) {
                glm::dvec3 a = mesh.vertices[mesh.indices[3 * t]].position;
                glm::dvec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
                glm::dvec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
                double v = glm::dot(a, glm::cross(b, c));
                volume6 += flip[t] ? -v : v;
            }
            invert = volume6 < 0.0;
        } else {
            std::size_t reversed = std::count_if(piece.begin(), piece.end(), [&](std::uint32_t t) { return flip[t]; });
            invert = 2 * reversed > piece.size();
        }
        for (std::uint32_t t : piece)
            if (bool(flip[t]) != invert) {
                reverse(mesh, t);
                ++flipped;
            }
    }
    return flipped;
}

void generate_smooth_normals(Mesh& mesh, float crease_angle_degrees) {
    const std::size_t tris = mesh.triangle_count();
    const std::vector<std::uint32_t> weld = weld_by_position(mesh);
    std::vector<glm::vec3> unit(tris);
    for (std::size_t t = 0; t < tris; ++t) {
        glm::vec3 c = face_cross(mesh, t);
        float len = glm::length(c);
        unit[t] = len > 0.0f ? c / len : glm::vec3(0.0f);
    }
    // Each face counts with its angle at the corner (not its area), so a
    // quad split into two triangles weighs as much as the quad: a regular
    // prism's side normals come out exactly radial whatever the triangulation.
    std::vector<float> angle(mesh.indices.size());
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
        std::size_t t = c / 3, k = c % 3;
        glm::vec3 p = mesh.vertices[mesh.indices[3 * t + k]].position;
        glm::vec3 a = mesh.vertices[mesh.indices[3 * t + (k + 1) % 3]].position - p;
        glm::vec3 b = mesh.vertices[mesh.indices[3 * t + (k + 2) % 3]].position - p;
        float la = glm::length(a), lb = glm::length(b);
        angle[c] = la > 0.0f && lb > 0.0f ? std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f)) : 0.0f;
    }
    // Corners around each welded position, as a compressed list.
    std::uint32_t positions = 0;
    for (std::uint32_t w : weld) positions = std::max(positions, w + 1);
    std::vector<std::uint32_t> start(positions + 1, 0), around(mesh.indices.size());
    for (std::uint32_t i : mesh.indices) ++start[weld[i] + 1];
    for (std::uint32_t p = 0; p < positions; ++p) start[p + 1] += start[p];
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) around[fill[weld[mesh.indices[c]]]++] = std::uint32_t(c);

    const float cos_crease = std::cos(glm::radians(std::clamp(crease_angle_degrees, 0.0f, 180.0f)));
    // A new vertex per (old vertex, normal): corners that end up with the
    // same smooth normal share one again.
    struct Key {
        std::uint32_t vertex;
        PositionKey normal;
        bool operator==(const Key& o) const { return vertex == o.vertex && normal == o.normal; }
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const { return PositionHash{}(k.normal) * 31 + k.vertex; }
    };
    std::unordered_map<Key, std::uint32_t, KeyHash> made;
    std::vector<Vertex> out;
    out.reserve(mesh.vertices.size());
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
        const std::size_t t = c / 3;
        const std::uint32_t v = mesh.indices[c];
        const std::uint32_t p = weld[v];
        glm::vec3 sum(0.0f);
        for (std::uint32_t k = start[p]; k < start[p + 1]; ++k) {
            std::uint32_t other = around[k], f = other / 3;
            if (f == t || glm::dot(unit[f], unit[t]) >= cos_crease) sum += angle[other] * unit[f];
        }
        float len = glm::length(sum);
        glm::vec3 n = len > 0.0f ? sum / len : (glm::length(unit[t]) > 0.0f ? unit[t] : glm::vec3(0, 1, 0));
        auto [it, fresh] = made.emplace(Key{v, key_of(n)}, std::uint32_t(out.size()));
        if (fresh) {
            Vertex vx = mesh.vertices[v];
            vx.normal = n;
            out.push_back(vx);
        }
        mesh.indices[c] = it->second;
    }
    mesh.vertices = std::move(out);
}

void fit_unit_box(std::vector<Mesh*> meshes) {
    Box box;
    for (const Mesh* m : meshes)
        for (std::uint32_t i : m->indices) box.add(m->vertices[i].position);  // only what is drawn counts
    if (box.empty()) return;
    glm::vec3 size = box.size();
    float longest = std::max({size.x, size.y, size.z});
    if (!(longest > 0.0f) || !std::isfinite(longest)) return;
    glm::vec3 centre = box.centre();
    float s = 1.0f / longest;  // uniform: normals keep their directions
    for (Mesh* m : meshes)
        for (Vertex& v : m->vertices) v.position = (v.position - centre) * s;
}

}  // namespace lightlab
