// The browser's entry point (docs/web.md): the page's query parameters
// become the window's command-line options (app/window_options.hpp: the
// same names, values and messages), then the same run_window() as the
// desktop's `lightlab`. Files the user opens with the page's file input
// arrive as SDL_DROPFILE events, as a file dropped on the desktop window.
// The query is web/page.js's: a scene or exercise named by a URL has been
// fetched by then, and its parameter names the copy under /course/.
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

#include <cctype>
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
            // 1: the lab's own; a path: of the page's data, or page.js's copy of a URL.
            if (value.empty()) throw SceneError("?exercise=: 1, or the exercise file's URL");
            args.insert(args.begin(), {"--exercise", value == "1" || value[0] == '/' ? value : "/lightlab/" + value});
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
// first time. Takes language=, size=, frames=. The shaders are written in
// the page's own editor under the canvas (web/editor/editor.js), not the
// window's ImGui one.
//
// The course's exercise (page.js's copy of ?exercise=URL) has a folder of
// its own, named for where it came from: /persist/course/HOST/PATH.
bool is_course_copy(const std::string& path) { return path.rfind(kPageCourseDir, 0) == 0; }

std::string student_folder(const std::string& exercise_path) {
    if (!is_course_copy(exercise_path)) return "/persist/exercise";
    std::string folder = "/persist/course/";
    for (char c : exercise_path.substr(std::string(kPageCourseDir).size()))
        folder += std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '-' || c == '_' ? c : '_';
    return folder;
}

int start_exercise(const std::string& exercise_path, const std::vector<std::string>& args) {
    ExerciseConfig cfg;
    if (exercise_path != "1") cfg.exercise_path = exercise_path;
    // The canvas: the page's width, above the page's editor (web/page.js).
    cfg.window_width = EM_ASM_INT({ return window.innerWidth; });
    cfg.window_height = EM_ASM_INT({ return LightLabPage.canvasHeight(); });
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
    // A course file not downloaded (page.js): its message, and the lab's exercise.
    if (const std::string e = emscripten_run_script_string("LightLabPage.startError()"); !e.empty()) {
        page_notice(e);
        page_status_error(e);
    }
    std::optional<Exercise> exercise;
    try {
        exercise = load_exercise_file(cfg.exercise_path.empty() ? default_exercise_path() : cfg.exercise_path);
    } catch (const ExerciseError& e) {
        if (cfg.exercise_path.empty()) throw;
        // The course's file is refused: its message, and the lab's exercise.
        const std::string message = page_public_text(e.what());
        std::fprintf(stderr, "%s\n", message.c_str());
        page_notice(message);
        page_status_error(message);
        cfg.exercise_path.clear();
        exercise = load_exercise_file(default_exercise_path());
    }
    cfg.dir = student_folder(cfg.exercise_path);
    if (missing_student_file(cfg, *exercise)) {
        const StarterFiles files = write_starter_files(cfg, *exercise);
        if (!files.error.empty()) throw SceneError(files.error);
    }
    return run_exercise_window(cfg, *exercise);
}

int start(const std::string& query) {
    RunConfig cfg;
    // Without size=WxH the canvas fills the browser's window.
    cfg.window.width = EM_ASM_INT({ return window.innerWidth; });
    cfg.window.height = EM_ASM_INT({ return window.innerHeight; });
    std::vector<std::string> args = options_from_query(query);
    if (!args.empty() && args[0] == "--exercise") return start_exercise(args[1], {args.begin() + 2, args.end()});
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
    // A scene of the course's server that cannot be read: its message, and the default scene.
    cfg.window.default_scene_if_unreadable = is_course_copy(cfg.scene_path);
    if (const std::string e = emscripten_run_script_string("LightLabPage.startError()"); !e.empty())
        cfg.window.start_errors.push_back(e);  // a course file not downloaded (page.js)
    return run_window(cfg);
}

}  // namespace

int main() {
    // SDL's keys from the canvas only, not the whole page: the page's
    // editor and buttons take theirs as the browser gives them (SDL would
    // stop the browser's own action of every key it reads).
    SDL_SetHint(SDL_HINT_EMSCRIPTEN_KEYBOARD_ELEMENT, "#canvas");
    const std::string query = emscripten_run_script_string("LightLabPage.query()");
    try {
        return start(query);
    } catch (const std::exception& e) {  // SceneError, GeometryError, ImageError, a GL or SDL failure
        const std::string message = page_public_text(e.what());
        std::fprintf(stderr, "%s\n", message.c_str());
        page_status_error(message);
        // In words, in the page's language (no WebGL2: what to do).
        EM_ASM({ LightLabPage.startFailed(UTF8ToString($0)); }, message.c_str());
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
