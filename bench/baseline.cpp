// The floor for LightLab's renderer: the smallest GL program that draws the
// same geometry with the same Phong shader and one point light, nothing
// else. Its own main, EGL surfaceless, geometry uploaded once, uniforms set
// once per object, no scene structs at draw time, one framebuffer.
// `make bench` (bench/run.sh) runs it beside `lightlab bench` on the same
// scenes and prints the ratios; see docs/performance.md.
//
//   lightlab_baseline --scene FILE [--size WxH] [--frames N] [--out FILE.png]
//
// Prints one JSON object: frames, median_ms, p95_ms, fps, first_frame_ms
// (main() to the first frame finished), triangles, peak_rss_kb. The shader is
// the sheet's equations for one point light (shaders/lighting.glsl without
// the switches), so its image equals `lightlab render --msaa 0` of a
// one-light scene.
#include "platform/process_time.hpp"
#include "scene/geometry.hpp"
#include "scene/image.hpp"
#include "scene/percentile.hpp"
#include "scene/scene_file.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace lightlab;
using Clock = std::chrono::steady_clock;

namespace {

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 vs_in_pos;
layout(location = 1) in vec3 vs_in_norm;
layout(location = 2) in vec2 vs_in_tex;
uniform mat4 MVP, world, worldIT;
out vec3 vs_out_pos, vs_out_norm;
out vec2 vs_out_tex;
void main() {
    gl_Position = MVP * vec4(vs_in_pos, 1.0);
    vs_out_pos = (world * vec4(vs_in_pos, 1.0)).xyz;
    vs_out_norm = (worldIT * vec4(vs_in_norm, 0.0)).xyz;
    vs_out_tex = vs_in_tex;
}
)";

const char* kFragment = R"(#version 330 core
in vec3 vs_out_pos, vs_out_norm;
in vec2 vs_out_tex;
uniform vec3 eye_world, ambient_light, light_position, light_diffuse, light_specular, light_attenuation;
uniform vec3 material_ambient, material_diffuse, material_specular;
uniform float material_shininess;
uniform sampler2D texImage;
out vec4 fs_out_col;
void main() {
    vec3 n = normalize(vs_out_norm);
    vec3 to_eye = normalize(eye_world - vs_out_pos);
    vec3 d = light_position - vs_out_pos;
    float distance = length(d);
    vec3 to_light = d / distance;
    vec3 k = light_attenuation;
    float attenuation = 1.0 / (k.x + k.y * distance + k.z * distance * distance);
    float di = clamp(dot(to_light, n), 0.0, 1.0);
    vec3 color = ambient_light * material_ambient + light_diffuse * material_diffuse * di * attenuation;
    if (di > 0.0) {
        vec3 r = reflect(-to_light, n);
        float si = pow(clamp(dot(to_eye, r), 0.0, 1.0), material_shininess);
        color += light_specular * material_specular * si * attenuation;
    }
    fs_out_col = vec4(color, 1.0) * texture(texImage, vs_out_tex);
    fs_out_col.a = 1.0;
}
)";

[[noreturn]] void die(const std::string& what) {
    std::fprintf(stderr, "lightlab_baseline: %s\n", what.c_str());
    std::exit(2);
}

GLuint compile(GLenum stage, const char* src) {
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        die(std::string("shader: ") + log);
    }
    return s;
}

void make_context() {
    EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, nullptr, nullptr)) die("EGL: no surfaceless display");
    eglBindAPI(EGL_OPENGL_API);
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
        die("EGL: cannot create an OpenGL 3.3 core context");
}

struct DrawPart {
    GLuint vao = 0, texture = 0;
    GLsizei index_count = 0;
    Material material;
    glm::mat4 mvp, world, world_it;
};

GLuint upload_texture(const std::string& path) {
    Image img;
    if (path.empty()) {
        img = Image(1, 1, 4);
        std::fill(img.pixels.begin(), img.pixels.end(), 255);
    } else {
        img = load_image(path);
    }
    const int row = img.width * img.channels;
    std::vector<std::uint8_t> flipped(img.pixels.size());  // GL's row 0 is the bottom
    for (int y = 0; y < img.height; ++y)
        std::memcpy(&flipped[std::size_t(y) * row], &img.pixels[std::size_t(img.height - 1 - y) * row], row);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, img.channels == 4 ? GL_RGBA8 : GL_RGB8, img.width, img.height, 0,
                 img.channels == 4 ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

}  // namespace

int main(int argc, char** argv) {
    const Clock::time_point t_main = Clock::now();
    std::string scene_path, out_path;
    int width = 1280, height = 720, frames = 100;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string a = argv[i], v = argv[i + 1];
        if (a == "--scene") scene_path = v;
        else if (a == "--out") out_path = v;
        else if (a == "--frames") frames = std::max(1, std::atoi(v.c_str()));
        else if (a == "--size") {
            if (std::sscanf(v.c_str(), "%dx%d", &width, &height) != 2 || width < 1 || height < 1)
                die("--size: expected WxH, got \"" + v + "\"");
        } else die("unknown option " + a);
    }
    if (scene_path.empty()) die("--scene FILE is required");

    // --- Scene on the CPU: geometry and the first light ---
    Scene scene;
    std::vector<ObjectGeometry> geometry;
    try {
        scene = load_scene_file(scene_path).scene;
        for (const Object& o : scene.objects) geometry.push_back(build_geometry(scene, o));
    } catch (const std::exception& e) {
        die(e.what());
    }
    Light light;
    if (!scene.lights.empty()) light = scene.lights.front();

    // --- GL: context, program, buffers, target ---
    make_context();
    GLuint prog = glCreateProgram();
    glAttachShader(prog, compile(GL_VERTEX_SHADER, kVertex));
    glAttachShader(prog, compile(GL_FRAGMENT_SHADER, kFragment));
    glLinkProgram(prog);
    glUseProgram(prog);
    auto loc = [prog](const char* n) { return glGetUniformLocation(prog, n); };
    const GLint u_mvp = loc("MVP"), u_world = loc("world"), u_world_it = loc("worldIT");
    const GLint u_ka = loc("material_ambient"), u_kd = loc("material_diffuse"), u_ks = loc("material_specular"),
                u_ns = loc("material_shininess");
    glUniform3fv(loc("eye_world"), 1, &scene.camera.eye[0]);
    glUniform3fv(loc("ambient_light"), 1, &scene.ambient[0]);
    glUniform3fv(loc("light_position"), 1, &light.position[0]);
    glUniform3fv(loc("light_diffuse"), 1, &light.diffuse[0]);
    glUniform3fv(loc("light_specular"), 1, &light.specular[0]);
    glUniform3fv(loc("light_attenuation"), 1, &light.attenuation[0]);
    glUniform1i(loc("texImage"), 0);

    const glm::mat4 view_proj = scene.camera.projection(float(width) / float(height)) * scene.camera.view();
    std::vector<DrawPart> parts;
    std::size_t triangles = 0;
    for (std::size_t i = 0; i < geometry.size(); ++i) {
        const glm::mat4 world = scene.objects[i].transform.world();
        for (const Part& p : geometry[i].parts) {
            DrawPart d;
            d.material = p.material;
            d.world = world;
            d.world_it = normal_matrix(world);
            d.mvp = view_proj * world;
            d.index_count = GLsizei(p.mesh.indices.size());
            triangles += p.mesh.indices.size() / 3;
            GLuint buffers[2];
            glGenVertexArrays(1, &d.vao);
            glGenBuffers(2, buffers);
            glBindVertexArray(d.vao);
            glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(p.mesh.vertices.size() * sizeof(Vertex)), p.mesh.vertices.data(),
                         GL_STATIC_DRAW);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(p.mesh.indices.size() * 4), p.mesh.indices.data(),
                         GL_STATIC_DRAW);
            for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void*)offsetof(Vertex, position));
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void*)offsetof(Vertex, normal));
            glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), (void*)offsetof(Vertex, uv));
            try {
                d.texture = upload_texture(p.texture);
            } catch (const std::exception& e) {
                die(e.what());
            }
            parts.push_back(d);
        }
    }
    GLuint fbo = 0, rb[2];
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(2, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);

    // --- Frames ---
    const int warmup = frames > 1 ? 5 : 0;
    std::vector<double> ms;
    double first_frame_ms = 0.0;
    double cpu_before = 0.0;  // the process's CPU time, all threads, when the timed frames start
    for (int f = 0; f < warmup + frames; ++f) {
        if (f == warmup) cpu_before = process_cpu_ms();
        const Clock::time_point start = Clock::now();
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (const DrawPart& d : parts) {
            glUniformMatrix4fv(u_mvp, 1, GL_FALSE, &d.mvp[0][0]);
            glUniformMatrix4fv(u_world, 1, GL_FALSE, &d.world[0][0]);
            glUniformMatrix4fv(u_world_it, 1, GL_FALSE, &d.world_it[0][0]);
            glUniform3fv(u_ka, 1, &d.material.ambient[0]);
            glUniform3fv(u_kd, 1, &d.material.diffuse[0]);
            glUniform3fv(u_ks, 1, &d.material.specular[0]);
            glUniform1f(u_ns, d.material.shininess);
            glBindTexture(GL_TEXTURE_2D, d.texture);
            glBindVertexArray(d.vao);
            glDrawElements(GL_TRIANGLES, d.index_count, GL_UNSIGNED_INT, nullptr);
        }
        glFinish();
        const Clock::time_point end = Clock::now();
        if (f == 0) first_frame_ms = std::chrono::duration<double, std::milli>(end - t_main).count();
        if (f >= warmup) ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }

    if (!out_path.empty()) {  // for checking that it draws what LightLab draws
        Image img(width, height, 3);
        std::vector<std::uint8_t> rows(img.pixels.size());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
        for (int y = 0; y < height; ++y)
            std::memcpy(img.at(0, y), &rows[std::size_t(height - 1 - y) * width * 3], std::size_t(width) * 3);
        write_png(img, out_path);
    }

    const double process_cpu = (process_cpu_ms() - cpu_before) / double(frames);
    const double median = percentile(ms, 50), p95 = percentile(ms, 95);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("{\"frames\":%d,\"median_ms\":%.4f,\"p95_ms\":%.4f,\"fps\":%.3f,\"process_cpu_ms\":%.4f,"
                "\"first_frame_ms\":%.3f,\"triangles\":%zu,\"peak_rss_kb\":%ld}\n",
                frames, median, p95, 1000.0 / median, process_cpu, first_frame_ms, triangles, usage.ru_maxrss);
    return 0;
}
