// The window's shader files watched by modification time: the window
// reloads its programs when one changes (Ctrl+R does it at once;
// docs/controls.md).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lightlab {

class ShaderWatcher {
public:
    // True when any file's mtime differs from the last look (a file that
    // vanished counts as changed; editors replace files by rename). The
    // first look at a file remembers its time and reports no change.
    bool changed(const std::vector<std::string>& files);

private:
    std::map<std::string, std::filesystem::file_time_type> seen_;
};

// `files` named relative to `dir` (as Renderer::shader_files() names them), as paths.
std::vector<std::string> shader_paths(const std::string& dir, const std::vector<std::string>& files);

}  // namespace lightlab
