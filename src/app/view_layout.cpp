// The views' layout (see view_layout.hpp).
#include "app/view_layout.hpp"

#include "ui/strings.hpp"

#include <algorithm>

namespace lightlab {

namespace {

std::string pitfall_list(const Pitfalls& p) {
    std::string s;
    auto add = [&](bool on, const char* name) {
        if (on) s += (s.empty() ? "" : ", ") + std::string(name);
    };
    add(p.normal_with_world, tr(StringId::PitfallShortNormalWithWorld));  // in the label's language, as the rest of it
    add(p.normal_w1, tr(StringId::PitfallShortNormalW1));
    add(p.no_renormalize, tr(StringId::PitfallShortNoRenormalize));
    add(p.specular_without_gate, tr(StringId::PitfallShortSpecularWithoutGate));
    return s.empty() ? tr(StringId::PitfallNoneOn) : s;
}

// Cell (column c of `cols`, row r of `rows` counted from the top); what
// does not divide evenly is left at the right and the bottom.
Viewport cell(const Viewport& area, int gap, int c, int r, int cols, int rows) {
    const int w = std::max(1, (area.width - (cols - 1) * gap) / cols);
    const int h = std::max(1, (area.height - (rows - 1) * gap) / rows);
    return Viewport{area.x + c * (w + gap), area.y + area.height - (r + 1) * h - r * gap, w, h};
}

}  // namespace

const char* grid_row_label(ShadingMode m) {
    switch (m) {
        case ShadingMode::Flat: return "Flat";
        case ShadingMode::Gouraud: return "Gouraud";
        case ShadingMode::Phong: return "Phong";
    }
    return "?";
}

const char* grid_column_label(TermSet t) {
    switch (t) {
        case TermSet::A: return "Ambient";
        case TermSet::AD: return "Ambient + Diffuse";
        case TermSet::ADS: return "Ambient + Diffuse + Specular";
    }
    return "?";
}

std::vector<ViewCell> layout_views(ViewLayout layout, const Viewport& area, const ViewSettings& base, int gap) {
    std::vector<ViewCell> cells;
    switch (layout) {
        case ViewLayout::Single:
            cells.push_back({area, base, ""});
            break;
        case ViewLayout::Grid:
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) {
                    ViewSettings v = base;
                    v.shading = kGridRows[std::size_t(r)];
                    v.terms = kGridColumns[std::size_t(c)];
                    cells.push_back({cell(area, gap, c, r, 3, 3), v,
                                     std::string(grid_row_label(v.shading)) + " / " + to_string(v.terms)});
                }
            break;
        case ViewLayout::Row:
            for (int c = 0; c < 3; ++c) {
                ViewSettings v = base;
                v.shading = kGridRows[std::size_t(c)];
                cells.push_back({cell(area, gap, c, 0, 3, 1), v,
                                 std::string(grid_row_label(v.shading)) + " (" + to_string(base.terms) + ")"});
            }
            break;
        case ViewLayout::PitfallSplit: {
            ViewSettings right = base;
            right.pitfalls = Pitfalls{};
            cells.push_back({cell(area, gap, 0, 0, 2, 1), right, tr(StringId::ViewCorrect)});
            cells.push_back({cell(area, gap, 1, 0, 2, 1), base,
                             std::string(tr(StringId::ViewWithPitfalls)) + " " + pitfall_list(base.pitfalls)});
            break;
        }
    }
    return cells;
}

ViewLayout layout_from_name(const std::string& name) { return from_name<ViewLayout>(name).value_or(ViewLayout::Single); }

}  // namespace lightlab
