// Locating the data folders.
#include "app/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace lightlab {

namespace fs = std::filesystem;

std::string data_dir() {
    if (const char* env = std::getenv("LIGHTLAB_DATA_DIR"); env && *env) return env;
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        for (fs::path dir : {exe.parent_path(), exe.parent_path().parent_path()})
            if (fs::exists(dir / "shaders" / "lighting.glsl", ec)) return dir.string();
    }
    return LIGHTLAB_SOURCE_DATA_DIR;
}

std::string shader_dir() { return (fs::path(data_dir()) / "shaders").string(); }

std::string default_scene_path() { return (fs::path(data_dir()) / "scenes" / "default.json").string(); }

}  // namespace lightlab
