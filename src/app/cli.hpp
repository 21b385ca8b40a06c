// The command line: `lightlab [--scene F]` (the window), `lightlab render`,
// `lightlab grid`. Parses into one RunConfig shared by every command.
#pragma once

#include "scene/language.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lightlab {

enum class Command { Window, Render, Grid };

// The window's scriptable options (tests drive the window with these).
struct WindowOptions {
    int width = 1280, height = 800;  // --window-size, in window coordinates
    int frames = 0;                  // --frames N: quit after N frames; 0 = run until closed
    std::string screenshot_path;     // --screenshot FILE: the last frame as PNG
    std::string view = "single";     // --view single|grid|row|pitfall-split (--grid = grid)
    bool panel = true;               // --no-panel hides every ImGui window (clean images)
    bool vsync = true;               // --no-vsync
    Pitfalls pitfalls;               // --pitfall NAME (repeatable): switched on at start
    double frame_time_ms = 0.0;      // --frame-time MS: animations step this much per frame; 0 = the clock
    Language language = Language::English;  // --language en|hu: the UI's (Hungarian: the course's)
    bool timing = false;             // --timing: at exit, one JSON line of frame times on stdout
    // The page's scene from the course's server (web/web_main.cpp): one
    // that cannot be read gives its message on screen and the default scene.
    bool default_scene_if_unreadable = false;
    std::vector<std::string> start_errors;  // shown on screen at start (the page: a course file not downloaded)
};

// One configuration for interactive and headless runs.
struct RunConfig {
    Command command = Command::Window;
    std::string scene_path;  // empty: the default scene
    std::string out_path;
    std::string shadow_map_path;  // render: also write the view of the shadow map
    int width = 800, height = 600;            // render
    int cell_width = 320, cell_height = 240;  // grid
    int msaa = 4;                             // 0: one sample per pixel
    std::optional<ShadingMode> shading;       // overrides of the scene's values
    std::optional<TermSet> terms;
    std::optional<SpecularModel> specular_model;
    DebugView debug_view = DebugView::Shaded;  // --debug-view: a false-colour view (render, grid and the window)
    WindowOptions window;                     // the interactive window
};

// Parse and run; returns the process exit code (0 ok, 2 bad input, 1 other
// failure). Every error is one line on stderr.
int run_cli(int argc, char** argv);

// Exposed for tests: "640x480" -> (640, 480); throws std::invalid_argument.
std::pair<int, int> parse_size(const std::string& text);

}  // namespace lightlab
