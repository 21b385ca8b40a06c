// The default framebuffer as the commands use it, so that src/app/ issues
// no GL call: the window's frame cleared (the gaps between views, the
// panel's strip), drawing set back to the whole frame, a pixel of the back
// buffer read for the probe; the headless commands' return to the default
// framebuffer after an offscreen target and their wait for the GPU.
// See also gpu/screen_capture.hpp (the whole back buffer, for screenshots),
// gpu/pixel_readback.hpp and gpu/framebuffer.hpp (offscreen targets).
#pragma once

#include "gpu/renderer.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>

namespace lightlab {

// The whole frame of `width` x `height` pixels: colour and depth cleared,
// the viewport set to all of it, no scissor.
void clear_frame(int width, int height, const glm::vec3& colour);
// Only the colour of `rect` (GL pixels, y from the bottom).
void clear_rect(const Viewport& rect, const glm::vec3& colour);
// Drawing over the whole frame again (the UI, after the views' viewports).
void use_whole_frame(int width, int height);
// Pixel (x, y) of `viewport` in the window's back buffer (y from the
// viewport's top, as probe_pixel() counts); empty outside the viewport.
std::optional<std::array<std::uint8_t, 3>> read_back_buffer_pixel(const Viewport& viewport, int x, int y);

// Draw into the default framebuffer again (after an offscreen Framebuffer).
void bind_default_framebuffer();
// Wait until the GPU has finished everything submitted (the bench's frames).
void finish_gpu();

}  // namespace lightlab
