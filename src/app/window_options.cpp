// The window's command-line options.
#include "app/window_options.hpp"

#include "app/size_option.hpp"
#include "app/view_layout.hpp"

#include <vector>

namespace lightlab {

void add_window_options(CLI::App& app, RunConfig& cfg, std::string& window_size_text) {
    app.add_option("--window-size", window_size_text, "Window size WxH (default 1280x800)")->check(size_validator());
    app.add_option("--frames", cfg.window.frames, "Quit after N frames (for scripts; default: run until closed)")
        ->check(CLI::Range(1, 100000000));
    app.add_option("--screenshot", cfg.window.screenshot_path, "Write the last frame as a PNG when the window quits");
    app.add_option("--view", cfg.window.view, "Start with this view: single, grid (3x3), row (1x3), pitfall-split")
        ->check(CLI::IsMember(names_in_order<ViewLayout>()));
    app.add_option("--frame-time", cfg.window.frame_time_ms,
                   "Advance animations (auto-orbit, lights, fly moves) by MS per frame instead of the clock, "
                   "for reproducible scripts")
        ->check(CLI::Range(0.001, 1000.0));
    app.add_option_function<std::string>(
           "--language", [&cfg](const std::string& v) { cfg.window.language = v == "hu" ? Language::Hungarian : Language::English; },
           "The UI's language: en (English, the default) or hu (magyar)")
        ->check(CLI::IsMember({"en", "hu"}));
    app.add_flag_callback("--grid", [&cfg] { cfg.window.view = "grid"; }, "Start with the 3x3 grid (= --view grid)");
    app.add_flag_callback("--no-panel", [&cfg] { cfg.window.panel = false; }, "Start with the panel hidden (Tab shows it)");
    app.add_flag("--timing", cfg.window.timing,
                 "At exit, print one JSON object of frame times (median, p95 ms; panel shown or not) on stdout "
                 "(docs/performance.md: the UI's overhead)");
    app.add_flag_callback("--no-vsync", [&cfg] { cfg.window.vsync = false; }, "Start with vsync off");
    std::map<std::string, bool Pitfalls::*> pitfalls;
    std::string pitfall_list;
    for (const NamedPitfall& p : pitfall_names()) {
        if (!p.in_shaders) continue;  // the exercise's, on the CPU only
        pitfalls.emplace(p.name, p.flag);
        pitfall_list += (pitfall_list.empty() ? "" : ", ") + std::string(p.name);
    }
    app.add_option_function<std::vector<std::string>>(
           "--pitfall",
           [&cfg, pitfalls](const std::vector<std::string>& names) {
               for (const std::string& n : names) cfg.window.pitfalls.*pitfalls.at(n) = true;
           },
           "Switch a pitfall on at start (repeatable): " + pitfall_list)
        ->check(CLI::IsMember(pitfalls));
    add_enum(&app, "--shading", cfg.shading);
    add_enum(&app, "--terms", cfg.terms);
    add_enum(&app, "--specular-model", cfg.specular_model);
    const std::map<std::string, DebugView> debug_views = name_map<DebugView>();
    app.add_option_function<std::string>(
           "--debug-view", [&cfg, debug_views](const std::string& v) { cfg.debug_view = debug_views.at(v); },
           "A false-colour view instead of the shaded picture: " + spoken_list<DebugView>() +
               " (docs/probe-and-overlays.md)")
        ->check(CLI::IsMember(debug_views));
}

}  // namespace lightlab
