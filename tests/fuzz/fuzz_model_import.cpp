// libFuzzer target: the whole model import path as a scene loads a file
// (scene/model_loader): written to a private temporary folder, read by the
// importer process behind its pipe, watchdog and memory ceiling. Slow
// (a process per input, a few a second): the importer's own work is fuzzed
// in-process, thousands a second, by fuzz_model_memory, and textures by
// fuzz_texture_decode. The first byte picks the file type, the rest is the
// file. Any input must give geometry or a GeometryError / ImageError naming
// the file; anything else is a bug (ours, or assimp's/stb's reached
// through us). Seeds: tests/fuzz/corpus/model_import/ (made from
// tests/data by tests/fuzz/make_seeds.sh). Textures embedded in a model
// (scene/embedded_texture.hpp) are written under the same folder (the cache
// folder points there), decoded as a texture would be, and removed. The
// importer process is this program started again, as LightLab's is
// LightLab (LLVMFuzzerInitialize below), so the fuzz build needs no lightlab.
#include "scene/embedded_texture.hpp"
#include "scene/image.hpp"
#include "scene/importer_process.hpp"
#include "scene/model_loader.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace {

constexpr const char* kTypes[] = {"obj", "gltf", "glb", "ply", "stl", "off", "png", "jpg", "tga", "bmp"};
constexpr std::size_t kTypeCount = sizeof kTypes / sizeof kTypes[0];

const std::filesystem::path& work_dir() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("lightlab-fuzz-" + std::to_string(getpid()));
        std::filesystem::create_directories(d);
        setenv("XDG_CACHE_HOME", d.c_str(), 1);  // embedded textures land here, not in the user's cache
        return d;
    }();
    return dir;
}

}  // namespace

// `fuzz_model_import import-model --model=PATH [--progress]`: the importer
// process (scene/importer_process.hpp), before libFuzzer reads any flag.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    if (*argc < 3 || std::string((*argv)[1]) != lightlab::kImporterSubcommand) return 0;
    std::string path;
    bool progress = false;
    for (int i = 2; i < *argc; ++i) {
        const std::string arg = (*argv)[i];
        if (arg.rfind("--model=", 0) == 0) path = arg.substr(8);
        progress = progress || arg == "--progress";
    }
    lightlab::run_model_importer(path, progress);
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::string type = kTypes[data[0] % kTypeCount];
    const std::string path = (work_dir() / ("input." + type)).string();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
    }
    try {
        if (type == "png" || type == "jpg" || type == "tga" || type == "bmp") {
            lightlab::Image img = lightlab::load_image(path);
            lightlab::resize_to_fit(img, 64);  // the path a texture over the GL limit takes
        } else {
            lightlab::ModelOptions options;
            options.fit_unit_box = (data[0] / kTypeCount) % 2 == 1;
            // Below libFuzzer's -timeout, so a file that hangs assimp is the
            // refusal we promise, not a fuzzer timeout.
            options.importer_timeout_seconds = 2;
            options.importer_executable = "/proc/self/exe";  // LLVMFuzzerInitialize
            lightlab::ObjectGeometry g = lightlab::load_model(path, options);
            for (const lightlab::Part& part : g.parts)
                for (const std::string* t : {&part.texture, &part.maps.diffuse, &part.maps.specular,
                                             &part.maps.emission, &part.maps.normal})
                    if (lightlab::is_embedded_texture_path(*t)) {
                        try {
                            lightlab::load_image(*t);
                        } catch (const lightlab::ImageError&) {
                        }
                        std::error_code ec;
                        std::filesystem::remove(*t, ec);
                    }
        }
    } catch (const lightlab::GeometryError&) {
    } catch (const lightlab::ImageError&) {
    }
    return 0;
}
