// Headless EGL context (surfaceless Mesa platform) and GL debug output.
#include "platform/egl_context.hpp"

#include "platform/driver_pin.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <mutex>
#include <string>

namespace lightlab {

namespace {

std::string egl_error_name(EGLint e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04x", e);
    return buf;
}

}  // namespace

HeadlessContext::HeadlessContext() {
    EGLDisplay dpy = EGL_NO_DISPLAY;
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
        dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        // Drivers without the Mesa extension (NVIDIA): the first EGL device.
        EGLDeviceEXT devices[4];
        EGLint n = 0;
        if (eglQueryDevicesEXT(4, devices, &n) && n > 0)
            dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
    }
    if (dpy == EGL_NO_DISPLAY) throw ContextError("EGL: no surfaceless or device display available");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor))
        throw ContextError("EGL: eglInitialize failed (" + egl_error_name(eglGetError()) + ")");
    display_ = dpy;
#ifdef LIGHTLAB_LEAK_CHECKED
    pin_gl_driver();  // so that the destructor can terminate the display (driver_pin.hpp)
#endif
    if (!eglBindAPI(EGL_OPENGL_API)) throw ContextError("EGL: no desktop OpenGL API");

    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    bool have_config = eglChooseConfig(dpy, config_attribs, &config, 1, &count) && count > 0;
    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, have_config ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attribs);
    if (ctx == EGL_NO_CONTEXT)
        throw ContextError("EGL: cannot create an OpenGL 3.3 core context (" + egl_error_name(eglGetError()) + ")");
    context_ = ctx;
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
        throw ContextError("EGL: eglMakeCurrent failed (" + egl_error_name(eglGetError()) + ")");
}

HeadlessContext::~HeadlessContext() {
    if (display_) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_) eglDestroyContext(display_, context_);
        // Joins the driver's worker threads (sanitizer builds too: the
        // driver is pinned there, see driver_pin.hpp).
        eglTerminate(display_);
        eglReleaseThread();
    }
}

std::string HeadlessContext::renderer() const {
    const GLubyte* r = glGetString(GL_RENDERER);
    return r ? reinterpret_cast<const char*>(r) : "unknown";
}

namespace {
std::mutex g_error_mutex;
std::string g_first_error;
bool g_fatal = false;

void GLAPIENTRY on_gl_debug(GLenum source, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message,
                            const void*) {
    // Compile errors arrive as ShaderError with file:line; not a GL misuse.
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
    if (type != GL_DEBUG_TYPE_ERROR && severity != GL_DEBUG_SEVERITY_HIGH) return;
    std::fprintf(stderr, "GL error: %s\n", message);
    std::lock_guard<std::mutex> lock(g_error_mutex);
    if (g_fatal && g_first_error.empty()) g_first_error = message;
}
}  // namespace

void install_gl_debug_output(bool fatal) {
    g_fatal = fatal;
    if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // the message arrives inside the failing call
    glDebugMessageCallback(on_gl_debug, nullptr);
}

void check_gl_errors() {
    std::lock_guard<std::mutex> lock(g_error_mutex);
    if (!g_first_error.empty()) {
        std::string e = std::move(g_first_error);
        g_first_error.clear();
        throw std::runtime_error("GL error: " + e);
    }
}

}  // namespace lightlab
