// Keeps the GL driver's shared objects mapped until the process ends, so the
// contexts can be torn down completely in sanitizer builds too.
//
// Why: LeakSanitizer runs at exit and stops every live thread to scan its
// stack; sanitizer builds tear the contexts down first so that llvmpipe's
// worker threads are joined, not scanned mid-work (the tracer's own crash at
// exit is the runtime's TLS interceptor: Makefile, test-asan). Destroying the context and terminating the display also
// unloads the driver, and its allocations kept
// until exit would then be reported at addresses of no library, which
// tests/lsan.supp cannot name. Pinned, they stay attributed to Mesa.
#pragma once

namespace lightlab {

// Marks every loaded GL driver object (Mesa's *_dri.so, libgallium and
// libLLVM) RTLD_NODELETE; returns how many it pinned. Call it after the
// driver is loaded (after eglInitialize or SDL_GL_CreateContext). Cheap,
// safe to call more than once; used in LIGHTLAB_LEAK_CHECKED builds.
int pin_gl_driver();

}  // namespace lightlab
