// Cluster lists, built and uploaded.
#include "gpu/cluster_upload.hpp"

#include <algorithm>

namespace lightlab {

namespace {

// The cluster index list is capped by what its texture can hold (at least
// 8M texels, gpu/texture_buffer.hpp) and by 16 MiB.
std::size_t max_cluster_indices() { return std::min<std::size_t>(TextureBuffer::max_texels(), std::size_t(1) << 22); }

}  // namespace

// The lists a depth slice a row in the 2D route: a cluster's at (tile, slice),
// no index maths (light_clusters.glsl cluster_list).
ClusterUpload::ClusterUpload()
    : lists_(GL_RG32UI, 0, LightClusters::kTilesX * LightClusters::kTilesY), lights_(GL_R32UI, 0) {
    points_.reserve(kMaxLights);  // assigned each build: no allocation per frame
}

bool ClusterUpload::upload(std::span<const Light> points, const ClusterView& view) {
    // The lists of the last build still stand if neither the view nor a
    // point light (position, range: what the lists depend on; the packed
    // lights are the enabled ones, so switching one changes the count)
    // changed: a still scene builds and uploads them once.
    const bool same = valid_ && view == view_ &&
                      std::equal(points.begin(), points.end(), points_.begin(), points_.end(),
                                 [](const Light& a, const Light& b) {
                                     return a.position == b.position && a.range == b.range;
                                 });
    if (!same) {
        valid_ = false;
        if (!clusters_) {
            clusters_ = std::make_unique<LightClusters>(kMaxLights, max_cluster_indices());
            lists_.allocate(clusters_->lists().size() * sizeof(std::uint32_t));
        }
        if (!clusters_->build(points, view)) return false;
        lists_.write(clusters_->lists().data(), clusters_->lists().size() * sizeof(std::uint32_t));
        if (clusters_->index_count() > lights_capacity_) {  // grows only: no reallocation in the steady state
            lights_capacity_ = std::min(std::max({clusters_->index_count(), 2 * lights_capacity_, std::size_t(1) << 16}),
                                        max_cluster_indices());
            lights_.allocate(lights_capacity_ * sizeof(std::uint32_t));
        }
        if (clusters_->index_count() > 0)
            lights_.write(clusters_->indices().data(), clusters_->index_count() * sizeof(std::uint32_t));
        valid_ = true;
        view_ = view;
        points_.assign(points.begin(), points.end());
    }
    lists_.bind(kUnitClusterLists);
    lights_.bind(kUnitClusterLights);
    return true;
}

void ClusterUpload::set_uniforms(const ProgramUniforms& u, const glm::vec2& origin, const glm::mat4& v) const {
    glUniform2f(u.cluster_viewport_origin, origin.x, origin.y);
    glUniform2f(u.cluster_tile_size, clusters_->tile_size().x, clusters_->tile_size().y);
    glUniform4f(u.cluster_view_z, v[0][2], v[1][2], v[2][2], v[3][2]);  // row 2 (GLM is column-major)
    glUniform2f(u.cluster_depth, clusters_->near_plane(), clusters_->depth_scale());
}

}  // namespace lightlab
