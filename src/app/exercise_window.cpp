// The exercise window (see exercise_window.hpp).
#include "app/exercise_window.hpp"

#include "exercise/judge.hpp"
#include "gpu/frame_target.hpp"
#include "gpu/imgui_gl.hpp"
#include "gpu/screen_capture.hpp"
#include "gpu/student_program.hpp"
#include "gpu/texture.hpp"
#include "platform/sdl_window.hpp"
#include "scene/geometry.hpp"
#include "ui/probe.hpp"
#include "ui/strings.hpp"
#include "ui/ui_font.hpp"

#include <SDL.h>
#include <backends/imgui_impl_sdl.h>
#include <fcntl.h>
#include <imgui.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

extern char** environ;

namespace lightlab {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// `lightlab check DIR --json` as a child process, read without blocking: the
// window goes on drawing while it runs, whatever the shaders do.
class BackgroundCheck {
public:
    ~BackgroundCheck() { stop(); }

    void start(const ExerciseConfig& cfg) {
        stop();
        int fds[2];
        if (::pipe(fds) != 0) return;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        posix_spawn_file_actions_addclose(&actions, fds[1]);
        std::vector<std::string> args{"lightlab", "check", cfg.dir, "--json", "--timeout", "5"};
        if (!cfg.exercise_path.empty()) args.insert(args.end(), {"--exercise", cfg.exercise_path});
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        const int rc = posix_spawn(&pid_, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(fds[1]);
        if (rc != 0) {
            ::close(fds[0]);
            pid_ = -1;
            return;
        }
        fd_ = fds[0];
        ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
        output_.clear();
    }

    bool running() const { return pid_ > 0; }

    // The report once the child has finished (null when it printed none).
    std::optional<json> poll() {
        if (pid_ <= 0) return std::nullopt;
        char buf[65536];
        for (;;) {
            ssize_t n = ::read(fd_, buf, sizeof buf);
            if (n > 0) {
                output_.append(buf, std::size_t(n));
                continue;
            }
            if (n < 0 && (errno == EAGAIN || errno == EINTR)) return std::nullopt;
            break;  // end of file: the child is done
        }
        ::close(fd_);
        fd_ = -1;
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        json report = json::parse(output_, nullptr, false);
        return report.is_discarded() ? json() : report;
    }

private:
    void stop() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
        pid_ = -1;
    }
    pid_t pid_ = -1;
    int fd_ = -1;
    std::string output_;
};

// The two files' modification times and sizes: a save changes them.
std::string file_stamp(const ExerciseConfig& cfg, const Exercise& exercise) {
    std::string stamp;
    for (const std::string& f : {exercise.vertex_file, exercise.fragment_file}) {
        std::error_code ec;
        const fs::path p = fs::path(cfg.dir) / f;
        const auto time = fs::last_write_time(p, ec);
        stamp += std::to_string(ec ? 0 : time.time_since_epoch().count()) + ":" +
                 std::to_string(fs::file_size(p, ec)) + ";";
    }
    return stamp;
}

// An image shown pixel for pixel (nearest), for the views' square pixels.
std::unique_ptr<Texture> upload_nearest(const Image& image) {
    auto texture = std::make_unique<Texture>(image);
    texture->filter_nearest();
    return texture;
}

ImTextureID imgui_texture(const Texture& t) { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t.id())); }

// Orbit the camera's eye about its target (radians), keeping it off the poles.
void orbit(Camera& camera, float yaw, float pitch) {
    glm::vec3 d = camera.eye - camera.target;
    const float r = glm::length(d);
    float azimuth = std::atan2(d.x, d.z) - yaw;
    float elevation = std::clamp(std::asin(std::clamp(d.y / r, -1.0f, 1.0f)) + pitch, -1.5f, 1.5f);
    camera.eye = camera.target + r * glm::vec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                               std::cos(elevation) * std::cos(azimuth));
}

std::string rgb_text(const std::uint8_t* p) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "(%d, %d, %d)", p[0], p[1], p[2]);
    return buf;
}

std::string vec_text(const glm::vec3& v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
    return buf;
}

}  // namespace

int run_exercise_window(const ExerciseConfig& cfg) {
    std::optional<Exercise> loaded = load_exercise(cfg);
    if (!loaded) return 2;
    const Exercise& exercise = *loaded;
    if (std::optional<std::string> missing = missing_student_file(cfg, exercise)) {
        std::fprintf(stderr, "%s\n", missing->c_str());
        return 2;
    }
    const Language language = cfg.language;
    set_language(language);
    const int W = exercise.width, H = exercise.height;

    SdlWindow window("LightLab exercise: " + cfg.dir, cfg.window_width, cfg.window_height);
    window.set_vsync(true);

    // --- ImGui, as the main window sets it up ---
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    const float pixel_scale = float(window.drawable_size().width) / float(std::max(1, window.window_size().width));
    if (load_ui_font(15.0f * std::max(1.0f, pixel_scale))) io.FontGlobalScale = 1.0f / std::max(1.0f, pixel_scale);
    ImGui_ImplSDL2_InitForOpenGL(window.handle(), window.gl_context());
    imgui_gl_init();

    // --- State: the scene shown, its camera and light, the program, the checklist ---
    std::size_t scene_index = 0;
    for (std::size_t i = 0; i < exercise.scenes.size(); ++i)
        if (exercise.scenes[i].name == "textured_plane") scene_index = i;  // the sheet's scene first
    ExerciseScene shown = exercise.scenes[scene_index];
    std::vector<std::vector<ObjectGeometry>> geometry(exercise.scenes.size());
    TextureCache textures;
    std::optional<StudentProgram> program;  // the last good one
    std::vector<ShaderMessage> shader_log;
    std::string status;
    BackgroundCheck check;
    json report;  // the last check's
    std::string stamp = file_stamp(cfg, exercise);
    check.start(cfg);
    bool views_dirty = true, reported_once = false;
    std::unique_ptr<Texture> student_tex, reference_tex, difference_tex;
    Image student_image;
    ReferenceImage reference;
    std::optional<std::array<int, 2>> marker;  // the selected step's pixel
    std::optional<ProbeResult> probe;
    std::string selected_step;
    bool announce_marker = false;
    auto last_poll = std::chrono::steady_clock::now();

    auto select_scene = [&](std::size_t i) {
        scene_index = i;
        shown = exercise.scenes[i];
        views_dirty = true;
    };
    auto refresh_views = [&] {
        if (geometry[scene_index].empty())
            for (const Object& o : shown.scene.objects) geometry[scene_index].push_back(build_geometry(shown.scene, o));
        reference = render_exercise_reference(shown, geometry[scene_index], {}, W, H, textures);
        const Image ref_image = reference.to_image();
        if (program) {
            student_image = program->render(shown, W, H);
        } else {
            student_image = Image(W, H, 3);  // nothing built yet: black
        }
        student_tex = upload_nearest(student_image);
        reference_tex = upload_nearest(ref_image);
        difference_tex = upload_nearest(difference_heat_map(student_image, ref_image, judged_pixels(reference)));
        probe.reset();
        if (marker) {
            const int x = (*marker)[0], y = (*marker)[1];
            probe = probe_pixel(shown.scene, geometry[scene_index], ViewSettings::from_scene(shown.scene), W, H, x, y,
                                &textures);
            if (announce_marker)  // once per click, for scripts
                std::fprintf(stderr, "exercise: %s differs most at pixel (%d, %d): student %s, reference %s\n",
                             selected_step.c_str(), x, y, rgb_text(student_image.at(x, y)).c_str(),
                             rgb_text(ref_image.at(x, y)).c_str());
            announce_marker = false;
        }
        views_dirty = false;
    };
    auto read_report = [&](const json& r) {
        json before = report;
        report = r;
        reported_once = true;
        if (!r.is_object() || !r.contains("steps")) {
            status = "the check gave no report";
            std::fprintf(stderr, "exercise: %s\n", status.c_str());
            return;
        }
        int passed = 0;
        for (std::size_t i = 0; i < r["steps"].size(); ++i) {
            const json& s = r["steps"][i];
            passed += s["passed"].get<bool>();
            const bool was = before.is_object() && i < before["steps"].size() && before["steps"][i]["passed"].get<bool>();
            if (before.is_object() && was != s["passed"].get<bool>())
                std::fprintf(stderr, "exercise: %s %s\n", s["id"].get<std::string>().c_str(),
                             s["passed"].get<bool>() ? "now passes" : "now fails");
        }
        std::fprintf(stderr, "exercise: %d of %zu steps pass\n", passed, r["steps"].size());
        shader_log.clear();
        for (const json& m : r["compile"]["log"])
            shader_log.push_back({m["file"], m["line"].is_number() ? m["line"].get<int>() : 0, m["message"]});
        if (!r["compile"]["ok"].get<bool>()) {
            for (const ShaderMessage& m : shader_log)
                std::fprintf(stderr, "exercise: shader error: %s%s: %s\n", m.file.c_str(),
                             m.line ? (":" + std::to_string(m.line)).c_str() : "", m.message.c_str());
            status = "the shaders did not build: the last good program stays";
            return;
        }
        if (!r.value("finished", true)) {
            status = r["steps"][0]["message"].get<std::string>() + ": the last good program stays";
            std::fprintf(stderr, "exercise: %s\n", status.c_str());
            return;
        }
        // The check drew every scene with these files and finished: safe to build here.
        StudentProgram fresh(cfg.dir, exercise.vertex_file, exercise.fragment_file);
        if (fresh.ok()) {
            program.emplace(std::move(fresh));
            status = "shaders reloaded";
            std::fprintf(stderr, "exercise: shaders reloaded\n");
            views_dirty = true;
        }
    };

    auto take_report = [&](const json& r) {
        try {
            read_report(r);
        } catch (const json::exception& e) {  // not the check's JSON: said, and nothing else changes
            report = json();
            status = std::string("the check's report could not be read (") + e.what() + ")";
            std::fprintf(stderr, "exercise: %s\n", status.c_str());
        }
    };

    bool quit = false, screenshot_now = false;
    int frames_after_report = 0, screenshots = 0;
    bool dragging = false;
    while (!quit) {
        // --- Events ---
        SDL_Event e;
        bool any = SDL_WaitEventTimeout(&e, 50) != 0;
        while (any) {
            ImGui_ImplSDL2_ProcessEvent(&e);
            if (e.type == SDL_QUIT) quit = true;
            if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE) quit = true;
            if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_F12) screenshot_now = true;
            if (!io.WantCaptureMouse || dragging) {
                if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT) dragging = true;
                if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT) dragging = false;
                if (e.type == SDL_MOUSEMOTION && dragging) {
                    orbit(shown.scene.camera, e.motion.xrel * 0.01f, e.motion.yrel * 0.01f);
                    views_dirty = true;
                }
                if (e.type == SDL_MOUSEWHEEL) {
                    Camera& c = shown.scene.camera;
                    c.eye = c.target + (c.eye - c.target) * (e.wheel.y > 0 ? 0.9f : 1.0f / 0.9f);
                    views_dirty = true;
                }
            }
            any = SDL_PollEvent(&e) != 0;
        }

        // --- A save: check again; a report: the checklist and maybe a new program ---
        const auto now = std::chrono::steady_clock::now();
        if (now - last_poll > std::chrono::milliseconds(250)) {
            last_poll = now;
            std::string s = file_stamp(cfg, exercise);
            if (s != stamp) {
                stamp = s;
                check.start(cfg);
                status = "checking...";
            }
        }
        if (std::optional<json> r = check.poll()) take_report(*r);
        if (views_dirty) refresh_views();

        // --- The panel: checklist, scene, light ---
        imgui_gl_new_frame();
        ImGui_ImplSDL2_NewFrame();
        ImGui::NewFrame();
        const WindowSize ws = window.window_size();
        const float panel_w = 380.0f;
        ImGui::SetNextWindowPos({0, 0});
        ImGui::SetNextWindowSize({panel_w, float(ws.height)});
        ImGui::Begin("Exercise", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
        ImGui::TextWrapped("%s", exercise.title.in(language).c_str());
        if (check.running()) ImGui::TextDisabled("checking...");
        else if (!status.empty()) ImGui::TextWrapped("%s", status.c_str());
        for (const ShaderMessage& m : shader_log)
            ImGui::TextColored({1.0f, 0.45f, 0.4f, 1.0f}, "%s%s: %s", m.file.c_str(),
                               m.line ? (":" + std::to_string(m.line)).c_str() : "", m.message.c_str());
        ImGui::Separator();
        if (report.is_object() && report.contains("steps")) {
            for (std::size_t i = 0; i < report["steps"].size() && i < exercise.steps.size(); ++i) {
                const json& s = report["steps"][i];
                const bool ok = s["passed"].get<bool>();
                ImGui::PushID(int(i));
                ImGui::TextColored(ok ? ImVec4{0.4f, 0.9f, 0.4f, 1.0f} : ImVec4{1.0f, 0.4f, 0.4f, 1.0f}, "%s",
                                   ok ? "[ok]" : "[XX]");
                ImGui::SameLine();
                const std::string label = exercise.steps[i].title.in(language);
                if (ImGui::Selectable(label.c_str(), selected_step == exercise.steps[i].id) && !ok) {
                    selected_step = exercise.steps[i].id;
                    if (s["scene"].is_string())
                        for (std::size_t k = 0; k < exercise.scenes.size(); ++k)
                            if (exercise.scenes[k].name == s["scene"].get<std::string>()) select_scene(k);
                    marker.reset();
                    if (s["pixel"].is_array()) marker = std::array<int, 2>{s["pixel"][0].get<int>(), s["pixel"][1].get<int>()};
                    announce_marker = true;
                    views_dirty = true;
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", exercise.steps[i].hint.in(language).c_str());
                if (!ok && selected_step == exercise.steps[i].id) ImGui::TextWrapped("%s", s["message"].get<std::string>().c_str());
                ImGui::PopID();
            }
        }
        if (marker && probe && !views_dirty) {
            ImGui::Separator();
            const int x = (*marker)[0], y = (*marker)[1];
            ImGui::Text("pixel (%d, %d)", x, y);
            ImGui::Text("student   %s", rgb_text(student_image.at(x, y)).c_str());
            const Image ref_image = reference.to_image();
            ImGui::Text("reference %s", rgb_text(ref_image.at(x, y)).c_str());
            const ProbeEvaluation& at = probe->at_point;
            ImGui::Text("n  %s", vec_text(at.normal).c_str());
            ImGui::Text("e  %s", vec_text(at.to_eye).c_str());
            ImGui::Text("La*Ka  %s", vec_text(at.ambient).c_str());
            if (!at.lights.empty()) {
                const LightContribution& c = at.lights[0].terms;
                ImGui::Text("l  %s", vec_text(c.to_light).c_str());
                ImGui::Text("di %.4f   si %.4f", c.di, c.si);
                ImGui::Text("diffuse  %s", vec_text(c.diffuse).c_str());
                ImGui::Text("specular %s", vec_text(c.specular).c_str());
            }
            ImGui::Text("sum  %s", vec_text(at.lit).c_str());
        }
        ImGui::Separator();
        if (ImGui::BeginCombo("scene", exercise.scenes[scene_index].name.c_str())) {
            for (std::size_t k = 0; k < exercise.scenes.size(); ++k)
                if (ImGui::Selectable(exercise.scenes[k].name.c_str(), k == scene_index)) {
                    select_scene(k);
                    marker.reset();
                }
            ImGui::EndCombo();
        }
        Light& light = shown.scene.lights[0];
        if (light.type == LightType::Directional) views_dirty |= ImGui::DragFloat3("light direction", &light.direction.x, 0.02f);
        else views_dirty |= ImGui::DragFloat3("light position", &light.position.x, 0.02f);
        if (ImGui::Button("reset camera and light")) select_scene(scene_index);
        ImGui::TextDisabled("drag the views to turn the camera, wheel to zoom");
        ImGui::End();

        // --- The views: student | reference | difference ---
        const float views_w = float(ws.width) - panel_w;
        const float scale = std::max(1.0f, std::floor(std::min((views_w - 40.0f) / (3.0f * W), (float(ws.height) - 60.0f) / H)));
        ImGui::SetNextWindowPos({panel_w, 0});
        ImGui::SetNextWindowSize({views_w, float(ws.height)});
        ImGui::Begin("views", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                           ImGuiWindowFlags_NoInputs);
        const char* captions[3] = {"student", "reference", "difference"};
        const Texture* texs[3] = {student_tex.get(), reference_tex.get(), difference_tex.get()};
        for (int v = 0; v < 3; ++v) {
            if (v) ImGui::SameLine();
            ImGui::BeginGroup();
            ImGui::TextUnformatted(captions[v]);
            const ImVec2 origin = ImGui::GetCursorScreenPos();
            if (texs[v]) ImGui::Image(imgui_texture(*texs[v]), {W * scale, H * scale}, {0, 1}, {1, 0});
            if (marker) {  // a square around the step's pixel
                const ImVec2 a{origin.x + (*marker)[0] * scale - 3, origin.y + (*marker)[1] * scale - 3};
                ImGui::GetWindowDrawList()->AddRect(a, {a.x + scale + 6, a.y + scale + 6}, IM_COL32(0, 255, 255, 255), 0, 0, 2);
            }
            ImGui::EndGroup();
        }
        ImGui::End();
        ImGui::Render();

        const WindowSize ds = window.drawable_size();
        bind_default_framebuffer();
        clear_frame(ds.width, ds.height, {0.1f, 0.1f, 0.12f});
        imgui_gl_render(ImGui::GetDrawData());

        // --- Scripts: --frames counts from the first report, --screenshot at the end ---
        if (reported_once && !views_dirty && cfg.frames > 0 && ++frames_after_report >= cfg.frames) quit = true;
        if (quit && !cfg.screenshot_path.empty()) write_png(read_back_buffer(ds.width, ds.height), cfg.screenshot_path);
        if (screenshot_now) {  // F12: into the current folder
            screenshot_now = false;
            const std::string path = "lightlab-exercise-" + std::to_string(++screenshots) + ".png";
            try {
                write_png(read_back_buffer(ds.width, ds.height), path);
                std::fprintf(stderr, "exercise: screenshot %s\n", path.c_str());
            } catch (const std::exception& ex) {
                std::fprintf(stderr, "exercise: %s\n", ex.what());
            }
        }
        window.swap();
    }

    program.reset();
    student_tex.reset();
    reference_tex.reset();
    difference_tex.reset();
    imgui_gl_shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    return 0;
}

}  // namespace lightlab
