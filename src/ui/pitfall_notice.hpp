// The pitfall split's notice (app/pitfall_visibility.hpp): under the
// right-hand label, for each mistake the scene cannot show, a button that
// opens its demonstration and the sentence that says what it needs; while a
// demonstration is shown, one button back to the user's scene.
#pragma once

#include <string>
#include <vector>

namespace lightlab {

struct PitfallNotice {
    std::string button;    // "Show a demonstration"
    std::string sentence;  // "This scene does not show it: normals by world differ only under a non-uniform scale"
};

// A small undecorated window whose bottom-left corner is (x, bottom),
// `width` wide (window points), as tall as its lines. Returns the index of
// the clicked button, or -1; `first_button` gets the first button's centre
// (scripts click it: the window prints it).
struct NoticePoint {
    float x = 0, y = 0;
};
int draw_pitfall_notices(float x, float bottom, float width, const std::vector<PitfallNotice>& notices,
                         NoticePoint* first_button = nullptr);

}  // namespace lightlab
