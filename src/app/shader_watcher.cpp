// Shader file watching (see shader_watcher.hpp).
#include "app/shader_watcher.hpp"

#include <system_error>

namespace lightlab {

namespace fs = std::filesystem;

bool ShaderWatcher::changed(const std::vector<std::string>& files) {
    bool any = false;
    for (const std::string& f : files) {
        std::error_code ec;
        auto t = fs::last_write_time(f, ec);
        auto stamp = ec ? fs::file_time_type::min() : t;
        auto it = seen_.find(f);
        if (it == seen_.end()) seen_[f] = stamp;
        else if (it->second != stamp) {
            it->second = stamp;
            any = true;
        }
    }
    return any;
}

std::vector<std::string> shader_paths(const std::string& dir, const std::vector<std::string>& files) {
    std::vector<std::string> paths;
    for (const std::string& f : files) paths.push_back((fs::path(dir) / f).string());
    return paths;
}

}  // namespace lightlab
