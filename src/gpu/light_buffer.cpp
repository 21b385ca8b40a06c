// The packed lights and their buffers.
#include "gpu/light_buffer.hpp"

#include "gpu/program_cache.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lightlab {

namespace {

void copy3(float* dst, const glm::vec3& v, float w) {
    dst[0] = v.x;
    dst[1] = v.y;
    dst[2] = v.z;
    dst[3] = w;
}

}  // namespace

// A light a row in the 2D route: its texels at (k, i), no index maths (LIGHT_TEXELS).
LightBuffer::LightBuffer() : texture_buffer_(GL_RGBA32F, sizeof(packed_), kLightTexels) {
    glGenBuffers(1, &ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, ubo_);
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(kMaxUniformLights * sizeof(PackedLight)), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    point_lights_.resize(kMaxLights);
}

LightBuffer::~LightBuffer() { glDeleteBuffers(1, &ubo_); }

const LightLayout& LightBuffer::pack(std::span<const Light> all, int shadow_light) {
    const std::span<const Light> lights = all.first(std::min(all.size(), std::size_t(kMaxLights)));
    LightLayout l;
    for_each_in_shading_order(lights, shadow_light, [&](std::size_t i) {
        const Light& light = lights[i];
        if (int(i) == shadow_light) l.shadow_type = int(light.type);
        PackedLight& p = packed_[std::size_t(l.count++)];
        const bool positional = light.type != LightType::Directional;
        copy3(p.position_type, light.position, float(int(light.type)));  // = LIGHT_* (shader_constant_defines())
        copy3(p.direction_enabled, light.direction, 1.0f);
        copy3(p.diffuse, light.diffuse, 1.0f);
        copy3(p.specular, light.specular, 1.0f);
        copy3(p.attenuation, light.attenuation, positional ? light.range : 0.0f);
        l.ranged = l.ranged || (positional && light.range > 0.0f);
        // The same expressions as spot_cone() in src/lighting/lighting.cpp, so both get the same floats.
        copy3(p.cone,
              {std::cos(glm::radians(light.inner_cone_degrees)), std::cos(glm::radians(light.outer_cone_degrees)), 0.0f},
              0.0f);
        if (int(i) == shadow_light) {
            l.ends[0] = l.count;
        } else if (light.type == LightType::Point) {
            point_lights_[std::size_t(l.points++)] = light;
            l.ends[1] = l.count;
        } else if (light.type == LightType::Spot) {
            l.ends[2] = l.count;
        }
        l.ends[3] = l.count;
    });
    l.ends[1] = std::max(l.ends[1], l.ends[0]);  // an empty kind ends where the one before it does
    l.ends[2] = std::max(l.ends[2], l.ends[1]);
    layout_ = l;
    return layout_;
}

void LightBuffer::upload(bool uniform_block) {
    const std::size_t bytes = std::size_t(layout_.count) * sizeof(PackedLight);
    // The same lights as the last upload (the grid's nine views, a still
    // scene) are not written again: on llvmpipe writing a buffer that queued
    // draws still read first waits for those draws to be rasterized.
    const bool same = bytes == uploaded_bytes_ && std::memcmp(uploaded_.data(), packed_.data(), bytes) == 0;
    if (uniform_block) {
        glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, ubo_);
        if (bytes > 0 && !(same && ubo_current_)) glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(bytes), packed_.data());
    }
    if (bytes > 0 && !same) {
        texture_buffer_.write(packed_.data(), bytes);
        std::memcpy(uploaded_.data(), packed_.data(), bytes);
    }
    // The uniform block is written only by draws that read it: it holds
    // these lights if this draw wrote it, or it held them and they stayed.
    ubo_current_ = uniform_block || (same && ubo_current_);
    uploaded_bytes_ = bytes;
    texture_buffer_.bind(kUnitLights);
}

}  // namespace lightlab
