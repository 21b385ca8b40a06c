// The browser's entry point (docs/web.md): the page's query parameters
// become the window's command-line options (app/window_options.hpp: the
// same names, values and messages), then the same run_window() as the
// desktop's `lightlab`. Files the user opens with the page's file input
// arrive as SDL_DROPFILE events, as a file dropped on the desktop window.
#include "app/cli.hpp"
#include "app/exercise_files.hpp"
#include "app/exercise_window.hpp"
#include "app/imgui_session.hpp"
#include "app/window_app.hpp"
#include "app/window_options.hpp"
#include "platform/page_services.hpp"
#include "scene/geometry.hpp"
#include "scene/scene_file.hpp"

#include <SDL.h>
#include <emscripten.h>

#include <cstdio>
#include <map>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

namespace {

using namespace lightlab;

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// application/x-www-form-urlencoded: '+' is a space, %XX a byte.
std::string url_decode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '+') out += ' ';
        else if (s[i] == '%' && i + 2 < s.size() && hex_digit(s[i + 1]) >= 0 && hex_digit(s[i + 2]) >= 0) {
            out += char(hex_digit(s[i + 1]) * 16 + hex_digit(s[i + 2]));
            i += 2;
        } else out += s[i];
    }
    return out;
}

// "?scene=scenes/a.json&view=grid" -> the window's options. A value-less
// switch (panel, vsync) takes 0 or 1.
std::vector<std::string> options_from_query(const std::string& query) {
    static const std::map<std::string, std::string> options = {
        {"scene", "--scene"},         {"view", "--view"},           {"shading", "--shading"},
        {"terms", "--terms"},         {"specular_model", "--specular-model"}, {"language", "--language"},
        {"size", "--window-size"},    {"frames", "--frames"},       {"pitfall", "--pitfall"},
        {"debug_view", "--debug-view"}, {"frame_time", "--frame-time"}, {"exercise", "--exercise"}};
    std::vector<std::string> args;
    std::size_t at = query.empty() || query[0] != '?' ? 0 : 1;
    while (at < query.size()) {
        std::size_t end = query.find('&', at);
        if (end == std::string::npos) end = query.size();
        const std::string pair = query.substr(at, end - at);
        at = end + 1;
        if (pair.empty()) continue;
        const std::size_t eq = pair.find('=');
        const std::string key = url_decode(pair.substr(0, eq));
        const std::string value = eq == std::string::npos ? "" : url_decode(pair.substr(eq + 1));
        if (key == "panel" || key == "vsync") {
            if (value != "0" && value != "1") throw SceneError("?" + key + "=" + value + ": 0 or 1");
            if (value == "0") args.push_back(key == "panel" ? "--no-panel" : "--no-vsync");
            continue;
        }
        if (key == "exercise") {  // first, whatever the order: it decides which window
            if (value != "1") throw SceneError("?exercise=" + value + ": 1 opens the exercise");
            args.insert(args.begin(), {"--exercise", "1"});
            continue;
        }
        auto it = options.find(key);
        if (it == options.end()) {
            std::string known = "panel, vsync";
            for (const auto& [name, option] : options) known += ", " + name;
            throw SceneError("?" + key + ": unknown parameter (known: " + known + ")");
        }
        args.push_back(it->second);
        // Paths name the page's own files (scenes/..., assets/...), as in the repository.
        args.push_back(key == "scene" && !value.empty() && value[0] != '/' ? "/lightlab/" + value : value);
    }
    return args;
}

// ?exercise=1: the exercise window (docs/exercise.md) with its shader
// editor, on the student's folder in the page (kept in the browser's
// storage, web/shell.html); the sheet's starting point is written there the
// first time. Takes language=, size=, frames=.
int start_exercise(const std::vector<std::string>& args) {
    ExerciseConfig cfg;
    cfg.dir = "/persist/exercise";
    cfg.editor = true;
    cfg.window_width = EM_ASM_INT({ return window.innerWidth; });
    cfg.window_height = EM_ASM_INT({ return window.innerHeight; });
    for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
        const std::string& option = args[i];
        const std::string& value = args[i + 1];
        if (option == "--language") {
            if (value != "en" && value != "hu") throw SceneError("?language=" + value + ": en or hu");
            cfg.language = value == "hu" ? Language::Hungarian : Language::English;
        } else if (option == "--window-size") {
            std::tie(cfg.window_width, cfg.window_height) = parse_size(value);
        } else if (option == "--frames") {
            cfg.frames = std::stoi(value);
        } else {
            throw SceneError("?" + option.substr(2) + ": not a parameter of the exercise (language, size, frames)");
        }
    }
    std::optional<Exercise> exercise = load_exercise(cfg);
    if (!exercise) throw SceneError(default_exercise_path() + ": cannot be read");
    if (missing_student_file(cfg, *exercise)) {
        const StarterFiles files = write_starter_files(cfg, *exercise);
        if (!files.error.empty()) throw SceneError(files.error);
    }
    return run_exercise_window(cfg);
}

int start(const std::string& query) {
    RunConfig cfg;
    // Without size=WxH the canvas fills the browser's window.
    cfg.window.width = EM_ASM_INT({ return window.innerWidth; });
    cfg.window.height = EM_ASM_INT({ return window.innerHeight; });
    std::vector<std::string> args = options_from_query(query);
    if (!args.empty() && args[0] == "--exercise") return start_exercise({args.begin() + 2, args.end()});
    CLI::App app{"LightLab in the browser", "lightlab"};
    app.add_option("--scene", cfg.scene_path, "Scene file (JSON)")->check(CLI::ExistingFile);
    std::string window_size_text;
    add_window_options(app, cfg, window_size_text);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    try {
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        throw SceneError(std::string("page parameters: ") + e.what());
    }
    if (!window_size_text.empty()) std::tie(cfg.window.width, cfg.window.height) = parse_size(window_size_text);
    return run_window(cfg);
}

}  // namespace

int main() {
    const std::string query = emscripten_run_script_string("window.location.search");
    try {
        return start(query);
    } catch (const std::exception& e) {  // SceneError, GeometryError, ImageError, a GL or SDL failure
        std::fprintf(stderr, "%s\n", e.what());
        page_status_error(e.what());
        return 2;
    }
}

// The next frame as a PNG at /capture.png in the page's file system (the
// status's "captures" goes up when it is there): the browser tests' view of
// the canvas, exactly the pixels drawn, as the desktop's --screenshot.
extern "C" EMSCRIPTEN_KEEPALIVE void lightlab_web_capture() { page_request_capture(); }

// Text from the page's paste event (web/shell.html: Ctrl+V or Cmd+V, or
// the browser's Paste), for the active text field: the shader editor.
extern "C" EMSCRIPTEN_KEEPALIVE void lightlab_web_paste(const char* text) { ImGuiSession::paste_text(text); }

// The page's file input (web/shell.html) wrote the file, and the files it
// refers to, into the page's file system; this hands it to the window.
extern "C" EMSCRIPTEN_KEEPALIVE void lightlab_web_open_file(const char* path) {
    SDL_Event e{};
    e.type = SDL_DROPFILE;
    e.drop.file = SDL_strdup(path);  // freed by the window (app/window_app.cpp)
    if (SDL_PushEvent(&e) != 1) SDL_free(e.drop.file);
}
