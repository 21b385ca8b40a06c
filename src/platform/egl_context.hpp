// A headless OpenGL 3.3 core context through EGL, no display needed (Mesa's
// surfaceless platform; llvmpipe on machines without a GPU). Used by the
// render, grid and bench commands and by the GL tests.
// See also src/platform/sdl_window.hpp, the windowed twin.
#pragma once

#include <stdexcept>
#include <string>

namespace lightlab {

struct ContextError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class HeadlessContext {
public:
    HeadlessContext();  // creates and makes current; throws ContextError
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

private:
    void* display_ = nullptr;
    void* context_ = nullptr;
};

// Route GL errors (KHR_debug, where the context has it) to stderr; when
// `fatal` is true, the first error throws from the next check_gl_errors().
void install_gl_debug_output(bool fatal);
// Throws std::runtime_error if a debug message of type error arrived since
// the last call (only with install_gl_debug_output(true)).
void check_gl_errors();

}  // namespace lightlab
