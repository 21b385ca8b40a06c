// The shadow map window (the panel's "shadow map" switch): the map as the
// light sees it, near white, far black. Widgets only: the window uploads
// the map as a texture (gpu/texture.hpp) and passes its id.
// See also ui/probe_window.hpp.
#pragma once

namespace lightlab {

// `open`: cleared when its title bar's close button is pressed.
// `texture_id`: the map's GL texture, uploaded bottom row first; 0: no
// light casts shadows (a line says so instead).
void draw_shadow_map_window(bool& open, unsigned texture_id);

}  // namespace lightlab
