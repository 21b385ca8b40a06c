// Clustered light culling (see light_culling.hpp).
#include "gpu/light_culling.hpp"

#include <algorithm>
#include <cmath>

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
    lists_.resize(2 * std::size_t(kClusters));
    cursor_.resize(std::size_t(kClusters));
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

bool LightClusters::build(std::span<const Light> lights, const ClusterView& view) {
    tile_size_ = {float(view.width) / kTilesX, float(view.height) / kTilesY};
    near_ = view.near_plane;
    depth_scale_ = float(kSlices) / std::log(view.far_plane / view.near_plane);
    const std::size_t n = std::min(lights.size(), std::size_t(max_lights_));

    // --- Pass 1: each light's cluster box, and the count per cluster ---
    std::fill(cursor_.begin(), cursor_.end(), 0u);
    std::size_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        Box& b = boxes_[i];
        b = box_of(lights[i], view);
        if (b.x0 > b.x1 || b.y0 > b.y1 || b.z0 > b.z1) continue;
        total += std::size_t(b.x1 - b.x0 + 1) * (b.y1 - b.y0 + 1) * (b.z1 - b.z0 + 1);
        if (total > max_indices_) {
            index_count_ = 0;
            return false;
        }
        for (int z = b.z0; z <= b.z1; ++z)
            for (int y = b.y0; y <= b.y1; ++y)
                for (int x = b.x0; x <= b.x1; ++x) ++cursor_[std::size_t((z * kTilesY + y) * kTilesX + x)];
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

    // --- Pass 2: fill, lights in scene order so each list is ascending ---
    for (std::size_t i = 0; i < n; ++i) {
        const Box& b = boxes_[i];
        if (b.x0 > b.x1 || b.y0 > b.y1 || b.z0 > b.z1) continue;
        for (int z = b.z0; z <= b.z1; ++z)
            for (int y = b.y0; y <= b.y1; ++y)
                for (int x = b.x0; x <= b.x1; ++x)
                    indices_[cursor_[std::size_t((z * kTilesY + y) * kTilesX + x)]++] = std::uint32_t(i);
    }
    return true;
}

}  // namespace lightlab
