// Command-line parsing (CLI11) and the headless commands.
#include "app/cli.hpp"

#include "app/size_option.hpp"
#include "app/window_options.hpp"

#include "app/bench_command.hpp"
#include "app/data_dir.hpp"
#include "app/key_bindings.hpp"
#include "app/exercise_command.hpp"
#include "app/exercise_window.hpp"
#include "app/grade_command.hpp"
#include "app/student_draw.hpp"
#include "app/load_progress.hpp"
#include "app/render_job.hpp"
#include "app/window_app.hpp"
#include "scene/animation.hpp"
#include "gpu/renderer.hpp"
#include "platform/egl_context.hpp"
#include "scene/asset_cache.hpp"
#include "scene/geometry.hpp"
#include "scene/importer_process.hpp"
#include "scene/scene_file.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>

namespace lightlab {

namespace {

constexpr int kExitBadInput = 2;

Scene load_scene(const RunConfig& cfg) {
    std::string path = cfg.scene_path.empty() ? default_scene_path() : cfg.scene_path;
    SceneLoadResult r = load_scene_file(path);
    for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    Scene& s = r.scene;
    if (cfg.shading) s.shading = *cfg.shading;
    if (cfg.terms) s.terms = *cfg.terms;
    if (cfg.specular_model) s.specular_model = *cfg.specular_model;
    return std::move(r.scene);
}

int run_headless(const RunConfig& cfg) {
    Scene scene = posed(load_scene(cfg), 0.0);  // still images show the scene at t = 0
    HeadlessContext context;
    // LIGHTLAB_GL_DEBUG=fatal (set by the tests): any GL error fails the run.
    const char* gl_debug = std::getenv("LIGHTLAB_GL_DEBUG");
    const bool gl_fatal = gl_debug && std::string(gl_debug) == "fatal";
    if (gl_fatal) install_gl_debug_output(true);
    Renderer renderer(shader_dir(), Renderer::GenericPrograms::OnDemand);  // one frame: build only what it uses
    StderrLoadProgress progress;
    AssetCache assets;
    for (const std::string& w : assets.update(scene, std::ref(progress))) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const std::string& w : renderer.sync(scene, assets)) std::fprintf(stderr, "warning: %s\n", w.c_str());
    ViewSettings view = ViewSettings::from_scene(scene);
    view.debug_view = cfg.debug_view;
    Image image = cfg.command == Command::Grid
                      ? render_grid(renderer, scene, view, cfg.cell_width, cfg.cell_height, cfg.msaa).composed
                      : render_view(renderer, scene, view, cfg.width, cfg.height, cfg.msaa);
    if (gl_fatal) check_gl_errors();  // before anything is written
    if (!cfg.shadow_map_path.empty()) {
        Image map = renderer.shadow_map_image();
        if (map.empty())
            throw SceneError(cfg.scene_path.empty() ? default_scene_path() + ": no light casts shadows (\"shadows\": true)"
                                                    : cfg.scene_path + ": no light casts shadows (\"shadows\": true)");
        write_png(map, cfg.shadow_map_path);
    }
    write_png(image, cfg.out_path);
    std::printf("%s\n", cfg.out_path.c_str());
    return 0;
}

}  // namespace

int run_cli(int argc, char** argv) {
    RunConfig cfg;
    CLI::App app{"LightLab: an interactive lighting laboratory (ambient, diffuse, specular; flat, Gouraud, Phong)",
                 "lightlab"};
    app.set_version_flag("--version", "LightLab " LIGHTLAB_VERSION);  // CMakeLists.txt project(VERSION)
    app.add_option("--scene", cfg.scene_path, "Scene file (JSON); default: the lab's scene")->check(CLI::ExistingFile);
    std::string window_size_text;

    std::string size_text, cell_text;

    CLI::App* render = app.add_subcommand("render", "Render the scene headless (EGL, no display) to a PNG");
    render->add_option("--scene", cfg.scene_path, "Scene file (JSON); default: the lab's scene")
        ->check(CLI::ExistingFile);
    render->add_option("--out", cfg.out_path, "Output PNG")->required();
    render->add_option("--shadow-map", cfg.shadow_map_path,
                       "Also write the shadow map as seen from the light (near white, far black) to this PNG");
    render->add_option("--size", size_text, "Image size WxH (default 800x600)")->check(size_validator());
    add_enum(render, "--shading", cfg.shading);
    add_enum(render, "--terms", cfg.terms);
    add_enum(render, "--specular-model", cfg.specular_model);
    render->add_option("--msaa", cfg.msaa, "Samples per pixel for antialiasing; 0 = exactly one (default 4)")
        ->check(CLI::Range(0, 16));

    CLI::App* grid = app.add_subcommand(
        "grid", "The lab's comparison table as one labelled PNG: rows flat/Gouraud/Phong, columns a/ad/ads");
    grid->add_option("--scene", cfg.scene_path, "Scene file (JSON); default: the lab's scene")
        ->check(CLI::ExistingFile);
    grid->add_option("--out", cfg.out_path, "Output PNG")->required();
    grid->add_option("--cell", cell_text, "Size of each cell WxH (default 320x240)")->check(size_validator());
    add_enum(grid, "--specular-model", cfg.specular_model);
    grid->add_option("--msaa", cfg.msaa, "Samples per pixel; 0 = exactly one (default 4)")->check(CLI::Range(0, 16));
    add_window_options(app, cfg, window_size_text);  // app/window_options.cpp, the top level
    const std::map<std::string, DebugView> debug_views = name_map<DebugView>();
    for (CLI::App* sub : {render, grid})
        sub->add_option_function<std::string>(
               "--debug-view", [&cfg, debug_views](const std::string& v) { cfg.debug_view = debug_views.at(v); },
               "A false-colour view instead of the shaded picture: " + spoken_list<DebugView>() +
                   " (docs/probe-and-overlays.md)")
            ->check(CLI::IsMember(debug_views));
    BenchConfig bench_cfg;
    CLI::App* bench = add_bench_command(app, bench_cfg);  // app/bench_command.cpp
    CLI::App* keys = app.add_subcommand("keys", "List the window's keys as docs/controls.md's table (app/key_bindings.hpp)");
    ExerciseConfig exercise_cfg;
    const ExerciseCommands exercise = add_exercise_commands(app, exercise_cfg);  // app/exercise_command.cpp
    GradeConfig grade_cfg;
    CLI::App* grade = add_grade_command(app, grade_cfg);  // app/grade_command.cpp
    // The model importer's process (scene/importer_process.hpp): LightLab
    // started again by itself; hidden from --help (no group).
    std::string import_path;
    bool import_progress = false;
    CLI::App* importer = app.add_subcommand(kImporterSubcommand, "")->group("");
    importer->add_option("--model", import_path)->required();
    importer->add_flag("--progress", import_progress);
    // The student's shaders drawn in a child of `check` and `grade` (app/student_draw.hpp): hidden too.
    StudentDrawArgs draw_args;
    CLI::App* student_draw = add_student_draw_command(app, draw_args);
    app.require_subcommand(0, 1);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::string msg = e.what();
        std::fprintf(stderr, "lightlab: %s (see lightlab --help)\n", msg.c_str());
        return kExitBadInput;
    }
    if (!size_text.empty()) std::tie(cfg.width, cfg.height) = parse_size(size_text);
    if (!window_size_text.empty()) std::tie(cfg.window.width, cfg.window.height) = parse_size(window_size_text);
    if (!cell_text.empty()) std::tie(cfg.cell_width, cfg.cell_height) = parse_size(cell_text);
    cfg.command = render->parsed() ? Command::Render : grid->parsed() ? Command::Grid : Command::Window;

    if (importer->parsed()) run_model_importer(import_path, import_progress);
    if (student_draw->parsed()) run_student_draw(draw_args);
    try {
        if (bench->parsed()) return run_bench(bench_cfg);
        if (keys->parsed()) {
            std::fputs(key_table_markdown().c_str(), stdout);
            return 0;
        }
        if (exercise.exercise_new->parsed()) return run_exercise_new(exercise_cfg);
        if (exercise.check->parsed()) return run_check(exercise_cfg);
        if (grade->parsed()) return run_grade(grade_cfg);
        if (exercise.exercise->parsed()) {
            if (exercise_cfg.dir.empty()) {
                std::fprintf(stderr, "lightlab: exercise: a folder is needed: exercise DIR, or exercise new DIR\n");
                return kExitBadInput;
            }
            return run_exercise_window(exercise_cfg);  // app/exercise_window.cpp
        }
        if (cfg.command == Command::Window) return run_window(cfg);
        return run_headless(cfg);
    } catch (const SceneError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
    } catch (const GeometryError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
    } catch (const ImageError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lightlab: %s\n", e.what());
        return 1;
    }
}

}  // namespace lightlab
