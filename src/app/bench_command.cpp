// The bench command (see bench_command.hpp).
#include "app/bench_command.hpp"

#include "app/alloc_counter.hpp"
#include "app/cli.hpp"
#include "app/data_dir.hpp"
#include "app/size_option.hpp"
#include "app/view_layout.hpp"
#include "gpu/frame_target.hpp"
#include "gpu/framebuffer.hpp"
#include "platform/egl_context.hpp"
#include "platform/process_time.hpp"
#include "scene/orbit_camera.hpp"
#include "scene/percentile.hpp"
#include "scene/asset_cache.hpp"
#include "scene/scene_file.hpp"

#include <CLI/CLI.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

namespace lightlab {

namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

glm::vec3 hue_colour(float h) {  // HSV with s = 0.6, v = 1
    glm::vec3 k = glm::clamp(glm::abs(glm::fract(glm::vec3(h) + glm::vec3(1.0f, 2.0f / 3, 1.0f / 3)) * 6.0f - 3.0f) - 1.0f,
                             0.0f, 1.0f);
    return glm::mix(glm::vec3(1.0f), k, 0.6f);
}

}  // namespace

std::vector<Light> grid_of_lights(const Scene& scene, int count) {
    glm::vec3 centre = scene.camera.target;
    float side = 10.0f, ground = 0.0f;
    for (const Object& o : scene.objects)
        if (o.shape == ShapeKind::Plane) {
            centre = o.transform.translate;
            side = o.params.size * o.transform.scale.x;
            ground = o.transform.translate.y;
            break;
        }
    const int n = std::max(1, int(std::ceil(std::sqrt(double(count)))));
    const float spacing = side / float(n);
    std::vector<Light> lights;
    lights.reserve(std::size_t(count));
    for (int i = 0; i < count; ++i) {
        Light l;
        l.type = LightType::Point;
        l.position = {centre.x - side / 2 + (float(i % n) + 0.5f) * spacing, ground + 0.3f * spacing,
                      centre.z - side / 2 + (float(i / n) + 0.5f) * spacing};
        glm::vec3 c = hue_colour(float(i) * 0.618034f);
        l.diffuse = 0.9f * c;
        l.specular = 0.5f * c;
        l.attenuation = {1.0f, 0.0f, 0.0f};
        l.range = 0.75f * spacing;  // pools of light of radius 0.66 spacing on the ground: they touch, barely overlap
        lights.push_back(l);
    }
    return lights;
}

CLI::App* add_bench_command(CLI::App& app, BenchConfig& cfg) {
    CLI::App* bench = app.add_subcommand(
        "bench", "Render headless for N frames and print one JSON object of timings (docs/performance.md)");
    bench->add_option("--scene", cfg.scene_path, "Scene file (JSON); default: the lab's scene")
        ->check(CLI::ExistingFile);
    bench->add_option_function<std::string>(
             "--size",
             [&cfg](const std::string& v) { std::tie(cfg.width, cfg.height) = parse_size(v); },
             "Frame size WxH (default 1280x720; the grid's whole table)")
        ->check(size_validator());
    bench->add_option("--frames", cfg.frames, "Frames measured after 5 warm-up frames (default 100)")
        ->check(CLI::Range(1, 100000));
    bench->add_option("--msaa", cfg.msaa, "Samples per pixel; 0 = exactly one (default 0)")->check(CLI::Range(0, 16));
    const std::map<std::string, ShadingMode> shadings = name_map<ShadingMode>();
    bench->add_option_function<std::string>(
             "--shading", [&cfg, shadings](const std::string& v) { cfg.shading = shadings.at(v); },
             "Override the scene: " + spoken_list<ShadingMode>())
        ->check(CLI::IsMember(shadings));
    bench->add_flag("--grid", cfg.grid, "Draw the 3x3 comparison table (nine views) in each frame");
    bench->add_option_function<int>(
             "--lights", [&cfg](int n) { cfg.lights = n; },
             "Replace the scene's lights by N point lights of finite range over its ground")
        ->check(CLI::Range(1, Renderer::kMaxLights));
    const std::map<std::string, LightCulling> cullings{
        {"auto", LightCulling::Auto}, {"on", LightCulling::On}, {"off", LightCulling::Off}};
    bench->add_option_function<std::string>(
             "--culling", [&cfg, cullings](const std::string& v) { cfg.culling = cullings.at(v); },
             "Clustered light culling: auto (from 8 lights), on, off (default auto)")
        ->check(CLI::IsMember(cullings));
    bench->add_option("--orbit", cfg.orbit_degrees,
                      "Turn the camera DEG degrees about its target (around the world's up axis) each frame, as a drag "
                      "would (default 0: a still view)")
        ->check(CLI::Range(-180.0f, 180.0f));
    return bench;
}

int run_bench(const BenchConfig& cfg) {
    // --- Set-up: scene, context, renderer, target ---
    const std::string path = cfg.scene_path.empty() ? default_scene_path() : cfg.scene_path;
    SceneLoadResult loaded = load_scene_file(path);
    for (const std::string& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    Scene scene = std::move(loaded.scene);
    if (cfg.shading) scene.shading = *cfg.shading;
    if (cfg.lights) scene.lights = grid_of_lights(scene, *cfg.lights);

    HeadlessContext context;
    Renderer renderer(shader_dir(), Renderer::GenericPrograms::OnDemand);
    renderer.set_light_culling(cfg.culling);
    AssetCache assets;
    for (const std::string& w : assets.update(scene)) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const std::string& w : renderer.sync(scene, assets)) std::fprintf(stderr, "warning: %s\n", w.c_str());
    Framebuffer target(cfg.width, cfg.height, cfg.msaa);
    const ViewSettings base = ViewSettings::from_scene(scene);

    // The views one frame draws: one, or the grid's nine (top row first).
    const std::vector<ViewCell> views = layout_views(cfg.grid ? ViewLayout::Grid : ViewLayout::Single,
                                                     {0, 0, cfg.width, cfg.height}, base, 0);

    const int total = kBenchWarmupFrames + cfg.frames;
    std::vector<double> frame_ms, cpu_ms;
    frame_ms.reserve(std::size_t(total));
    cpu_ms.reserve(std::size_t(total));
    bool culled = false;
    OrbitCamera orbit(scene.camera);

    // --- Frames: draw, then wait for the GPU (llvmpipe) to finish ---
    std::uint64_t allocations_before = 0;
    double cpu_before = 0.0;
    for (int f = 0; f < total; ++f) {
        if (f == kBenchWarmupFrames) {
            allocations_before = heap_allocations();
            cpu_before = process_cpu_ms();
        }
        const Clock::time_point start = Clock::now();
        if (cfg.orbit_degrees != 0.0f) {
            orbit.orbit(cfg.orbit_degrees, 0.0f);  // as the window's drag and auto-orbit turn it
            scene.camera = orbit.camera();
        }
        target.bind();
        for (const ViewCell& v : views) {
            renderer.draw(scene, v.view, v.viewport);
            culled = culled || renderer.last_draw_culled();
        }
        const Clock::time_point submitted = Clock::now();
        finish_gpu();
        const Clock::time_point finished = Clock::now();
        if (f >= kBenchWarmupFrames) {
            frame_ms.push_back(ms_between(start, finished));
            cpu_ms.push_back(ms_between(start, submitted));
        }
    }
    const std::uint64_t allocations = heap_allocations() - allocations_before;
    const double process_cpu = (process_cpu_ms() - cpu_before) / double(cfg.frames);
    bind_default_framebuffer();

    // --- Report ---
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    int enabled_lights = 0;
    for (const Light& l : scene.lights) enabled_lights += l.enabled ? 1 : 0;
    const double median = percentile(frame_ms, 50);
    nlohmann::ordered_json j;
    j["scene"] = path;
    j["size"] = std::to_string(cfg.width) + "x" + std::to_string(cfg.height);
    j["grid"] = cfg.grid;
    j["shading"] = to_string(scene.shading);
    j["msaa"] = cfg.msaa;
    j["frames"] = cfg.frames;
    j["orbit_degrees"] = cfg.orbit_degrees;
    j["median_ms"] = median;
    j["p95_ms"] = percentile(frame_ms, 95);
    j["cpu_ms"] = percentile(cpu_ms, 50);
    // The process's CPU time per frame, all threads: the frame's work, less
    // disturbed than wall time by other programs on a shared machine.
    j["process_cpu_ms"] = process_cpu;
    j["fps"] = 1000.0 / median;
    j["triangles"] = renderer.triangle_count();
    j["lights"] = enabled_lights;
    j["light_culling"] = culled;
    j["peak_rss_kb"] = usage.ru_maxrss;
    j["allocations_per_frame"] = double(allocations) / double(cfg.frames);
    j["gl_renderer"] = context.renderer();
    std::printf("%s\n", j.dump().c_str());
    return 0;
}

}  // namespace lightlab
