// Clustered light culling on the CPU: the view's frustum cut into screen
// tiles x depth slices, and for each cluster the (ascending) list of lights
// whose range can reach a point inside it. The Phong fragment shader then
// loops over its own cluster's lights only (shaders/light_clusters.glsl), so
// the cost follows the lights that touch a pixel, not the number of lights.
//
// Pure maths, no GL (tests/cpu checks it); src/gpu/cluster_upload.cpp
// uploads the lists as texture buffers. The grid constants reach
// shaders/light_clusters.glsl as #defines (shader_constant_defines(),
// src/gpu/program_variants.cpp); keep the cluster lookup in sync with it.
//
// Exactness: a light beyond its range contributes exactly 0 (range_window in
// lighting/lighting.hpp), lists are supersets of the lights that reach a
// cluster and keep the lights in scene order, so the culled sum adds the same
// non-zero terms in the same order as the loop over all lights. Lights of
// unlimited range (directional, or point without a range) are in every
// cluster.
#pragma once

#include "lighting/lighting.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace lightlab {

// Screen position (pixels from the viewport's bottom-left, as gl_FragCoord)
// and depth (distance along the view axis, -z in view space) of a point.
struct ClusterCoord {
    int tile_x = 0, tile_y = 0, slice = 0;
};

struct ClusterView {
    glm::mat4 view{1.0f};        // world -> view
    glm::mat4 projection{1.0f};  // view -> clip (perspective)
    float near_plane = 0.1f, far_plane = 100.0f;
    int width = 1, height = 1;   // viewport, pixels

    bool operator==(const ClusterView&) const = default;
};

class LightClusters {
public:
    static constexpr int kTilesX = 64;  // CLUSTER_TILES_X in shaders/light_clusters.glsl
    static constexpr int kTilesY = 36;  // CLUSTER_TILES_Y
    static constexpr int kSlices = 64;  // CLUSTER_SLICES; exponential in depth from near to far
    static constexpr int kClusters = kTilesX * kTilesY * kSlices;

    // `max_lights` bounds the lights looked at; `max_indices` bounds the
    // index list (build() fails beyond it and the renderer loops over all
    // lights for that view instead).
    LightClusters(int max_lights, std::size_t max_indices);

    // Assign the first min(lights.size(), max_lights) lights to clusters.
    // Disabled lights are in no list (the shader skips them anyway).
    // Returns false if the lists would exceed max_indices. Allocates only
    // when the index list grows past its largest size so far.
    bool build(std::span<const Light> lights, const ClusterView& view);

    // The cluster of a point, as shaders/light_clusters.glsl computes it:
    // `pixel` as gl_FragCoord.xy relative to the viewport, `depth` as -z_view.
    ClusterCoord cluster_of(const glm::vec2& pixel, float depth) const;
    static int cluster_index(const ClusterCoord& c) { return (c.slice * kTilesY + c.tile_y) * kTilesX + c.tile_x; }

    // Per cluster two values, offset into indices() and count.
    const std::vector<std::uint32_t>& lists() const { return lists_; }
    // Light indices, `index_count()` valid entries (the vector's size may be larger).
    const std::vector<std::uint32_t>& indices() const { return indices_; }
    std::size_t index_count() const { return index_count_; }

    // What the shader needs besides the lists.
    glm::vec2 tile_size() const { return tile_size_; }                 // pixels per tile
    float depth_scale() const { return depth_scale_; }                 // kSlices / log(far / near)
    float near_plane() const { return near_; }

    // Whether light i of the last build() (its sphere in view space) can
    // touch the cluster (x, y, z): the sphere against the cluster's
    // view-space bounding box and its four side planes through the eye.
    // build() evaluates the same test separated by axis, and puts light i in
    // exactly the clusters of its box for which this holds; exposed so the
    // tests can check that, cluster by cluster.
    bool touches(std::size_t i, int x, int y, int z) const;
    // The clusters light i of the last build() may reach: its sphere's
    // projected bounds in tiles and slices. Every list holding light i lies
    // in it.
    struct Box {
        int x0, x1, y0, y1, z0, z1;  // inclusive; x0 > x1: in no cluster
    };
    const Box& box(std::size_t i) const { return boxes_[i]; }

private:
    Box box_of(const Light& light, const ClusterView& view) const;
    struct SliceTerms {
        float d0, d1, slack, ez, r2;
    };
    SliceTerms slice_terms(std::size_t i, int z) const;
    float axis_term(std::size_t i, int axis, int k, const SliceTerms& t) const;  // axis 0: x, 1: y
    float slice_of(float depth) const;  // fractional, unclamped

    int max_lights_;
    std::size_t max_indices_;
    std::vector<Box> boxes_;              // per light, reused
    std::vector<glm::vec4> spheres_;      // per light: view-space centre, radius (0: unlimited)
    std::vector<float> slice_depth_;      // kSlices + 1 slice boundaries (view depth)
    glm::vec2 ndc_to_view_{1.0f};         // view x = ndc x * depth * this.x (y likewise)
    std::vector<glm::vec2> plane_x_, plane_y_;  // per tile edge: the side plane's unit normal, (x or y, z)
    std::vector<float> axis_x_, axis_y_;  // build(): one slice's x (y) terms per column (row)
    std::vector<std::uint32_t> lists_;    // 2 * kClusters
    std::vector<std::uint32_t> cursor_;   // kClusters, the fill position
    struct Touch {
        std::uint32_t light, cluster;
    };
    std::vector<Touch> touched_;          // pass 1's (light, cluster) pairs, reused
    std::vector<std::uint32_t> indices_;
    std::size_t index_count_ = 0;
    glm::vec2 tile_size_{1.0f};
    float near_ = 0.1f, depth_scale_ = 1.0f;
};

}  // namespace lightlab
