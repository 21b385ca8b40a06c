// `lightlab bench`: renders a scene headless (EGL) for N frames and prints
// one JSON object with frame times (median, p95; the GPU finished, glFinish
// per frame), CPU time per frame, triangles, lights, fps, peak resident
// memory and heap allocations per frame in the steady state. With --orbit
// the camera moves every frame, as when the user drags it: nothing the
// renderer keeps per view (the light lists) is reused.
// See also bench/baseline.cpp (the floor it is compared against) and
// docs/performance.md (the keys, how `make bench` uses them).
#pragma once

#include "gpu/renderer.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace lightlab {

struct BenchConfig {
    std::string scene_path;  // empty: the default scene
    int width = 1280, height = 720;
    int frames = 100;  // measured, after kBenchWarmupFrames
    int msaa = 0;      // 0: one sample per pixel, as the baseline
    std::optional<ShadingMode> shading;
    bool grid = false;              // the 3x3 comparison table in one frame of width x height
    std::optional<int> lights;      // replace the scene's lights by this many point lights of finite range
    LightCulling culling = LightCulling::Auto;
    float orbit_degrees = 0.0f;     // the camera turns this much about its target each frame
};

// The warm-up frames before measuring (shader compilation, first uploads).
constexpr int kBenchWarmupFrames = 5;

// Adds the `bench` subcommand to `app`, parsing into `cfg`.
CLI::App* add_bench_command(CLI::App& app, BenchConfig& cfg);

// Run it; prints the JSON on stdout. Throws SceneError, GeometryError,
// ImageError, std::invalid_argument on bad input.
int run_bench(const BenchConfig& cfg);

// Exposed for tests: `count` point lights of finite range in a grid over the
// scene's first plane (or 10 x 10 around the camera target), 0.3 spacing
// above it with a range of 0.75 spacing (pools of light on the ground that
// just touch: about 1.5 lights reach a ground point), colours around the hue
// circle. Deterministic.
std::vector<Light> grid_of_lights(const Scene& scene, int count);

}  // namespace lightlab
