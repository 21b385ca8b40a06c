// The main window's pixel probe (see window_probe.hpp).
#include "app/window_probe.hpp"

#include "gpu/frame_target.hpp"
#include "platform/page_services.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace lightlab {

void WindowProbe::request(float x, float y) {
    pending_ = true;
    report_ = false;
    x_ = x;
    y_ = y;
}

bool WindowProbe::take(const Scene& drawn, AssetCache& assets, const std::vector<ViewCell>& cells, float pixel_scale,
                       int drawable_height) {
    if (!pending_) return false;
    pending_ = false;
    report_ = true;
    const int px = int(x_ * pixel_scale);
    const int py_bottom = drawable_height - 1 - int(y_ * pixel_scale);
    for (int i = 0; i < int(cells.size()); ++i) {
        const Viewport& vp = cells[std::size_t(i)].viewport;
        if (px < vp.x || px >= vp.x + vp.width || py_bottom < vp.y || py_bottom >= vp.y + vp.height) continue;
        const int x = px - vp.x, y_top = vp.y + vp.height - 1 - py_bottom;
        state_.result = probe_pixel(drawn, assets.geometry(), cells[std::size_t(i)].view, vp.width, vp.height, x, y_top,
                              &assets.textures());
        state_.background = !state_.result;
        state_.gpu_pixel.reset();
        state_.in_page_status = false;
        state_.cell = i;
        state_.read_pending = state_.result.has_value();
        return true;
    }
    return false;
}

void WindowProbe::read_gpu_pixel(int cell, const Viewport& viewport) {
    if (!state_.read_pending || cell != state_.cell) return;
    state_.gpu_pixel = read_back_buffer_pixel(viewport, state_.result->x, state_.result->y);
    state_.read_pending = false;
}

void WindowProbe::report() {
    if (state_.result && state_.gpu_pixel && !state_.in_page_status) {
        // The page's status carries the probe's numbers (a browser has no stderr to read).
        state_.in_page_status = true;
        const ProbeResult& r = *state_.result;
        const auto v3 = [](const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
        nlohmann::json lights = nlohmann::json::array();
        for (const ProbeLight& l : r.at_point.lights)
            lights.push_back({{"light", l.index}, {"di", l.terms.di}, {"si", l.terms.si},
                              {"diffuse", v3(l.terms.diffuse)}, {"specular", v3(l.terms.specular)}});
        page_status_probe(nlohmann::json{{"view", state_.cell}, {"x", r.x}, {"y", r.y}, {"object", r.object},
                                         {"triangle", r.triangle}, {"ambient", v3(r.at_point.ambient)},
                                         {"lights", lights}, {"lit", v3(r.at_point.lit)}, {"cpu", r.color8},
                                         {"gpu", *state_.gpu_pixel}}
                              .dump());
    }
    if (report_ && state_.result && state_.gpu_pixel) {
        const ProbeResult& r = *state_.result;
        std::fprintf(stderr, "probe: view %d pixel (%d, %d) object %zu triangle %d: CPU (%d, %d, %d) GPU (%d, %d, %d)\n",
                     state_.cell, r.x, r.y, r.object, r.triangle, r.color8[0], r.color8[1], r.color8[2], (*state_.gpu_pixel)[0],
                     (*state_.gpu_pixel)[1], (*state_.gpu_pixel)[2]);
    } else if (report_ && state_.background) {
        std::fprintf(stderr, "probe: view %d: background\n", state_.cell);
    }
    report_ = false;
}

}  // namespace lightlab
