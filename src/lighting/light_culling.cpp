// Clustered light culling (see light_culling.hpp).
#include "lighting/light_culling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightlab {

namespace {

// Bounds are widened by these margins so float rounding on either side
// (here or in the shader) can only add a light to a cluster, never drop one.
constexpr float kRangeMargin = 1.0e-4f;   // relative, on the range
constexpr float kPixelMargin = 0.5f;      // pixels, on the projected bounds
constexpr float kSliceMargin = 1.0e-3f;   // slices, on the depth bounds

int clamp_int(int v, int lo, int hi) { return std::max(lo, std::min(v, hi)); }

}  // namespace

LightClusters::LightClusters(int max_lights, std::size_t max_indices)
    : max_lights_(max_lights), max_indices_(max_indices) {
    boxes_.resize(std::size_t(max_lights));
    spheres_.resize(std::size_t(max_lights));
    slice_depth_.resize(kSlices + 1);
    lists_.resize(2 * std::size_t(kClusters));
    cursor_.resize(std::size_t(kClusters));
    plane_x_.resize(kTilesX + 1);
    plane_y_.resize(kTilesY + 1);
    axis_x_.resize(kTilesX);
    axis_y_.resize(kTilesY);
}

float LightClusters::slice_of(float depth) const { return std::log(depth / near_) * depth_scale_; }

ClusterCoord LightClusters::cluster_of(const glm::vec2& pixel, float depth) const {
    // Mirrors cluster_list() in shaders/light_clusters.glsl.
    ClusterCoord c;
    c.tile_x = clamp_int(int(std::floor(pixel.x / tile_size_.x)), 0, kTilesX - 1);
    c.tile_y = clamp_int(int(std::floor(pixel.y / tile_size_.y)), 0, kTilesY - 1);
    c.slice = clamp_int(int(std::floor(slice_of(std::max(depth, near_)))), 0, kSlices - 1);
    return c;
}

LightClusters::Box LightClusters::box_of(const Light& light, const ClusterView& view) const {
    const Box none{0, -1, 0, -1, 0, -1};
    const Box all{0, kTilesX - 1, 0, kTilesY - 1, 0, kSlices - 1};
    if (!light.enabled) return none;
    if (light.type == LightType::Directional || !(light.range > 0.0f)) return all;  // unlimited

    // --- Depth: the sphere's nearest and farthest view depth ---
    const float r = light.range * (1.0f + kRangeMargin);
    const glm::vec3 c = glm::vec3(view.view * glm::vec4(light.position, 1.0f));
    const float depth = -c.z;
    const float zmin = depth - r, zmax = depth + r;
    if (zmax <= 0.0f || zmin > view.far_plane * (1.0f + kSliceMargin)) return none;  // behind or beyond far
    Box b;
    b.z0 = clamp_int(int(std::floor(slice_of(std::max(zmin, near_)) - kSliceMargin)), 0, kSlices - 1);
    b.z1 = clamp_int(int(std::floor(slice_of(std::max(zmax, near_)) + kSliceMargin)), 0, kSlices - 1);

    // --- Screen: project the corners of the sphere's view-space box ---
    // Valid while the whole box is in front of the eye (w > 0); a sphere
    // reaching the eye's plane may cover any pixel.
    if (zmin <= 1.0e-3f * near_) {
        b.x0 = 0, b.x1 = kTilesX - 1, b.y0 = 0, b.y1 = kTilesY - 1;
        return b;
    }
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (int k = 0; k < 8; ++k) {
        glm::vec4 corner(c.x + ((k & 1) ? r : -r), c.y + ((k & 2) ? r : -r), c.z + ((k & 4) ? r : -r), 1.0f);
        glm::vec4 clip = view.projection * corner;
        glm::vec2 ndc = glm::vec2(clip) / clip.w;
        glm::vec2 px = (ndc * 0.5f + 0.5f) * glm::vec2(float(view.width), float(view.height));
        lo = glm::min(lo, px);
        hi = glm::max(hi, px);
    }
    lo -= kPixelMargin;
    hi += kPixelMargin;
    if (hi.x < 0.0f || hi.y < 0.0f || lo.x > float(view.width) || lo.y > float(view.height)) return none;
    b.x0 = clamp_int(int(std::floor(lo.x / tile_size_.x)), 0, kTilesX - 1);
    b.x1 = clamp_int(int(std::floor(hi.x / tile_size_.x)), 0, kTilesX - 1);
    b.y0 = clamp_int(int(std::floor(lo.y / tile_size_.y)), 0, kTilesY - 1);
    b.y1 = clamp_int(int(std::floor(hi.y / tile_size_.y)), 0, kTilesY - 1);
    return b;
}

// The cluster's view-space box: tile edges in NDC at the slice's two
// depths, widened a little for float rounding here and in the shader's
// log(). Per slice: the depths, the z term of the squared distance and the
// slack; per column (row): the x (y) term, or infinity if the sphere lies
// wholly outside one of the tile's side planes through the eye.
LightClusters::SliceTerms LightClusters::slice_terms(std::size_t i, int z) const {
    const glm::vec4& s = spheres_[i];
    SliceTerms t;
    t.d0 = slice_depth_[std::size_t(z)] * (1.0f - 1.0e-3f);
    t.d1 = slice_depth_[std::size_t(z) + 1] * (1.0f + 1.0e-3f);
    t.slack = 1.0e-4f * t.d1;  // float rounding of the fragment's own position
    const float dz = s.z - glm::clamp(s.z, -t.d1 - t.slack, -t.d0 + t.slack);
    t.ez = dz * dz;
    t.r2 = s.w * s.w;
    return t;
}

float LightClusters::axis_term(std::size_t i, int axis, int k, const SliceTerms& t) const {
    const glm::vec4& s = spheres_[i];
    const int tiles = axis == 0 ? kTilesX : kTilesY;
    const float a = ndc_to_view_[axis], c = s[axis];
    const float n0 = 2.0f * k / tiles - 1.0f, n1 = 2.0f * (k + 1) / tiles - 1.0f;
    const float lo = std::min({n0 * t.d0 * a, n0 * t.d1 * a, n1 * t.d0 * a, n1 * t.d1 * a});
    const float hi = std::max({n0 * t.d0 * a, n0 * t.d1 * a, n1 * t.d0 * a, n1 * t.d1 * a});
    const float d = c - glm::clamp(c, lo - t.slack, hi + t.slack);
    // The box of a long cell is much larger than the cell: also the two
    // side planes through the eye. A sphere meeting the cell has its centre
    // at most r outside each of them (a point of the cell is inside all).
    // The planes' unit normals depend on the tile only (plane_x_, plane_y_).
    const std::vector<glm::vec2>& planes = axis == 0 ? plane_x_ : plane_y_;
    const glm::vec2 lp = planes[std::size_t(k)], hp = planes[std::size_t(k) + 1];
    const float r = s.w + t.slack;
    if (lp.x * c + lp.y * s.z < -r || -(hp.x * c + hp.y * s.z) < -r) return std::numeric_limits<float>::infinity();
    return d * d;
}

bool LightClusters::touches(std::size_t i, int x, int y, int z) const {
    if (!(spheres_[i].w > 0.0f)) return true;  // unlimited
    const SliceTerms t = slice_terms(i, z);
    return !((axis_term(i, 0, x, t) + axis_term(i, 1, y, t)) + t.ez > t.r2);
}

bool LightClusters::build(std::span<const Light> lights, const ClusterView& view) {
    tile_size_ = {float(view.width) / kTilesX, float(view.height) / kTilesY};
    near_ = view.near_plane;
    depth_scale_ = float(kSlices) / std::log(view.far_plane / view.near_plane);
    const std::size_t n = std::min(lights.size(), std::size_t(max_lights_));
    // Slice boundaries; the first slice also takes what lies before near,
    // the last what lies beyond far (the shader clamps the slice).
    for (int z = 0; z <= kSlices; ++z) slice_depth_[std::size_t(z)] = near_ * std::exp(float(z) / depth_scale_);
    slice_depth_[0] = 0.0f;
    slice_depth_[kSlices] = 1.0e30f;
    ndc_to_view_ = {1.0f / view.projection[0][0], 1.0f / view.projection[1][1]};
    // The side planes through the eye at each tile edge, x = ndc * ax * depth
    // (view space, depth = -z): unit normals of (1, ndc * ax) in (x, z).
    for (int k = 0; k <= kTilesX; ++k) {
        const float ndc = 2.0f * float(k) / kTilesX - 1.0f, nz = ndc * ndc_to_view_.x;
        plane_x_[std::size_t(k)] = glm::vec2(1.0f, nz) / std::sqrt(1.0f + nz * nz);
    }
    for (int k = 0; k <= kTilesY; ++k) {
        const float ndc = 2.0f * float(k) / kTilesY - 1.0f, nz = ndc * ndc_to_view_.y;
        plane_y_[std::size_t(k)] = glm::vec2(1.0f, nz) / std::sqrt(1.0f + nz * nz);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Light& l = lights[i];
        const bool limited = l.type == LightType::Point && l.range > 0.0f;
        spheres_[i] = glm::vec4(glm::vec3(view.view * glm::vec4(l.position, 1.0f)),
                                limited ? l.range * (1.0f + kRangeMargin) : 0.0f);
    }

    // --- Pass 1: each light's cluster box, the clusters it touches (kept,
    // so the sphere tests run once), and the count per cluster ---
    std::fill(cursor_.begin(), cursor_.end(), 0u);
    std::size_t total = 0;
    auto touch = [&](std::size_t i, int x, int y, int z) {
        const std::uint32_t k = std::uint32_t((z * kTilesY + y) * kTilesX + x);
        if (total == touched_.size()) touched_.resize(std::max<std::size_t>(1024, 2 * total));  // grows only
        touched_[total++] = {std::uint32_t(i), k};
        ++cursor_[k];
    };
    for (std::size_t i = 0; i < n; ++i) {
        Box& b = boxes_[i];
        b = box_of(lights[i], view);
        if (b.x0 > b.x1 || b.y0 > b.y1 || b.z0 > b.z1) continue;
        if (!(spheres_[i].w > 0.0f)) {  // unlimited: every cluster of its box
            for (int z = b.z0; z <= b.z1; ++z)
                for (int y = b.y0; y <= b.y1; ++y)
                    for (int x = b.x0; x <= b.x1; ++x) touch(i, x, y, z);
        } else {
            // touches(i, x, y, z), separated: within a slice the squared
            // distance to the cluster's box is a sum of one term per axis
            // and each side-plane test depends on one axis only, so each is
            // computed once per slice and column (or row), not per cluster.
            // The same expressions in the same order: the same clusters,
            // bit for bit (tests/cpu/test_light_culling.cpp).
            for (int z = b.z0; z <= b.z1; ++z) {
                const SliceTerms t = slice_terms(i, z);
                for (int x = b.x0; x <= b.x1; ++x) axis_x_[std::size_t(x)] = axis_term(i, 0, x, t);
                for (int y = b.y0; y <= b.y1; ++y) axis_y_[std::size_t(y)] = axis_term(i, 1, y, t);
                for (int y = b.y0; y <= b.y1; ++y) {
                    const float ey = axis_y_[std::size_t(y)];
                    if (ey > t.r2) continue;  // out for every x: the terms are >= 0
                    for (int x = b.x0; x <= b.x1; ++x)
                        if (!((axis_x_[std::size_t(x)] + ey) + t.ez > t.r2)) touch(i, x, y, z);
                }
            }
        }
        if (total > max_indices_) {
            index_count_ = 0;
            return false;
        }
    }

    // --- Offsets: prefix sums ---
    std::uint32_t offset = 0;
    for (int k = 0; k < kClusters; ++k) {
        lists_[2 * k] = offset;
        lists_[2 * k + 1] = cursor_[k];
        offset += cursor_[k];
        cursor_[k] = lists_[2 * k];
    }
    index_count_ = offset;
    if (indices_.size() < index_count_) indices_.resize(index_count_);  // grows only

    // --- Pass 2: fill; lights were visited in scene order, so each list ascends ---
    for (std::size_t t = 0; t < total; ++t) indices_[cursor_[touched_[t].cluster]++] = touched_[t].light;
    return true;
}

}  // namespace lightlab
