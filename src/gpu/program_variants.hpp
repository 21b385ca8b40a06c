// Which program draws a part: the four passes and their files, and the key
// of a specialised program (every switch of shaders/switches.glsl fixed,
// packed in bits), with the #define text that fixes them. Also the numbers
// the lighting shaders share with C++, written into every lighting program
// as #defines (shader_constant_defines()): no .glsl file repeats them.
// See also gpu/program_cache.hpp, which compiles and keeps the programs.
#pragma once

#include "gpu/shader_program.hpp"
#include "scene/scene.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lightlab {

inline constexpr int kMaxLights = 1024;        // MAX_LIGHTS: lights in the texture buffer
inline constexpr int kLightTexels = 6;         // LIGHT_TEXELS: the vec4s of a Light (shaders/lighting.glsl)
inline constexpr int kMaxUniformLights = 128;  // MAX_UNIFORM_LIGHTS: fewer, in a uniform block (read faster)
inline constexpr int kMaxFixedLights = 8;      // up to this many, light_ends is fixed in a variant

// "#define MAX_LIGHTS 1024\n..." for the lighting shaders: the light limits
// above, the cluster grid (lighting/light_culling.hpp) and the values of
// LightType, TermSet, SpecularModel and DebugView (lighting/lighting.hpp);
// TEXTURE_BUFFERS where the light and cluster lists are texture buffers
// (gpu/texture_buffer.hpp).
const std::string& shader_constant_defines();

// The passes: flat, Gouraud, Phong, Phong with clustered lights.
enum Pass { kFlat, kGouraud, kPhong, kPhongClustered };
inline constexpr int kPassCount = 4;
std::vector<ShaderSource> pass_sources(int pass);
const std::vector<ShaderSource>& shadow_sources();  // the shadow map's depth pass

// Where the lights of one draw are (the light buffer's packing,
// gpu/light_buffer.hpp): `ends` where the shadow slot, the points, the spots
// and the directionals end in shading order.
struct LightLayout {
    int count = 0, points = 0;
    std::array<int, 4> ends{0, 0, 0, 0};
    int shadow_type = -1;  // LightType of the shadow light; -1 none
    bool ranged = false;   // some light has a finite range
};

// The parts of a key. A draw's key is view_key | part_key | layout_key.
std::uint64_t view_key(int pass, const ViewSettings& view, int shadow_type, bool uniform_block);
struct PartSwitches {
    bool texture = false, diffuse_map = false, specular_map = false, emission_map = false;
    bool normal_map = false, unlit = false;
};
std::uint64_t part_key(const PartSwitches& part);
// Which kinds of light are present and whether one has a range; for up to
// kMaxFixedLights lights light_ends too.
std::uint64_t layout_key(const LightLayout& lights);
bool key_fixes_ends(std::uint64_t key);
int key_pass(std::uint64_t key);

// The #defines that fix every switch to the key's values.
std::string program_defines(std::uint64_t key);

}  // namespace lightlab
