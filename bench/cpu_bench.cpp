// The CPU side of LightLab under Google Benchmark: mesh generation, normal
// computation (the inverse transpose per object; smooth normals of a model
// without them, through assimp), scene load, the CPU reference rasterizer
// and the light culling. Run by `make bench`; see docs/performance.md.
#include "lighting/light_culling.hpp"
#include "reference/rasterizer.hpp"
#include "scene/geometry.hpp"
#include "scene/model_loader.hpp"
#include "scene/scene_file.hpp"
#include "scene/shapes.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

using namespace lightlab;

namespace {

const std::string kDefaultScene = std::string(LIGHTLAB_SOURCE_DATA_DIR) + "/scenes/default.json";

void BM_MakeSphere(benchmark::State& state) {
    const int slices = int(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(make_sphere(1.0f, slices, slices / 2));
    state.SetItemsProcessed(state.iterations() * make_sphere(1.0f, slices, slices / 2).triangle_count());
}
BENCHMARK(BM_MakeSphere)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_MakeTeapot(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(make_teapot(1.0f, int(state.range(0))));
}
BENCHMARK(BM_MakeTeapot)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);

void BM_NormalMatrix(benchmark::State& state) {
    Transform t;
    t.scale = {1.0f, 2.0f, 0.5f};
    t.rotate_degrees = 30.0f;
    for (auto _ : state) benchmark::DoNotOptimize(normal_matrix(t.world()));
}
BENCHMARK(BM_NormalMatrix);

// assimp's smooth normals for an OBJ that has none (a 128 x 64 grid).
void BM_SmoothNormalsOfAModel(benchmark::State& state) {
    const std::string path = (std::filesystem::temp_directory_path() / "lightlab-cpu-bench-grid.obj").string();
    {
        Mesh m = make_plane(2.0f, 128);
        std::FILE* f = std::fopen(path.c_str(), "w");
        for (const Vertex& v : m.vertices) std::fprintf(f, "v %f %f %f\n", v.position.x, v.position.y, v.position.z);
        for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3)
            std::fprintf(f, "f %u %u %u\n", m.indices[i] + 1, m.indices[i + 1] + 1, m.indices[i + 2] + 1);
        std::fclose(f);
    }
    for (auto _ : state) benchmark::DoNotOptimize(load_model(path));
    std::filesystem::remove(path);
}
BENCHMARK(BM_SmoothNormalsOfAModel)->Unit(benchmark::kMillisecond);

void BM_LoadDefaultScene(benchmark::State& state) {
    for (auto _ : state) {
        Scene s = load_scene_file(kDefaultScene).scene;
        for (const Object& o : s.objects) benchmark::DoNotOptimize(build_geometry(s, o));
    }
}
BENCHMARK(BM_LoadDefaultScene)->Unit(benchmark::kMillisecond);

void BM_CpuReference(benchmark::State& state) {
    Scene s = load_scene_file(kDefaultScene).scene;
    std::vector<ObjectGeometry> g;
    for (const Object& o : s.objects) g.push_back(build_geometry(s, o));
    ReferenceOptions opt;
    opt.width = int(state.range(0));
    opt.height = opt.width * 3 / 4;
    for (auto _ : state) benchmark::DoNotOptimize(render_reference(s, g, ViewSettings::from_scene(s), opt));
}
BENCHMARK(BM_CpuReference)->Arg(160)->Arg(320)->Unit(benchmark::kMillisecond);

void BM_LightCulling(benchmark::State& state) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Light> lights(std::size_t(state.range(0)));
    for (Light& l : lights) {
        l.position = {8 * u(rng), 0.5f, 8 * u(rng)};
        l.range = 1.0f;
    }
    Camera c;
    c.eye = {0, 8, 8};
    ClusterView v;
    v.view = c.view();
    v.projection = c.projection(16.0f / 9.0f);
    v.width = 1280;
    v.height = 720;
    LightClusters clusters(1024, 1 << 22);
    for (auto _ : state) benchmark::DoNotOptimize(clusters.build(lights, v));
}
BENCHMARK(BM_LightCulling)->Arg(16)->Arg(256)->Arg(1024)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
