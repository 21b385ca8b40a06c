// The exercise window (see exercise_window.hpp): run_exercise_window() reads
// as Init, then per frame Events / Update / UI / Draw / Present, as the main
// window's run_window() does; the steps are ExerciseApp's methods below. The
// check runs beside the window (app/background_check), its pictures are
// app/exercise_views, its ImGui app/exercise_panel; the camera is the main
// window's (app/camera_input: drag to orbit, wheel to zoom, right-drag to pan);
// the window, ImGui, screenshots and timing are the main window's too
// (app/window_session), and so are one frame's events (platform/frame_events).
#include "app/exercise_window.hpp"

#include "platform/frame_loop.hpp"
#include "platform/page_services.hpp"

#include "app/background_check.hpp"
#include "app/camera_input.hpp"
#include "app/exercise_panel.hpp"
#include "app/exercise_views.hpp"
#include "app/shader_editor.hpp"
#include "app/window_session.hpp"
#include "exercise/judge.hpp"
#include "gpu/frame_target.hpp"
#include "gpu/student_program.hpp"
#include "platform/frame_events.hpp"
#include "ui/strings.hpp"

#include <SDL.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace lightlab {

namespace {

using Clock = std::chrono::steady_clock;
constexpr float kPanelWidth = 380.0f;  // points
constexpr auto kSavePoll = std::chrono::milliseconds(250);

class ExerciseApp {
public:
    ExerciseApp(const ExerciseConfig& cfg, const Exercise& exercise);

    bool quit() const { return quit_; }
    void handle_events();  // ImGui, the camera's mouse, Esc and F12
    void update();         // a save: check again; a finished check: the checklist, maybe a new program; the views
    void build_ui();       // the panel and the views; its requests carried out next frame
    void draw();           // clear, then the UI
    void present();        // scripts' --frames and --screenshot, F12, then the frame on screen
    int finish();          // --timing; the exit code

private:
    void select_scene(std::size_t i);
    void take_report(CheckOutcome outcome);
    // The log on stderr, for scripts: English, whatever the panel's language.
    void log(const std::string& line) { std::fprintf(stderr, "exercise: %s\n", line.c_str()); }
    // The panel's status line, and the same in English in the log.
    void say(StringId text, const std::string& detail_shown = "", const std::string& detail_logged = "");

    const ExerciseConfig cfg_;  // a copy: in a browser the frames outlive the caller
    const Exercise exercise_;  // a copy: in a browser the frames outlive the caller
    WindowSession session_;  // the window, ImGui, screenshots, --timing
    SdlWindow& window_ = session_.window();
    FrameEvents events_;
    ExerciseScene shown_;  // the scene as the user has moved it
    CameraController camera_;
    ExerciseViews views_;
    std::optional<StudentProgram> program_;  // the last good one
    std::unique_ptr<BackgroundCheck> check_ = make_background_check(exercise_);
    std::optional<CheckReport> report_;  // the last check's
    ExercisePanelState panel_;
    ShaderEditor editor_;  // under the views with --editor (app/shader_editor)
    std::string stamp_;
    Clock::time_point last_poll_ = Clock::now(), frame_start_ = Clock::now(), last_present_ = Clock::now();
    bool views_dirty_ = true, camera_moved_ = false, announce_marker_ = false, screenshot_now_ = false, quit_ = false;
    int frames_after_report_ = 0, screenshots_ = 0, frame_ = 0, exit_code_ = 0;
};

ExerciseApp::ExerciseApp(const ExerciseConfig& cfg, const Exercise& exercise)
    : cfg_(cfg),
      exercise_(exercise),
      session_(exercise_status_text({StringId::ExerciseWindowTitle, cfg.dir}, cfg.language), cfg.window_width,
               cfg.window_height, cfg.timing, cfg.frames),
      shown_(exercise.scenes[0]),
      camera_(exercise.scenes[0].scene.camera),
      views_(exercise) {
    window_.set_vsync(cfg.vsync);
    set_language(cfg.language);
    std::string font_error;
    session_.open_imgui(&font_error);
    if (!font_error.empty()) log(font_error);
    camera_.auto_orbit = cfg.auto_orbit;
    for (std::size_t i = 0; i < exercise.scenes.size(); ++i)
        if (exercise.scenes[i].name == "textured_plane") select_scene(i);  // the sheet's scene first
    stamp_ = student_files_stamp(cfg, exercise);
    editor_.load(cfg, exercise);
    // In a browser: the page's editor and hand-in buttons take these files (web/page.js).
    page_exercise_files(cfg.dir, exercise.vertex_file, exercise.fragment_file, exercise.name);
    if (!check_->start(cfg)) panel_.status = ExerciseStatus{StringId::ExerciseCheckNotStarted, ""};
}

void ExerciseApp::say(StringId text, const std::string& detail_shown, const std::string& detail_logged) {
    panel_.status = ExerciseStatus{text, detail_shown};
    log(exercise_status_text({text, detail_logged}, Language::English));
}

void ExerciseApp::select_scene(std::size_t i) {
    panel_.scene = i;
    shown_ = exercise_.scenes[i];
    camera_.restart(shown_.scene.camera);
    camera_moved_ = false;
    views_dirty_ = true;
}

void ExerciseApp::handle_events() {
    // Waits for input when nothing moves (an idle window costs nothing);
    // the event stays queued for the frame's events.
    if (!camera_.auto_orbit && !views_dirty_) SDL_WaitEventTimeout(nullptr, 50);
    const bool ui_mouse = ImGui::GetIO().WantCaptureMouse;
    events_.begin_frame();
    SDL_Event e;
    while (events_.next(e)) {
        session_.imgui().process_event(e);
        if (e.type == SDL_QUIT) quit_ = true;
        if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE) quit_ = true;
        if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_F12) screenshot_now_ = true;
        if (cfg_.editor && e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_s && (e.key.keysym.mod & KMOD_CTRL))
            editor_.save();  // the stamp changes: update() starts the check
        if (camera_.handle_event(e, ui_mouse, float(exercise_.height))) camera_moved_ = views_dirty_ = true;
    }
}

void ExerciseApp::take_report(CheckOutcome outcome) {
    if (!outcome.report) {  // not the check's report: said, and nothing else changes
        report_.reset();
        panel_.status = ExerciseStatus{StringId::ExerciseCheckError, outcome.error};
        log(outcome.error);  // as before: the error alone
        return;
    }
    CheckReport& fresh = *outcome.report;
    // A browser's scripts read the checklist there (platform/page_services.hpp).
    page_status_report(report_json(exercise_, fresh));
    if (report_)
        for (const std::string& change : report_changes(*report_, fresh)) log(change);
    report_ = std::move(fresh);
    int passed = 0;
    for (const StepResult& s : report_->steps) passed += s.passed;
    log(std::to_string(passed) + " of " + std::to_string(report_->steps.size()) + " steps pass");
    if (!report_->compiled) {
        for (const ShaderMessage& m : report_->log)
            log("shader error: " + m.file + (m.line ? ":" + std::to_string(m.line) : "") + ": " + m.message);
        panel_.status = ExerciseStatus{StringId::ExerciseNotBuilt, ""};
        return;
    }
    if (!report_->finished) {
        const StepResult& first = report_->steps.front();
        say(StringId::ExerciseLastGoodStays, step_message(exercise_, first, cfg_.language), first.failure);
        return;
    }
    // The check drew every scene with these files and finished: safe to build here.
    StudentProgram built(cfg_.dir, exercise_.vertex_file, exercise_.fragment_file, false, exercise_.interface);
    if (built.ok()) {
        program_.emplace(std::move(built));
        say(StringId::ExerciseReloaded);
        views_dirty_ = true;
    }
}

void ExerciseApp::update() {
    const Clock::time_point now = Clock::now();
    if (now - last_poll_ > kSavePoll) {
        last_poll_ = now;
        if (std::string s = student_files_stamp(cfg_, exercise_); s != stamp_) {
            stamp_ = s;
            editor_.load(cfg_, exercise_);  // saved here or elsewhere; unsaved edits stay
            check_->start(cfg_);
        }
    }
    if (std::optional<CheckOutcome> r = check_->poll()) take_report(std::move(*r));
    panel_.checking = check_->running();
    camera_.update(std::chrono::duration<float>(now - frame_start_).count(), ImGui::GetIO().WantCaptureKeyboard);
    frame_start_ = now;
    if (camera_.auto_orbit) camera_moved_ = views_dirty_ = true;
    if (!views_dirty_) return;
    // The exercise's own camera until the user moves it (the orbit's
    // rebuilt eye differs from it in the last bits, and lifts a camera
    // looking straight down off the pole).
    if (camera_moved_) shown_.scene.camera = camera_.camera();
    views_.refresh(shown_, panel_.scene, program_ ? &*program_ : nullptr, panel_.marker);
    views_dirty_ = false;
    if (announce_marker_ && panel_.marker) {  // once per click, for scripts
        const int x = (*panel_.marker)[0], y = (*panel_.marker)[1];
        const std::uint8_t* s = views_.student().at(x, y);
        const std::uint8_t* r = views_.reference().at(x, y);
        char line[160];
        std::snprintf(line, sizeof line, "%s differs most at pixel (%d, %d): student (%d, %d, %d), reference (%d, %d, %d)",
                      panel_.selected_step.c_str(), x, y, s[0], s[1], s[2], r[0], r[1], r[2]);
        log(line);
    }
    announce_marker_ = false;
}

void ExerciseApp::build_ui() {
    session_.imgui().new_frame();
    const WindowSize ws = window_.window_size();
    panel_.report = report_ ? &*report_ : nullptr;
    const ExercisePanelRequests rq = draw_exercise_panel(exercise_, cfg_.language, panel_, shown_,
                                                         views_dirty_ ? nullptr : &views_, kPanelWidth, float(ws.height));
    // With the editor, the views take what they need of the upper half
    // (app/exercise_layout) and the editor the rest.
    const float right = float(ws.width) - kPanelWidth;
    const float views_area = cfg_.editor ? std::floor(float(ws.height) * 0.5f) : float(ws.height);
    const float views_height = draw_exercise_views(views_, cfg_.language, panel_.marker, kPanelWidth, right, views_area);
    if (cfg_.editor) editor_.draw(kPanelWidth, views_height, right, float(ws.height) - views_height);
    if (rq.scene) select_scene(*rq.scene);
    if (rq.reset) select_scene(panel_.scene);
    if (rq.step_selected) announce_marker_ = true, views_dirty_ = true;
    if (rq.light_moved) views_dirty_ = true;
}

void ExerciseApp::draw() {
    const WindowSize ds = window_.drawable_size();
    bind_default_framebuffer();
    clear_frame(ds.width, ds.height, {0.1f, 0.1f, 0.12f});
    session_.imgui().render();
}

void ExerciseApp::present() {
    // --frames counts from the first report, so a script's screenshot shows the checklist.
    if (report_ && !views_dirty_ && cfg_.frames > 0 && ++frames_after_report_ >= cfg_.frames) quit_ = true;
    const WindowSize ds = window_.drawable_size();
    std::string error;
    if (quit_ && !cfg_.screenshot_path.empty() && !session_.write_screenshot(cfg_.screenshot_path, ds, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());  // one line naming the file, as the main window's
        exit_code_ = 2;
    }
    if (screenshot_now_) {  // F12: into the current folder
        screenshot_now_ = false;
        const std::string path = "lightlab-exercise-" + std::to_string(++screenshots_) + ".png";
        log(session_.write_screenshot(path, ds, &error) ? "screenshot " + path : error);
    }
    session_.present();  // then the page's status (platform/frame_loop.hpp)
    // From one frame on screen to the next (the waits for input included:
    // --timing is meant with --auto-orbit, where nothing waits).
    const Clock::time_point end = Clock::now();
    session_.timing().add(++frame_, std::chrono::duration<double, std::milli>(end - last_present_).count());
    last_present_ = end;
}

int ExerciseApp::finish() {
    if (session_.timing().enabled()) session_.timing().print(window_.drawable_size());
    return exit_code_;  // the GL objects (program, views, ImGui) go before the window: declared after it
}

}  // namespace

int run_exercise_window(const ExerciseConfig& cfg) {
    // --- Init: the exercise and the student's files first (a bad one ends
    // here, before a window opens), then the window, ImGui, the first check ---
    std::optional<Exercise> exercise = load_exercise(cfg);
    if (!exercise) return 2;
    return run_exercise_window(cfg, *exercise);
}

int run_exercise_window(const ExerciseConfig& cfg, const Exercise& exercise) {
    if (std::optional<std::string> missing = missing_student_file(cfg, exercise)) {
        std::fprintf(stderr, "%s\n", missing->c_str());
        return 2;
    }
    auto app = std::make_shared<ExerciseApp>(cfg, exercise);  // the frame loop's (platform/frame_loop.hpp)
    return run_frame_loop(
        [app] {
            if (app->quit()) return false;
            // --- Events: ImGui, the camera's mouse, Esc and F12 ---
            app->handle_events();
            // --- Update: a save checked again, a finished check read, the views drawn again when moved ---
            app->update();
            // --- UI: the panel (checklist, marked pixel, scene, light) and the three views ---
            app->build_ui();
            // --- Draw, Present ---
            app->draw();
            app->present();
            return true;
        },
        [app] { return app->finish(); });
}

}  // namespace lightlab
