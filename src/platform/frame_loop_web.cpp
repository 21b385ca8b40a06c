// The page's frame loop (see frame_loop.hpp): the browser's animation
// frames; the last one says in the page's status that the program stopped.
#include "platform/frame_loop.hpp"

#include "platform/page_services.hpp"

#include <emscripten.h>

#include <utility>

namespace lightlab {

namespace {

struct PageLoop {
    std::function<bool()> frame;
    std::function<int()> finish;
};

void page_frame(void* arg) {
    auto* loop = static_cast<PageLoop*>(arg);
    if (loop->frame()) return;
    emscripten_cancel_main_loop();
    page_status_stopped(loop->finish());
    delete loop;
}

}  // namespace

int run_frame_loop(std::function<bool()> frame, std::function<int()> finish) {
    auto* loop = new PageLoop{std::move(frame), std::move(finish)};  // lives as long as the page's frames
    // 0 fps: the browser's own frame rate (requestAnimationFrame); no
    // simulated infinite loop, so this returns and main() ends (the runtime
    // stays, -sEXIT_RUNTIME=0).
    emscripten_set_main_loop_arg(page_frame, loop, 0, false);
    return 0;
}

}  // namespace lightlab
