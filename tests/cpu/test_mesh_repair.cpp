// Each mesh clean-up step (scene/mesh_repair.hpp) on small hand-made meshes.
#include "scene/mesh_repair.hpp"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>
#include <limits>

namespace lightlab {
namespace {

Mesh quad_of_two_triangles() {  // the unit square in the xz plane, facing +y
    Mesh m;
    for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 1), glm::vec3(1, 0, 0)})
        m.vertices.push_back({p, {0, 1, 0}, {}});
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

glm::vec3 cross_of(const Mesh& m, std::size_t t) {
    const glm::vec3& a = m.vertices[m.indices[3 * t]].position;
    return glm::cross(m.vertices[m.indices[3 * t + 1]].position - a, m.vertices[m.indices[3 * t + 2]].position - a);
}

TEST(MeshRepair, DropsOutOfRangeNonFiniteAndDegenerateTriangles) {
    Mesh m = quad_of_two_triangles();
    m.vertices.push_back({{std::numeric_limits<float>::quiet_NaN(), 0, 0}, {}, {}});  // 4
    m.vertices.push_back({{2, 0, 0}, {}, {}});                                         // 5: collinear with 0, 3
    m.vertices.push_back({{1e-9f, 0, 0.5f}, {}, {}});                                  // 6: a sliver
    m.indices.insert(m.indices.end(), {0, 1, 99, 0, 1, 4, 0, 3, 5, 1, 1, 2, 0, 6, 1});
    DropCounts d = drop_bad_triangles(m);
    EXPECT_EQ(d.out_of_range, 1u);
    EXPECT_EQ(d.non_finite, 1u);
    EXPECT_EQ(d.degenerate, 3u);  // collinear, repeated corner, height 1e-9 of size 1
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(MeshRepair, NeighboursAgreeAndAClosedPieceFacesOut) {
    // A tetrahedron with one face reversed: 1 flip, then all outward.
    Mesh m;
    for (glm::vec3 p : {glm::vec3(1, 1, 1), glm::vec3(-1, -1, 1), glm::vec3(-1, 1, -1), glm::vec3(1, -1, -1)})
        m.vertices.push_back({p, {}, {}});
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 3, 2 /* reversed: should be 1 2 3 */};
    EXPECT_EQ(orient_consistently(m, false), 1u);
    for (std::size_t t = 0; t < 4; ++t) {
        glm::vec3 c = (m.vertices[m.indices[3 * t]].position + m.vertices[m.indices[3 * t + 1]].position +
                       m.vertices[m.indices[3 * t + 2]].position) / 3.0f;
        EXPECT_GT(glm::dot(cross_of(m, t), c), 0.0f) << t;
    }
    EXPECT_EQ(orient_consistently(m, false), 0u);  // already consistent: nothing to do
}

TEST(MeshRepair, SplitCornersStillCountAsNeighbours) {
    // The two triangles of the quad share no vertex index (as in an STL
    // file), and the second is reversed: welding by position finds the edge.
    Mesh m = quad_of_two_triangles();
    Mesh split;
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 3u, 2u}) split.vertices.push_back(m.vertices[i]);
    split.indices = {0, 1, 2, 3, 4, 5};
    Mesh open = split;
    EXPECT_EQ(orient_consistently(open, false), 1u);  // open: one of two reversed, ties keep the first
    EXPECT_GT(glm::dot(cross_of(open, 0), cross_of(open, 1)), 0.0f);
}

TEST(MeshRepair, VertexNormalsDecideTheFrontWhenTheFileHasThem) {
    Mesh m = quad_of_two_triangles();
    std::swap(m.indices[1], m.indices[2]);  // first triangle now faces -y, its normals say +y
    EXPECT_EQ(orient_consistently(m, true), 1u);
    EXPECT_GT(cross_of(m, 0).y, 0.0f);
    EXPECT_GT(cross_of(m, 1).y, 0.0f);
}

TEST(MeshRepair, SmoothNormalsAcrossAShallowFoldHardAcrossASharpOne) {
    // Two triangles sharing the edge x = 0, folded by `fold` degrees.
    auto folded = [](float fold) {
        Mesh m;
        float a = glm::radians(fold);
        m.vertices = {{{0, 0, 0}, {}, {}}, {{0, 0, 1}, {}, {}}, {{1, 0, 0}, {}, {}},
                      {{-std::cos(a), std::sin(a), 0}, {}, {}}};
        m.indices = {0, 1, 2, 1, 0, 3};
        return m;
    };
    Mesh shallow = folded(20.0f);
    generate_smooth_normals(shallow, 60.0f);
    EXPECT_EQ(shallow.vertices.size(), 4u);  // the shared edge's corners are shared
    Mesh sharp = folded(80.0f);
    generate_smooth_normals(sharp, 60.0f);
    EXPECT_EQ(sharp.vertices.size(), 6u);  // split: each face keeps its own normal
    for (std::size_t t = 0; t < 2; ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(glm::dot(sharp.vertices[sharp.indices[3 * t + k]].normal, glm::normalize(cross_of(sharp, t))),
                        1.0f, 1e-5);
    for (const Vertex& v : shallow.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5);
}

TEST(MeshRepair, FitUnitBoxCentresAndScalesAllMeshesTogether) {
    Mesh a = quad_of_two_triangles(), b = quad_of_two_triangles();
    for (Vertex& v : b.vertices) v.position = v.position * 4.0f + glm::vec3(10, 2, 0);  // x 10..14
    fit_unit_box({&a, &b});
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const Mesh* m : {&a, &b})
        for (const Vertex& v : m->vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    EXPECT_NEAR(hi.x - lo.x, 1.0f, 1e-6);  // the longest side (x: 0..14) is 1
    EXPECT_NEAR(lo.x + hi.x, 0.0f, 1e-6);
    EXPECT_NEAR(lo.y + hi.y, 0.0f, 1e-6);
    EXPECT_NEAR(a.vertices[1].normal.y, 1.0f, 1e-6);  // normals untouched
    Mesh empty;
    fit_unit_box({&empty});  // no-op, no crash
    EXPECT_TRUE(empty.vertices.empty());
}

}  // namespace
}  // namespace lightlab
