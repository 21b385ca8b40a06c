// Model loading against assimp itself, and the processed-mesh cache:
//   load_bench --obj FILE [--write-sphere SLICES STACKS]
// writes the OBJ first if asked (a UV sphere, 2*S*(T-1) triangles, with
// normals and UVs), then times, in this order: assimp's ReadFile with
// load_model's flags; load_model (assimp + our conversion); the cached load
// with an empty cache (load + cache write); the cached load again (a hit).
// Prints one JSON object; see docs/performance.md.
#include "scene/mesh_cache.hpp"
#include "scene/model_loader.hpp"
#include "scene/shapes.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

using namespace lightlab;
using Clock = std::chrono::steady_clock;

namespace {

template <class F>
double time_ms(F&& f) {
    Clock::time_point t = Clock::now();
    f();
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

void write_sphere_obj(const std::string& path, int slices, int stacks) {
    Mesh m = make_sphere(1.0f, slices, stacks);
    std::string tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) {
        std::fprintf(stderr, "load_bench: %s: cannot write\n", tmp.c_str());
        std::exit(2);
    }
    for (const Vertex& v : m.vertices) std::fprintf(f, "v %.6f %.6f %.6f\n", v.position.x, v.position.y, v.position.z);
    for (const Vertex& v : m.vertices) std::fprintf(f, "vn %.6f %.6f %.6f\n", v.normal.x, v.normal.y, v.normal.z);
    for (const Vertex& v : m.vertices) std::fprintf(f, "vt %.6f %.6f\n", v.uv.x, v.uv.y);
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        unsigned a = m.indices[i] + 1, b = m.indices[i + 1] + 1, c = m.indices[i + 2] + 1;
        std::fprintf(f, "f %u/%u/%u %u/%u/%u %u/%u/%u\n", a, a, a, b, b, b, c, c, c);
    }
    std::fclose(f);
    std::filesystem::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
    std::string obj;
    int slices = 0, stacks = 0;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--obj" && i + 1 < argc) obj = argv[++i];
        else if (a == "--write-sphere" && i + 2 < argc) {
            slices = std::atoi(argv[++i]);
            stacks = std::atoi(argv[++i]);
        } else {
            std::fprintf(stderr, "usage: load_bench --obj FILE [--write-sphere SLICES STACKS]\n");
            return 2;
        }
    }
    if (obj.empty()) return 2;
    if (slices > 0 && !std::filesystem::exists(obj)) write_sphere_obj(obj, slices, stacks);

    std::size_t triangles = 0;
    // The same flags as load_model (src/scene/model_loader.cpp).
    const double assimp_ms = time_ms([&] {
        Assimp::Importer importer;
        importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
        const aiScene* s = importer.ReadFile(
            obj, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                     aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_FindDegenerates |
                     aiProcess_FindInvalidData | aiProcess_ValidateDataStructure);
        if (!s) {
            std::fprintf(stderr, "load_bench: %s: %s\n", obj.c_str(), importer.GetErrorString());
            std::exit(2);
        }
        for (unsigned i = 0; i < s->mNumMeshes; ++i) triangles += s->mMeshes[i]->mNumFaces;
    });
    const double load_model_ms = time_ms([&] { load_model(obj); });

    const std::string dir = mesh_cache_dir();
    if (dir.empty()) {
        std::fprintf(stderr, "load_bench: no cache folder (set XDG_CACHE_HOME)\n");
        return 2;
    }
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);  // a cold cache
    bool hit_first = true, hit_second = false;
    const double first_ms = time_ms([&] { load_model_cached(obj, {}, &hit_first); });
    const double second_ms = time_ms([&] { load_model_cached(obj, {}, &hit_second); });
    std::printf("{\"obj\":\"%s\",\"triangles\":%zu,\"assimp_ms\":%.1f,\"load_model_ms\":%.1f,"
                "\"cached_first_ms\":%.1f,\"cached_second_ms\":%.1f,\"first_was_hit\":%s,\"second_was_hit\":%s,"
                "\"load_over_assimp\":%.3f,\"first_over_second\":%.1f}\n",
                obj.c_str(), triangles, assimp_ms, load_model_ms, first_ms, second_ms, hit_first ? "true" : "false",
                hit_second ? "true" : "false", load_model_ms / assimp_ms, first_ms / second_ms);
    return 0;
}
