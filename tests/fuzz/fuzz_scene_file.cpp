// libFuzzer target: the scene-file parser (scene/scene_file.hpp). Any input
// must give a scene or a SceneError; anything else (a crash, a sanitizer
// report, another exception) is a bug. A parsed scene must also serialize
// and parse again. Built by `make fuzz` (-DLIGHTLAB_FUZZ=ON, clang).
#include "scene/scene_file.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    lightlab::SceneLoadResult r;
    try {
        r = lightlab::parse_scene(text, "fuzz.json", "");
    } catch (const lightlab::SceneError&) {
        return 0;  // refused with a message: fine
    }
    // What we accepted we must be able to write and read back.
    lightlab::parse_scene(lightlab::scene_to_json(r.scene), "round-trip.json", "");
    return 0;
}
