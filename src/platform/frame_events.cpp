// One frame's events (see frame_events.hpp).
#include "platform/frame_events.hpp"

#include <algorithm>

namespace lightlab {

void FrameEvents::begin_frame() {
    batch_ = std::move(deferred_);
    deferred_.clear();
    pressed_now_.clear();
    next_ = 0;
}

bool FrameEvents::next(SDL_Event& e) {
    for (;;) {
        const bool replayed = next_ < batch_.size();
        if (replayed) e = batch_[next_++];
        else if (!SDL_PollEvent(&e)) return false;
        if (e.type == SDL_KEYDOWN) pressed_now_.push_back(e.key.keysym.scancode);
        if (!replayed && e.type == SDL_KEYUP &&
            std::find(pressed_now_.begin(), pressed_now_.end(), e.key.keysym.scancode) != pressed_now_.end()) {
            deferred_.push_back(e);  // pressed this frame: released next frame
            continue;
        }
        return true;
    }
}

}  // namespace lightlab
