// Tests of the shape generators (scene/shapes.cpp) by counts and invariants,
// as sokol's shape tests do: exact vertex and index counts, unit normals,
// indices in range, counter-clockwise winding seen from outside, UV ranges and
// each surface's own geometry. No GL needed.
#include "scene/shapes.hpp"
#include "scene/teapot_data.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab {
namespace {

// float positions and normals computed in double: 1e-5 is a few ulps at the
// sizes used here, far below any real error (a wrong formula is off by > 1e-2).
constexpr float kTol = 1e-5f;

struct Triangle {
    glm::vec3 p0, p1, p2;
    glm::vec3 n0, n1, n2;
    glm::vec3 face() const { return glm::cross(p1 - p0, p2 - p0); }  // CCW: points to the front
};

Triangle triangle(const Mesh& m, std::size_t t) {
    const Vertex& a = m.vertices[m.indices[3 * t]];
    const Vertex& b = m.vertices[m.indices[3 * t + 1]];
    const Vertex& c = m.vertices[m.indices[3 * t + 2]];
    return {a.position, b.position, c.position, a.normal, b.normal, c.normal};
}

// What every mesh owes its consumers, whatever its shape.
void expect_well_formed(const Mesh& m) {
    ASSERT_FALSE(m.vertices.empty());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (std::uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
    for (const Vertex& v : m.vertices) {
        ASSERT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) && std::isfinite(v.position.z));
        ASSERT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) && std::isfinite(v.normal.z));
        ASSERT_NEAR(glm::length(v.normal), 1.0f, kTol);
    }
}

void expect_uv_in_unit_square(const Mesh& m) {
    for (const Vertex& v : m.vertices) {
        EXPECT_GE(v.uv.x, 0.0f);
        EXPECT_LE(v.uv.x, 1.0f);
        EXPECT_GE(v.uv.y, 0.0f);
        EXPECT_LE(v.uv.y, 1.0f);
    }
}

// Counts the triangles whose winding disagrees with their vertex normals, and
// fails on any with (numerically) zero area: a shape must not emit them.
std::size_t count_winding_disagreements(const Mesh& m, float min_area) {
    std::size_t disagree = 0;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        const Triangle tri = triangle(m, t);
        const glm::vec3 f = tri.face();
        EXPECT_GT(0.5f * glm::length(f), min_area) << "zero-area triangle " << t;
        if (glm::dot(f, tri.n0 + tri.n1 + tri.n2) <= 0.0f) ++disagree;
    }
    return disagree;
}

// ---------------------------------------------------------------------------
// Plane
// ---------------------------------------------------------------------------

TEST(Plane, CountsAre_SubdivisionsPlusOneSquared_And_SixPerQuad) {
    for (int s : {1, 2, 5, 16}) {
        const Mesh m = make_plane(2.0f, s);
        expect_well_formed(m);
        EXPECT_EQ(m.vertices.size(), std::size_t((s + 1) * (s + 1))) << s;
        EXPECT_EQ(m.indices.size(), std::size_t(6 * s * s)) << s;
    }
}

TEST(Plane, LiesInYZeroCentredWithNormalUpAndUvOverTheWholePlane) {
    const float size = 3.0f;
    const Mesh m = make_plane(size, 4);
    expect_uv_in_unit_square(m);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const Vertex& v : m.vertices) {
        EXPECT_EQ(v.position.y, 0.0f);
        EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
        // u follows +x, v follows -z (unmirrored seen from above).
        EXPECT_NEAR(v.uv.x, v.position.x / size + 0.5f, kTol);
        EXPECT_NEAR(v.uv.y, 0.5f - v.position.z / size, kTol);
    }
    EXPECT_NEAR(lo.x, -size / 2, kTol);
    EXPECT_NEAR(hi.x, size / 2, kTol);
    EXPECT_NEAR(lo.z, -size / 2, kTol);
    EXPECT_NEAR(hi.z, size / 2, kTol);
}

TEST(Plane, EveryTriangleIsCounterClockwiseSeenFromAbove) {
    const Mesh m = make_plane(1.0f, 3);
    EXPECT_EQ(count_winding_disagreements(m, 1e-6f), 0u);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) EXPECT_GT(triangle(m, t).face().y, 0.0f);
}

// ---------------------------------------------------------------------------
// Sphere
// ---------------------------------------------------------------------------

TEST(Sphere, CountsMatchSokol_36x12_Gives481And2376) {
    const Mesh m = make_sphere(0.5f, 36, 12);
    EXPECT_EQ(m.vertices.size(), 481u);
    EXPECT_EQ(m.indices.size(), 2376u);
}

TEST(Sphere, CountsAre_SlicesPlusOneTimesStacksPlusOne_And_SixSlicesTimesStacksMinusOne) {
    for (auto [slices, stacks] : {std::pair{3, 2}, {4, 3}, {32, 16}, {7, 9}}) {
        const Mesh m = make_sphere(1.0f, slices, stacks);
        expect_well_formed(m);
        EXPECT_EQ(m.vertices.size(), std::size_t((slices + 1) * (stacks + 1)));
        EXPECT_EQ(m.indices.size(), std::size_t(6 * slices * (stacks - 1)));
    }
}

TEST(Sphere, VerticesAtRadiusWithRadialNormals) {
    const float radius = 2.5f;
    const Mesh m = make_sphere(radius, 24, 12);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.position), radius, radius * kTol);
        EXPECT_NEAR(glm::distance(v.normal, v.position / radius), 0.0f, kTol);
    }
}

TEST(Sphere, NoZeroAreaTrianglesAndAllWoundOutward) {
    const Mesh m = make_sphere(1.0f, 16, 8);
    EXPECT_EQ(count_winding_disagreements(m, 1e-5f), 0u);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        const Triangle tri = triangle(m, t);
        EXPECT_GT(glm::dot(tri.face(), tri.p0 + tri.p1 + tri.p2), 0.0f) << t;  // centred at the origin
    }
}

TEST(Sphere, UvIsSliceOverSlicesAndStackOverStacksFromTheSouthPole) {
    const int slices = 8, stacks = 4;
    const Mesh m = make_sphere(1.0f, slices, stacks);
    expect_uv_in_unit_square(m);
    for (int i = 0; i <= stacks; ++i)
        for (int j = 0; j <= slices; ++j) {
            const Vertex& v = m.vertices[std::size_t(i * (slices + 1) + j)];
            EXPECT_FLOAT_EQ(v.uv.x, float(j) / slices);
            EXPECT_FLOAT_EQ(v.uv.y, float(i) / stacks);
            EXPECT_NEAR(v.position.y, -std::cos(std::numbers::pi_v<float> * float(i) / float(stacks)), kTol);
        }
    EXPECT_EQ(m.vertices.front().position, glm::vec3(0, -1, 0));  // poles exact
    EXPECT_EQ(m.vertices.back().position, glm::vec3(0, 1, 0));
    // u = 0.5 faces +z, the default camera.
    EXPECT_NEAR(m.vertices[std::size_t(2 * (slices + 1) + slices / 2)].position.z, 1.0f, kTol);
}

// ---------------------------------------------------------------------------
// Torus
// ---------------------------------------------------------------------------

TEST(Torus, CountsAre_SlicesPlusOneTimesStacksPlusOne_And_SixPerQuad) {
    for (auto [slices, stacks] : {std::pair{3, 3}, {32, 16}, {10, 7}}) {
        const Mesh m = make_torus(1.0f, 0.25f, slices, stacks);
        expect_well_formed(m);
        EXPECT_EQ(m.vertices.size(), std::size_t((slices + 1) * (stacks + 1)));
        EXPECT_EQ(m.indices.size(), std::size_t(6 * slices * stacks));
    }
}

TEST(Torus, VerticesAtMinorRadiusFromTheRingAroundY) {
    const float major = 1.5f, minor = 0.4f;
    const Mesh m = make_torus(major, minor, 24, 12);
    expect_uv_in_unit_square(m);
    for (const Vertex& v : m.vertices) {
        const glm::vec2 xz(v.position.x, v.position.z);
        const float rho = glm::length(xz);
        const glm::vec3 ring(xz.x / rho * major, 0.0f, xz.y / rho * major);  // nearest ring point
        EXPECT_NEAR(glm::distance(v.position, ring), minor, kTol);
        EXPECT_NEAR(glm::distance(v.normal, (v.position - ring) / minor), 0.0f, 1e-4f);
    }
}

TEST(Torus, AllTrianglesWoundOutwardFromTheTube) {
    const float major = 1.0f, minor = 0.3f;
    const Mesh m = make_torus(major, minor, 16, 8);
    EXPECT_EQ(count_winding_disagreements(m, 1e-5f), 0u);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        const Triangle tri = triangle(m, t);
        const glm::vec3 c = (tri.p0 + tri.p1 + tri.p2) / 3.0f;
        const glm::vec3 ring = glm::normalize(glm::vec3(c.x, 0, c.z)) * major;
        EXPECT_GT(glm::dot(tri.face(), c - ring), 0.0f) << t;
    }
}

// ---------------------------------------------------------------------------
// Cube
// ---------------------------------------------------------------------------

TEST(Cube, Has24VerticesAnd36IndicesWithFlatFaceNormals) {
    const float size = 2.0f;
    const Mesh m = make_cube(size);
    expect_well_formed(m);
    ASSERT_EQ(m.vertices.size(), 24u);
    ASSERT_EQ(m.indices.size(), 36u);
    std::set<std::pair<int, int>> axes;  // (axis, sign) of each face
    for (std::size_t f = 0; f < 6; ++f) {
        const glm::vec3 n = m.vertices[4 * f].normal;
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (std::abs(n[k]) > std::abs(n[axis])) axis = k;
        EXPECT_EQ(std::abs(n[axis]), 1.0f);
        axes.insert({axis, n[axis] > 0 ? 1 : -1});
        std::set<std::pair<float, float>> uvs;
        for (std::size_t k = 0; k < 4; ++k) {
            const Vertex& v = m.vertices[4 * f + k];
            EXPECT_EQ(v.normal, n);                                  // flat
            EXPECT_FLOAT_EQ(v.position[axis], n[axis] * size / 2);  // on the face's plane
            for (int j = 0; j < 3; ++j) EXPECT_FLOAT_EQ(std::abs(v.position[j]), size / 2);
            uvs.insert({v.uv.x, v.uv.y});
        }
        EXPECT_EQ(uvs, (std::set<std::pair<float, float>>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
    }
    EXPECT_EQ(axes.size(), 6u);
}

TEST(Cube, EveryTriangleCounterClockwiseFromOutside) {
    const Mesh m = make_cube(1.0f);
    EXPECT_EQ(count_winding_disagreements(m, 1e-3f), 0u);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        const Triangle tri = triangle(m, t);
        EXPECT_GT(glm::dot(tri.face(), tri.n0), 0.0f);
        EXPECT_GT(glm::dot(tri.face(), tri.p0 + tri.p1 + tri.p2), 0.0f);  // faces away from the centre
    }
}

// ---------------------------------------------------------------------------
// Teapot
// ---------------------------------------------------------------------------

TEST(TeapotData, Has32PatchesOver306ControlPointsOfTheClassicSet) {
    ASSERT_EQ(kTeapotPatches.size(), 32u);
    ASSERT_EQ(kTeapotControlPoints.size(), 306u);
    std::set<int> used;
    for (const TeapotPatch& p : kTeapotPatches)
        for (auto i : p) {
            ASSERT_LT(i, 306);
            used.insert(i);
        }
    // The set carries four points no patch uses (the lid's pole is one point).
    EXPECT_EQ(used.size(), 302u);
    float top = 0.0f, bottom = 1e9f;
    for (const glm::vec3& p : kTeapotControlPoints) {
        top = std::max(top, p.z);
        bottom = std::min(bottom, p.z);
    }
    EXPECT_FLOAT_EQ(top, 3.15f);
    EXPECT_FLOAT_EQ(bottom, 0.0f);
    EXPECT_EQ(kTeapotControlPoints[0], glm::vec3(1.4f, 0.0f, 2.4f));  // first point of the rim
    EXPECT_EQ(kTeapotControlPoints[305], glm::vec3(1.425f, -0.798f, 0.0f));
}

TEST(Teapot, CountsAre_32PatchesOfTessellationPlusOneSquared_And_64TSquaredMinus8TTriangles) {
    for (int t : {1, 2, 3, 4, 10}) {
        const Mesh m = make_teapot(1.0f, t);
        expect_well_formed(m);
        EXPECT_EQ(m.vertices.size(), std::size_t(32 * (t + 1) * (t + 1))) << t;
        // 8 patches (lid knob, bottom) have a pole row: one triangle per quad there.
        EXPECT_EQ(m.triangle_count(), std::size_t(64 * t * t - 8 * t)) << t;
    }
    EXPECT_EQ(make_teapot(1.0f, 1).triangle_count(), 56u);     // as three.js's TeapotGeometry
    EXPECT_EQ(make_teapot(1.0f, 10).triangle_count(), 6320u);
}

TEST(Teapot, StandsOnYZeroIsSizeTallAndCentredOnTheYAxis) {
    const float size = 2.0f;
    const Mesh m = make_teapot(size, 8);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const Vertex& v : m.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    EXPECT_NEAR(lo.y, 0.0f, kTol);
    EXPECT_NEAR(hi.y, size, size * kTol);
    EXPECT_NEAR(lo.x + hi.x, 0.0f, kTol);
    EXPECT_NEAR(lo.z + hi.z, 0.0f, kTol);
    // Spout to handle along x: the widest extent (the body is 4/3.15 of the height deep).
    EXPECT_GT(hi.x - lo.x, hi.z - lo.z);
    EXPECT_NEAR(hi.z - lo.z, size * 4.0f / 3.15f, 0.01f * size);
    expect_uv_in_unit_square(m);
}

TEST(Teapot, NormalsUnitEverywhereAndVerticalAtTheKnobAndBottomPoles) {
    const int t = 6;
    const Mesh m = make_teapot(1.0f, t);
    expect_well_formed(m);  // includes: no NaN normal where the patch edges collapse
    // Patches 20-23 (lid) and 28-31 (bottom) have their first control row
    // collapsed to one point, where dP/du = 0: the knob top and the bottom centre.
    const auto pole_row = [&](int patch, int c) -> const Vertex& {
        return m.vertices[std::size_t(patch * (t + 1) * (t + 1) + c)];
    };
    for (int patch : {20, 21, 22, 23, 28, 29, 30, 31})
        for (int c = 0; c <= t; ++c) {
            const Vertex& v = pole_row(patch, c);
            EXPECT_EQ(v.position, pole_row(patch, 0).position) << patch;
            EXPECT_NEAR(v.normal.y, patch < 28 ? 1.0f : -1.0f, 1e-3f) << "patch " << patch << " column " << c;
        }
    EXPECT_NEAR(pole_row(20, 0).position.y, 1.0f, kTol);  // the knob is the top
    EXPECT_NEAR(pole_row(28, 0).position.y, 0.0f, kTol);  // the bottom centre touches the ground
}

// From tessellation 3 up (3 to 40, 64 and 200 checked when written); 1 and 2
// are too coarse, as shapes.hpp says.
TEST(Teapot, EveryTriangleHasAreaAndItsWindingAgreesWithItsVertexNormals) {
    for (int t : {3, 4, 8, 16}) EXPECT_EQ(count_winding_disagreements(make_teapot(1.0f, t), 1e-10f), 0u) << t;
}

// Möller-Trumbore: distance along the ray to the triangle, or infinity.
float ray_hit(const glm::vec3& o, const glm::vec3& d, const Triangle& t) {
    const glm::vec3 e1 = t.p1 - t.p0, e2 = t.p2 - t.p0, q = glm::cross(d, e2);
    const float det = glm::dot(e1, q);
    if (std::abs(det) < 1e-12f) return std::numeric_limits<float>::infinity();
    const glm::vec3 s = o - t.p0;
    const float a = glm::dot(s, q) / det;
    if (a < 0.0f || a > 1.0f) return std::numeric_limits<float>::infinity();
    const glm::vec3 r = glm::cross(s, e1);
    const float b = glm::dot(d, r) / det;
    if (b < 0.0f || a + b > 1.0f) return std::numeric_limits<float>::infinity();
    const float dist = glm::dot(e2, r) / det;
    return dist > 0.0f ? dist : std::numeric_limits<float>::infinity();
}

// Outward, tested without trusting the generator's normals: from each
// triangle's centre, a ray along its face normal must either escape or first
// meet another surface from that surface's front. A patch wound inward sends
// its rays into the pot, where the first thing they meet is a back face.
// Exceptions are expected only where the data's surfaces pass inside one
// another or are seen from inside (the spout and handle roots in the body, the
// rim's inner lip): at most 7 of a patch's 72 triangles at tessellation 6, so
// allow 20%; reversing any one patch puts at least a third of it over.
TEST(Teapot, FacesOutwardByRayCasting) {
    const int t = 6;
    const Mesh m = make_teapot(1.0f, t);
    const std::size_t verts_per_patch = std::size_t((t + 1) * (t + 1));
    std::vector<Triangle> tris;
    for (std::size_t i = 0; i < m.triangle_count(); ++i) tris.push_back(triangle(m, i));
    std::vector<int> total(32, 0), inward(32, 0);
    for (std::size_t i = 0; i < tris.size(); ++i) {
        const glm::vec3 d = glm::normalize(tris[i].face());
        const glm::vec3 o = (tris[i].p0 + tris[i].p1 + tris[i].p2) / 3.0f + 1e-4f * d;
        float nearest = std::numeric_limits<float>::infinity();
        std::size_t hit = 0;
        for (std::size_t j = 0; j < tris.size(); ++j) {
            if (j == i) continue;
            const float dist = ray_hit(o, d, tris[j]);
            if (dist < nearest) nearest = dist, hit = j;
        }
        const std::size_t patch = m.indices[3 * i] / verts_per_patch;
        ++total[patch];
        if (std::isfinite(nearest) && glm::dot(tris[hit].face(), d) > 0.0f) ++inward[patch];
    }
    int all_inward = 0, all_total = 0;
    for (int p = 0; p < 32; ++p) {
        EXPECT_LT(inward[p] * 5, total[p]) << "patch " << p << ": " << inward[p] << " of " << total[p] << " inward";
        all_inward += inward[p];
        all_total += total[p];
    }
    EXPECT_LT(all_inward * 20, all_total) << all_inward << " of " << all_total << " triangles face inward";
}

// ---------------------------------------------------------------------------
// Argument checks
// ---------------------------------------------------------------------------

// Runs `f`, expecting std::invalid_argument whose message names `word`.
template <typename F>
void expect_invalid(F f, const std::string& word) {
    try {
        f();
        ADD_FAILURE() << "no exception; expected one naming " << word;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
}

TEST(ShapeArguments, OutOfRangeValuesThrowInvalidArgumentNamingTheParameter) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    expect_invalid([] { make_plane(1.0f, 0); }, "subdivisions");
    expect_invalid([] { make_plane(0.0f, 1); }, "size");
    expect_invalid([&] { make_plane(nan, 1); }, "size");
    expect_invalid([] { make_sphere(1.0f, 2, 8); }, "slices");
    expect_invalid([] { make_sphere(1.0f, 8, 1); }, "stacks");
    expect_invalid([] { make_sphere(-1.0f, 8, 8); }, "radius");
    expect_invalid([&] { make_sphere(inf, 8, 8); }, "radius");
    expect_invalid([] { make_torus(1.0f, 0.2f, 2, 8); }, "slices");
    expect_invalid([] { make_torus(1.0f, 0.2f, 8, 2); }, "stacks");
    expect_invalid([] { make_torus(0.0f, 0.2f, 8, 8); }, "major_radius");
    expect_invalid([] { make_torus(1.0f, -0.2f, 8, 8); }, "minor_radius");
    expect_invalid([] { make_torus(1.0f, 1.0f, 8, 8); }, "minor_radius");  // tube would cross the axis
    expect_invalid([] { make_cube(0.0f); }, "size");
    expect_invalid([] { make_cube(-2.0f); }, "size");
    expect_invalid([] { make_teapot(1.0f, 0); }, "tessellation");
    expect_invalid([] { make_teapot(0.0f, 4); }, "size");
    // Counts checked before allocating: no overflow, no gigabytes.
    expect_invalid([] { make_sphere(1.0f, 1 << 20, 1 << 20); }, "vertices");
    expect_invalid([] { make_plane(1.0f, std::numeric_limits<int>::max()); }, "vertices");
    expect_invalid([] { make_teapot(1.0f, 100000); }, "vertices");
}

TEST(ShapeArguments, SmallestValidValuesBuild) {
    EXPECT_NO_THROW(make_plane(1.0f, 1));
    EXPECT_NO_THROW(make_sphere(1.0f, 3, 2));
    EXPECT_NO_THROW(make_torus(1.0f, 0.5f, 3, 3));
    EXPECT_NO_THROW(make_teapot(1.0f, 1));
}

}  // namespace
}  // namespace lightlab
