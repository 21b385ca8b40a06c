// The parametric shape generators: plane, UV sphere, torus, cube and the Utah
// teapot. Positions, normals and UVs come from each surface's parametrisation,
// never from averaging faces. See also tests/cpu/test_shapes.cpp, which checks
// the counts and invariants promised in shapes.hpp.
#include "scene/shapes.hpp"

#include "scene/teapot_data.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace lightlab {

namespace {

// ---------------------------------------------------------------------------
// Argument checks
// ---------------------------------------------------------------------------

void require_positive(float value, const char* name) {
    if (!(value > 0.0f) || !std::isfinite(value))  // also rejects NaN
        throw std::invalid_argument(std::string(name) + " must be a positive finite number (got " +
                                    std::to_string(value) + ")");
}

void require_at_least(int value, int minimum, const char* name) {
    if (value < minimum)
        throw std::invalid_argument(std::string(name) + " must be >= " + std::to_string(minimum) +
                                    " (got " + std::to_string(value) + ")");
}

// The most vertices one shape may have (512 MiB of vertices): far beyond what
// the lab draws, well inside 32-bit indices.
constexpr std::uint64_t kMaxShapeVertices = std::uint64_t(1) << 24;

// Checked before allocating, in 64 bits, so a typo in a scene file cannot
// overflow the counts or ask for gigabytes.
void require_vertex_budget(std::uint64_t vertex_count) {
    if (vertex_count > kMaxShapeVertices)
        throw std::invalid_argument("too finely divided: " + std::to_string(vertex_count) +
                                    " vertices, more than the " + std::to_string(kMaxShapeVertices) +
                                    " allowed");
}

// A (columns+1) x (rows+1) vertex grid, row-major, as two counter-clockwise
// triangles per cell: a=(r,c) b=(r,c+1) c=(r+1,c+1) d=(r+1,c) with u along
// columns and v along rows, so (a,b,c) and (a,c,d) face along cross(dP/du,
// dP/dv). `skip_first`/`skip_last` drop the triangle that a collapsed first or
// last row (a pole) would make zero-area.
void append_grid_indices(Mesh& mesh, std::uint32_t base, int columns, int rows, bool skip_first,
                         bool skip_last) {
    const std::uint32_t stride = std::uint32_t(columns) + 1;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
            const std::uint32_t a = base + std::uint32_t(r) * stride + std::uint32_t(c);
            const std::uint32_t b = a + 1, cc = a + stride + 1, d = a + stride;
            if (!(skip_first && r == 0)) mesh.indices.insert(mesh.indices.end(), {a, b, cc});  // a == b at the pole
            if (!(skip_last && r == rows - 1)) mesh.indices.insert(mesh.indices.end(), {a, cc, d});  // c == d at the pole
        }
}

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------
// Bicubic Bezier patches (the teapot)
// ---------------------------------------------------------------------------

struct PatchSample {
    glm::dvec3 position;
    glm::dvec3 du;  // dP/du
    glm::dvec3 dv;  // dP/dv
};

// Bernstein basis of degree 3, and of degree 2 for the derivative.
std::array<double, 4> bernstein3(double t) {
    const double s = 1.0 - t;
    return {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
}
std::array<double, 3> bernstein2(double t) {
    const double s = 1.0 - t;
    return {s * s, 2.0 * t * s, t * t};
}

// u runs along a patch row (columns c), v across rows r. The derivatives use
// differences of control points, so along an edge collapsed to one point
// dP/du is exactly zero rather than rounding noise with a random direction.
PatchSample evaluate_patch(const std::array<glm::dvec3, 16>& p, double u, double v) {
    const auto bu = bernstein3(u), bv = bernstein3(v);
    const auto du = bernstein2(u), dv = bernstein2(v);
    const auto at = [&p](int r, int c) -> const glm::dvec3& { return p[std::size_t(4 * r + c)]; };
    PatchSample s{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) s.position += bv[std::size_t(r)] * bu[std::size_t(c)] * at(r, c);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 3; ++c) s.du += 3.0 * bv[std::size_t(r)] * du[std::size_t(c)] * (at(r, c + 1) - at(r, c));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) s.dv += 3.0 * dv[std::size_t(r)] * bu[std::size_t(c)] * (at(r + 1, c) - at(r, c));
    return s;
}

// The unit normal cross(dP/du, dP/dv). Where a patch edge collapses to a point
// (the lid knob and the bottom centre) dP/du vanishes and so does the cross
// product; the surface still has a tangent plane there, so take the normal a
// hair inside the patch, where it is well defined and has the same sign.
glm::dvec3 patch_normal(const std::array<glm::dvec3, 16>& p, double u, double v, const PatchSample& at) {
    const glm::dvec3 n = glm::cross(at.du, at.dv);
    if (glm::dot(n, n) > 1e-24 * glm::dot(at.du, at.du) * glm::dot(at.dv, at.dv)) return glm::normalize(n);
    constexpr double kNudge = 1e-4;
    const PatchSample near = evaluate_patch(p, u + (u < 0.5 ? kNudge : -kNudge), v + (v < 0.5 ? kNudge : -kNudge));
    return glm::normalize(glm::cross(near.du, near.dv));
}

// A boundary row of control points that is one point: the patch's pole.
bool row_collapsed(const std::array<glm::dvec3, 16>& p, int r) {
    const glm::dvec3& first = p[std::size_t(4 * r)];
    return first == p[std::size_t(4 * r + 1)] && first == p[std::size_t(4 * r + 2)] && first == p[std::size_t(4 * r + 3)];
}

// z-up data to y-up: a rotation of -90 degrees about x, so handedness and
// winding survive. The spout stays at +x, the lid goes to +y.
glm::dvec3 z_up_to_y_up(const glm::vec3& p) { return {p.x, p.z, -p.y}; }

constexpr double kTeapotDataHeight = 3.15;  // the knob's top; the bottom is at z = 0

}  // namespace

// ---------------------------------------------------------------------------
// Plane
// ---------------------------------------------------------------------------

Mesh make_plane(float size, int subdivisions) {
    require_positive(size, "plane size");
    require_at_least(subdivisions, 1, "plane subdivisions");
    const std::uint64_t n = std::uint64_t(subdivisions) + 1;
    require_vertex_budget(n * n);

    Mesh mesh;
    mesh.vertices.reserve(std::size_t(n * n));
    mesh.indices.reserve(std::size_t(6) * std::size_t(subdivisions) * std::size_t(subdivisions));
    for (int r = 0; r <= subdivisions; ++r)
        for (int c = 0; c <= subdivisions; ++c) {
            const float u = float(c) / float(subdivisions), v = float(r) / float(subdivisions);
            // u along +x, v along -z: seen from above the texture reads unmirrored.
            mesh.vertices.push_back({{(u - 0.5f) * size, 0.0f, (0.5f - v) * size}, {0.0f, 1.0f, 0.0f}, {u, v}});
        }
    append_grid_indices(mesh, 0, subdivisions, subdivisions, false, false);
    return mesh;
}

// ---------------------------------------------------------------------------
// Sphere
// ---------------------------------------------------------------------------

Mesh make_sphere(float radius, int slices, int stacks) {
    require_positive(radius, "sphere radius");
    require_at_least(slices, 3, "sphere slices");
    require_at_least(stacks, 2, "sphere stacks");
    require_vertex_budget((std::uint64_t(slices) + 1) * (std::uint64_t(stacks) + 1));

    Mesh mesh;
    mesh.vertices.reserve(std::size_t(slices + 1) * std::size_t(stacks + 1));
    mesh.indices.reserve(std::size_t(6) * std::size_t(slices) * std::size_t(stacks - 1));
    for (int i = 0; i <= stacks; ++i) {
        const double v = double(i) / stacks;
        const double polar = kPi * v;  // 0 at the south pole
        // Exact poles: sin(pi) is not 0 in floating point.
        const double ring = (i == 0 || i == stacks) ? 0.0 : std::sin(polar);
        const double y = i == 0 ? -1.0 : i == stacks ? 1.0 : -std::cos(polar);
        for (int j = 0; j <= slices; ++j) {
            const double u = double(j) / slices;
            const double azimuth = 2.0 * kPi * u;  // u = 0 at -z, u = 0.5 facing +z
            const glm::vec3 n(float(-ring * std::sin(azimuth)), float(y), float(-ring * std::cos(azimuth)));
            mesh.vertices.push_back({n * radius, n, {float(u), float(v)}});
        }
    }
    append_grid_indices(mesh, 0, slices, stacks, true, true);
    return mesh;
}

// ---------------------------------------------------------------------------
// Torus
// ---------------------------------------------------------------------------

Mesh make_torus(float major_radius, float minor_radius, int slices, int stacks) {
    require_positive(major_radius, "torus major_radius");
    require_positive(minor_radius, "torus minor_radius");
    if (!(minor_radius < major_radius))  // else the tube crosses the axis and the surface turns inside out
        throw std::invalid_argument("torus minor_radius (" + std::to_string(minor_radius) +
                                    ") must be smaller than major_radius (" + std::to_string(major_radius) + ")");
    require_at_least(slices, 3, "torus slices");
    require_at_least(stacks, 3, "torus stacks");
    require_vertex_budget((std::uint64_t(slices) + 1) * (std::uint64_t(stacks) + 1));

    Mesh mesh;
    mesh.vertices.reserve(std::size_t(slices + 1) * std::size_t(stacks + 1));
    mesh.indices.reserve(std::size_t(6) * std::size_t(slices) * std::size_t(stacks));
    for (int i = 0; i <= stacks; ++i) {
        const double v = double(i) / stacks;
        const double tube = 2.0 * kPi * v;  // 0 on the outer equator, rising towards +y
        for (int j = 0; j <= slices; ++j) {
            const double u = double(j) / slices;
            const double azimuth = 2.0 * kPi * u;  // as the sphere: u = 0.5 faces +z
            const glm::dvec3 out(-std::sin(azimuth), 0.0, -std::cos(azimuth));  // from the axis to the ring
            const glm::dvec3 n = std::cos(tube) * out + glm::dvec3(0.0, std::sin(tube), 0.0);
            const glm::dvec3 p = double(major_radius) * out + double(minor_radius) * n;
            mesh.vertices.push_back({glm::vec3(p), glm::vec3(n), {float(u), float(v)}});
        }
    }
    append_grid_indices(mesh, 0, slices, stacks, false, false);
    return mesh;
}

// ---------------------------------------------------------------------------
// Cube
// ---------------------------------------------------------------------------

Mesh make_cube(float size) {
    require_positive(size, "cube size");
    struct Face {
        glm::vec3 normal, right, up;  // cross(right, up) == normal: CCW from outside
    };
    static constexpr std::array<Face, 6> faces{{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    }};
    const float h = 0.5f * size;
    Mesh mesh;
    mesh.vertices.reserve(24);
    mesh.indices.reserve(36);
    for (const Face& f : faces) {
        const auto base = std::uint32_t(mesh.vertices.size());
        for (const glm::vec2 uv : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)}) {
            const glm::vec3 p = h * (f.normal + (2.0f * uv.x - 1.0f) * f.right + (2.0f * uv.y - 1.0f) * f.up);
            mesh.vertices.push_back({p, f.normal, uv});
        }
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

// ---------------------------------------------------------------------------
// Teapot
// ---------------------------------------------------------------------------

Mesh make_teapot(float size, int tessellation) {
    require_positive(size, "teapot size");
    require_at_least(tessellation, 1, "teapot tessellation");
    const std::uint64_t side = std::uint64_t(tessellation) + 1;
    require_vertex_budget(std::uint64_t(kTeapotPatchCount) * side * side);

    const double scale = double(size) / kTeapotDataHeight;
    const int n = tessellation;
    Mesh mesh;
    mesh.vertices.reserve(std::size_t(kTeapotPatchCount) * std::size_t(side * side));
    mesh.indices.reserve(std::size_t(3) * std::size_t(kTeapotPatchCount) * std::size_t(2 * n * n));

    // Evaluate
    for (const TeapotPatch& patch : kTeapotPatches) {
        std::array<glm::dvec3, 16> p;
        for (std::size_t k = 0; k < 16; ++k) p[k] = z_up_to_y_up(kTeapotControlPoints[patch[k]]) * scale;
        const auto base = std::uint32_t(mesh.vertices.size());
        for (int r = 0; r <= n; ++r)
            for (int c = 0; c <= n; ++c) {
                const double u = double(c) / n, v = double(r) / n;
                const PatchSample s = evaluate_patch(p, u, v);
                mesh.vertices.push_back({glm::vec3(s.position), glm::vec3(patch_normal(p, u, v, s)),
                                         {float(u), float(v)}});
            }
        // Every patch of this data set already faces out with cross(dP/du,
        // dP/dv) (tests/cpu/test_shapes.cpp casts rays to prove it), so no
        // patch needs its winding reversed.
        append_grid_indices(mesh, base, n, n, row_collapsed(p, 0), row_collapsed(p, 3));
    }

    // Place: base on y = 0, bounding box centred on the y axis.
    const Box box = bounds(mesh);
    const glm::vec3 offset(-0.5f * (box.lo.x + box.hi.x), -box.lo.y, -0.5f * (box.lo.z + box.hi.z));
    for (Vertex& vx : mesh.vertices) vx.position += offset;
    return mesh;
}

}  // namespace lightlab
