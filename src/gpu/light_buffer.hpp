// The lights of one draw on the GPU: the enabled lights packed six vec4
// each in shading order (the Light struct of shaders/lighting.glsl), in a
// texture buffer that every program can read and, for up to
// kMaxUniformLights, a uniform block that the specialised programs read
// faster. The packed point lights are kept for the cluster lists
// (gpu/cluster_upload.hpp).
#pragma once

#include "gpu/program_variants.hpp"
#include "gpu/texture_buffer.hpp"
#include "lighting/lighting.hpp"

#include <array>
#include <span>
#include <vector>

namespace lightlab {

class LightBuffer {
public:
    LightBuffer();
    ~LightBuffer();
    LightBuffer(const LightBuffer&) = delete;
    LightBuffer& operator=(const LightBuffer&) = delete;

    // Pack the enabled ones of the first kMaxLights `lights` in shading
    // order (lighting/lighting.hpp: `shadow_light` first, then the points,
    // spots and directionals). No allocation.
    const LightLayout& pack(std::span<const Light> lights, int shadow_light);
    const LightLayout& layout() const { return layout_; }
    // The packed point lights, in shading order.
    std::span<const Light> point_lights() const { return {point_lights_.data(), std::size_t(layout_.points)}; }

    // Upload what pack() made: into the texture buffer (bound on
    // kUnitLights) always, so a failed variant's generic fallback sees the
    // lights, and into the uniform block when `uniform_block`.
    void upload(bool uniform_block);

private:
    struct PackedLight {
        float position_type[4];
        float direction_enabled[4];
        float diffuse[4];
        float specular[4];
        float attenuation[4];  // w: range, 0 = unlimited
        float cone[4];         // spot: cos(inner), cos(outer)
    };
    LightLayout layout_;
    std::array<PackedLight, kMaxLights> packed_{};  // reused: no allocation per frame
    std::vector<Light> point_lights_;                // kMaxLights, the first layout_.points used
    std::array<PackedLight, kMaxLights> uploaded_{};  // what the GPU holds: unchanged lights are not written again
    std::size_t uploaded_bytes_ = 0;
    bool ubo_current_ = false;                       // the uniform block holds uploaded_ too
    GLuint ubo_ = 0;                                 // the first kMaxUniformLights lights
    TextureBuffer texture_buffer_;                   // all of them, 6 RGBA32F texels each
    static_assert(sizeof(PackedLight) == kLightTexels * 4 * sizeof(float));
};

}  // namespace lightlab
