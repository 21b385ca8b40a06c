// libFuzzer target: what the importer child does with a model file (header
// checks, assimp's read, our repair, normals, fit, limits), in this process
// from memory (load_model_from_memory), so it runs thousands of inputs a
// second. The first byte picks the format and whether to fit the unit box,
// the rest is the file. Any input must give geometry or a GeometryError
// naming the file. The fork, pipe and watchdog around it are fuzzed by the
// slower fuzz_model_import. Seeds: tests/fuzz/corpus/model_memory/
// (tests/fuzz/make_seeds.sh, from tests/data).
#include "scene/model_loader.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <string>

namespace {

constexpr const char* kTypes[] = {"obj", "gltf", "glb", "ply", "stl", "off"};
constexpr std::size_t kTypeCount = sizeof kTypes / sizeof kTypes[0];

// Embedded textures are written below the cache folder: a private one.
const std::filesystem::path& work_dir() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("lightlab-fuzz-memory-" + std::to_string(getpid()));
        std::filesystem::create_directories(d);
        setenv("XDG_CACHE_HOME", d.c_str(), 1);
        return d;
    }();
    return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::string name = (work_dir() / (std::string("input.") + kTypes[data[0] % kTypeCount])).string();
    lightlab::ModelOptions options;
    options.fit_unit_box = (data[0] / kTypeCount) % 2 == 1;
    try {
        lightlab::ObjectGeometry g = lightlab::load_model_from_memory(name, std::span(data + 1, size - 1), options);
        for (const lightlab::Part& part : g.parts)
            if (part.mesh.indices.size() % 3 != 0) std::abort();  // the clean-up's promise: whole triangles
    } catch (const lightlab::GeometryError&) {
    }
    return 0;
}
