// The interactive window's options, at the top level of `lightlab`
// (app/cli.cpp), and the same options for the browser build, whose page's
// query parameters become them (web/web_main.cpp, docs/web.md): one list,
// one validation, one set of messages.
#pragma once

#include "app/cli.hpp"
#include "scene/enum_names.hpp"

#include <CLI/CLI.hpp>

#include <map>
#include <optional>
#include <string>

namespace lightlab {

// --window-size (into `window_size_text`, parsed after), --frames,
// --screenshot, --view, --frame-time, --language, --grid, --no-panel,
// --timing, --no-vsync, --pitfall, --shading, --terms, --specular-model,
// --debug-view.
void add_window_options(CLI::App& app, RunConfig& cfg, std::string& window_size_text);

// An option that overrides the scene's value of E, spelled as in the scene
// file (scene/enum_names.hpp).
template <typename E>
inline CLI::Option* add_enum(CLI::App* app, const char* name, std::optional<E>& target) {
    const std::map<std::string, E> values = name_map<E>();
    return app->add_option_function<std::string>(
                  name, [&target, values](const std::string& v) { target = values.at(v); },
                  "Override the scene: " + spoken_list<E>())
        ->check(CLI::IsMember(values));
}

}  // namespace lightlab
