// The progress bar over the scene area while a model loads in the
// background (app/load_queue.hpp): the file's name, how far the whole load
// is, and how many requests wait behind it. Widgets only, no GL.
// See also app/load_progress.hpp, the command line's progress on stderr.
#pragma once

#include "scene/geometry_job.hpp"

#include <cstddef>

namespace lightlab {

// At the top of the scene area: `left`, `top`, `width` in points.
void draw_load_progress(const GeometryJob::Progress& progress, std::size_t queued, float left, float top, float width);

}  // namespace lightlab
