// The main window's pitfall split on a scene that cannot show a mistake
// (see window_app_state.hpp): each mistake switched on is measured on the
// scene as drawn (app/pitfall_visibility.hpp: small, a few ms) whenever what
// it measures changes; where it does not show, a notice at the bottom of the
// right half says why and offers a demonstration scene. The user's scene is
// kept meanwhile, and restored by "Back to your scene".
#include "app/window_app_state.hpp"

#include "scene/enum_names.hpp"
#include "ui/pitfall_notice.hpp"
#include "ui/strings.hpp"

#include <cstdio>
#include <filesystem>

namespace lightlab {

namespace {

namespace fs = std::filesystem;

// How the right half is drawn, as text: the measurement's view and its switches.
std::string view_key(const ViewSettings& v) {
    std::string key;
    for (int n : {int(v.shading), int(v.terms), int(v.specular_model), int(v.debug_view), int(v.gamma),
                  int(v.shadows), int(v.normal_maps)})
        key += std::to_string(n) + ",";
    for (const NamedPitfall& p : pitfall_names()) key += v.pitfalls.*p.flag ? '1' : '0';
    return key;
}

}  // namespace

// What the measurement depends on: the scene as drawn (its camera, lights,
// objects, as its file would say them; the folder its paths resolve in;
// the meshes built for it) and the right half's view with its switches.
std::string WindowApp::pitfall_key() const {
    std::string key = view_key(cells_[1].view) + "\n" + drawn_.base_dir + "\n";
    for (const std::string& mesh : assets_.keys()) key += mesh + "\n";
    return key + scene_to_json(drawn_);
}

void WindowApp::check_pitfalls(const FrameLayout& f) {
    if (st_.layout != ViewLayout::PitfallSplit || cells_.size() < 2) {
        pitfalls_.shown.clear();
        pitfalls_.key.clear();
        return;
    }
    if (std::string key = pitfall_key(); key != pitfalls_.key) {
        pitfalls_.shown = measure_pitfalls(renderer_, drawn_, cells_[1].view);
        pitfalls_.key = std::move(key);
    }
    std::vector<PitfallNotice> notices;
    std::vector<std::string_view> hidden;
    std::string line;
    if (pitfalls_.demo_return) {
        notices.push_back({std::string(tr(StringId::BackToScene)) + "###demo_back",
                           std::string(tr(StringId::DemonstrationOf)) + " " +
                               fs::path(pitfalls_.demo_path).filename().string()});
        line = "showing the demonstration " + pitfalls_.demo_path;
    } else {
        for (const PitfallShown& p : pitfalls_.shown) {
            if (p.visible) continue;
            hidden.push_back(p.name);
            notices.push_back({std::string(tr(StringId::ShowDemonstration)) + "###demo_" + std::string(p.name),
                               std::string(tr(StringId::PitfallNotShown)) + " " + pitfall_needs(p.name)});
            line += (line.empty() ? "" : "; ") + std::string(p.name) + " does not show on this scene (" +
                    std::to_string(p.pixels_over) + " pixels differ by more than " + std::to_string(kVisibleLevels) +
                    " levels)";
        }
    }
    const Viewport& right = cells_[1].viewport;  // drawable pixels, y up
    const float x = float(right.x) / f.pixel_scale + 8.0f, width = float(right.width) / f.pixel_scale - 16.0f;
    const float bottom = float(f.drawable.height - right.y) / f.pixel_scale - 8.0f;
    NoticePoint button;
    const int clicked = draw_pitfall_notices(x, bottom, width, notices, &button);
    // For scripts: what, and where to click, once the notice has its place
    // (ImGui sizes a new window in its first frame and places it in the next).
    const std::string said = line + " button at (" + std::to_string(int(button.x)) + ", " + std::to_string(int(button.y)) + ")";
    if (notices.empty()) pitfalls_.notice_frames = 0;
    else if (++pitfalls_.notice_frames >= 3 && said != pitfalls_.said) {
        std::fprintf(stderr, "pitfall-split: %s; %s button at (%d, %d)\n", line.c_str(),
                     pitfalls_.demo_return ? "back" : "demonstration", int(button.x), int(button.y));
        pitfalls_.said = said;
    }
    if (clicked < 0) return;
    if (pitfalls_.demo_return) back_from_demonstration();
    else show_demonstration(hidden[std::size_t(clicked)]);
}

void WindowApp::show_demonstration(std::string_view pitfall) {
    const PitfallDemo demo = pitfall_demo(pitfall);
    PitfallSplitState::DemoReturn back{scene_, st_.scene_path, st_.pitfalls};
    load(demo.scene_path);  // no model files: applied at once, or a one-line error and the scene stays
    if (st_.scene_path != demo.scene_path) return;
    st_.pitfalls = demo.pitfalls;
    pitfalls_.demo_return = std::move(back);
    pitfalls_.demo_path = demo.scene_path;
    pitfalls_.key.clear();
}

void WindowApp::back_from_demonstration() {
    PitfallSplitState::DemoReturn back = std::move(*pitfalls_.demo_return);
    pitfalls_.demo_return.reset();
    try {
        for (const std::string& w : sync_assets(back.scene)) message_error(w);
        scene_ = std::move(back.scene);
        st_.scene_path = back.path;
        st_.pitfalls = back.pitfalls;
        st_.selected_object = st_.selected_light = -1;
        probe_.reset();
        camera_.restart(scene_.camera);
        window_.set_title("LightLab: " + fs::path(back.path).filename().string());
        message_info("back to " + (back.path.empty() ? std::string("the default scene") : back.path));
    } catch (const std::exception& e) {  // GeometryError: the demonstration stays
        message_error(e.what());
    }
    pitfalls_.key.clear();
}

}  // namespace lightlab
