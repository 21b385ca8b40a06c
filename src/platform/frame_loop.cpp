// The desktop's frame loop (see frame_loop.hpp; the page's is frame_loop_web.cpp).
#include "platform/frame_loop.hpp"

namespace lightlab {

int run_frame_loop(std::function<bool()> frame, std::function<int()> finish) {
    while (frame()) {
    }
    return finish();
}

}  // namespace lightlab
