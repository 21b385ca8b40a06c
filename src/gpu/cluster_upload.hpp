// The cluster lists of the point lights (lighting/light_culling.hpp) on the
// GPU, as two texture buffers the clustered Phong pass reads
// (shaders/light_clusters.glsl): built and uploaded only when the view or
// a point light changed. Nothing is allocated before the first culled
// draw: a scene of a few lights never pays their ~3 MiB.
#pragma once

#include "gpu/program_cache.hpp"
#include "gpu/texture_buffer.hpp"
#include "lighting/light_culling.hpp"

#include <memory>
#include <span>
#include <vector>

namespace lightlab {

class ClusterUpload {
public:
    ClusterUpload();

    // The lists of `points` for `view`, built (or kept from the last call)
    // and bound on kUnitClusterLists and kUnitClusterLights; false when
    // there would be more entries than the GPU's texture buffer holds.
    bool upload(std::span<const Light> points, const ClusterView& view);

    // The uniforms light_clusters.glsl reads besides the lists, for a
    // viewport whose bottom-left is at `origin` (pixels).
    void set_uniforms(const ProgramUniforms& u, const glm::vec2& origin, const glm::mat4& view) const;

private:
    TextureBuffer lists_;                // RG32UI per cluster: offset, count
    TextureBuffer lights_;               // R32UI light indices
    std::size_t lights_capacity_ = 0;    // entries lights_ holds
    std::unique_ptr<LightClusters> clusters_;
    // What the lists on the GPU were built for.
    bool valid_ = false;
    ClusterView view_;
    std::vector<Light> points_;
};

}  // namespace lightlab
