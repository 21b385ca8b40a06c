# LightLab: an interactive lighting laboratory (see README.md).
cmake_minimum_required(VERSION 3.22)
project(LightLab VERSION 0.1 LANGUAGES C CXX)  # the version --version prints

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(LIGHTLAB_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(LIGHTLAB_FUZZ "Build libFuzzer targets (needs clang)" OFF)
if(LIGHTLAB_SANITIZE OR LIGHTLAB_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(LIGHTLAB_LEAK_CHECKED)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 with the sanitizers warns "may be used uninitialized" inside
    # libstdc++'s own std::regex (its std::function states), a known false
    # positive of the sanitizers' instrumentation; with LIGHTLAB_WERROR it
    # broke the ASan build. The plain build keeps the warning.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(LIGHTLAB_FUZZ)
  # Coverage instrumentation for all our code; the fuzz targets add the
  # libFuzzer main (tests/fuzz/, `make fuzz`).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# Warnings: -Wall -Wextra and the stricter checks the whole tree is clean
# of (GCC; clang for the fuzz build's lightlab_core). -Wconversion is not
# among them yet: GCC finds 38 narrowing conversions in src/ (int <-> float
# pixel arithmetic in the rasterizer, the label and grid layout, image
# scaling, light culling), tests and bench not counted; making those
# explicit is a change of its own. LIGHTLAB_WERROR (on in CI, .ci/run)
# makes any warning an error.
option(LIGHTLAB_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual)
if(LIGHTLAB_WERROR)
  add_compile_options(-Werror)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)
find_package(Threads REQUIRED)

# Where the program finds shaders/, scenes/ and assets/ when run from the
# build tree; LIGHTLAB_DATA_DIR in the environment overrides it.
set(LIGHTLAB_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# --- The libraries: one per folder of src/, linked one way, includes too
# (.ci/check-layers.sh, the lint.layers test, checks both):
#   lighting <- scene <- reference <- ui <- app;  scene <- gpu <- app;  platform <- app.
# SDL2 only in the window's libraries: headless builds and tests do not link it.

# lighting: the lab's equations and the cluster maths, pure C++
add_library(lightlab_lighting STATIC
  src/lighting/lighting.cpp
  src/lighting/light_culling.cpp
)
target_include_directories(lightlab_lighting PUBLIC src)
target_compile_definitions(lightlab_lighting PUBLIC GLM_FORCE_CXX17 LIGHTLAB_SOURCE_DATA_DIR="${LIGHTLAB_SOURCE_DATA_DIR}")
target_link_libraries(lightlab_lighting PUBLIC glm::glm)

# scene: meshes, shapes, the scene file, model and image files, the asset cache
add_library(lightlab_scene STATIC
  src/scene/scene.cpp
  src/scene/shapes.cpp
  src/scene/teapot_data.cpp
  src/scene/scene_file.cpp
  src/scene/scene_file_write.cpp
  src/scene/shape_params.cpp
  src/scene/float_text.cpp
  src/scene/json_reader.cpp
  src/scene/enum_names.cpp
  src/scene/atomic_file.cpp
  src/scene/geometry.cpp
  src/scene/draw_order.cpp
  src/scene/animation.cpp
  src/scene/shadows.cpp
  src/scene/model_loader.cpp
  src/scene/model_import.cpp
  src/scene/model_import_assimp.cpp
  src/scene/importer_process.cpp
  src/scene/mesh_cache.cpp
  src/scene/asset_cache.cpp
  src/scene/embedded_texture.cpp
  src/scene/geometry_job.cpp
  src/scene/mesh_repair.cpp
  src/scene/image.cpp
  src/scene/image_compare.cpp
  src/scene/orbit_camera.cpp
)
target_link_libraries(lightlab_scene PUBLIC lightlab_lighting nlohmann_json::nlohmann_json PkgConfig::STB
                      PkgConfig::ASSIMP Threads::Threads)

# reference: the CPU rasterizer the GPU images are compared with
add_library(lightlab_reference STATIC
  src/reference/rasterizer.cpp
  src/reference/shadow_rays.cpp
)
target_link_libraries(lightlab_reference PUBLIC lightlab_scene)

# exercise: the exercise checker (pure): the exercise file, the student's files, judging, the report
add_library(lightlab_exercise STATIC
  src/exercise/exercise.cpp
  src/exercise/student_files.cpp
  src/exercise/shader_log.cpp
  src/exercise/judge.cpp
  src/exercise/report.cpp
  src/exercise/stage_pictures.cpp
  src/exercise/interface_names.cpp
  src/exercise/loop_guard.cpp
)
target_link_libraries(lightlab_exercise PUBLIC lightlab_reference)

# grade: a class's submissions (Moodle's export, archives unpacked with
# limits, the shaders found) and the grading outputs (CSV, JUnit, JSON,
# the HTML report, Gradescope's results.json); no GL. Desktop only.
pkg_check_modules(LIBARCHIVE REQUIRED IMPORTED_TARGET libarchive)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(lightlab_grade STATIC
  src/grade/submissions.cpp
  src/grade/archive_listing.cpp
  src/grade/shader_candidates.cpp
  src/grade/submission_text.cpp
  src/grade/class_outputs.cpp
  src/grade/class_report_html.cpp
  src/grade/output_text.cpp
)
target_link_libraries(lightlab_grade PUBLIC lightlab_exercise PkgConfig::LIBARCHIVE OpenSSL::Crypto)

# gpu: the only code that calls GL (shader programs, buffers, the renderer)
add_library(lightlab_gpu STATIC
  src/gpu/shader_program.cpp
  src/gpu/gl_features.cpp
  src/gpu/glsl_header.cpp
  src/gpu/mesh_buffer.cpp
  src/gpu/texture.cpp
  src/gpu/texture_buffer.cpp
  src/gpu/framebuffer.cpp
  src/gpu/program_variants.cpp
  src/gpu/program_cache.cpp
  src/gpu/light_buffer.cpp
  src/gpu/shadow_pass.cpp
  src/gpu/cluster_upload.cpp
  src/gpu/renderer.cpp
  src/gpu/screen_capture.cpp
  src/gpu/overlay_renderer.cpp
  src/gpu/pixel_readback.cpp
  src/gpu/layer_cache.cpp
  src/gpu/frame_target.cpp
  src/gpu/imgui_gl.cpp
  src/gpu/student_program.cpp
  src/gpu/student_build.cpp
)
target_link_libraries(lightlab_gpu PUBLIC lightlab_scene lightlab_exercise PkgConfig::EPOXY PkgConfig::IMGUI ${CMAKE_DL_LIBS})

# platform: GL contexts; the headless EGL one here, the SDL2 window in lightlab_platform_window
add_library(lightlab_platform STATIC
  src/platform/egl_context.cpp
  src/platform/driver_pin.cpp
  src/platform/page_services.cpp
)
target_include_directories(lightlab_platform PUBLIC src)
target_link_libraries(lightlab_platform PUBLIC PkgConfig::EPOXY ${CMAKE_DL_LIBS})
add_library(lightlab_platform_window STATIC
  src/platform/sdl_window.cpp
  src/platform/frame_events.cpp
  src/platform/frame_loop.cpp
)
target_link_libraries(lightlab_platform_window PUBLIC lightlab_platform PkgConfig::SDL2)

# ui: Dear ImGui panels, the probe and the overlays' lists; edit structs, call no GL
add_library(lightlab_ui STATIC
  src/ui/probe.cpp
  src/ui/strings.cpp
  src/ui/overlay.cpp
  src/ui/ui_font.cpp
  src/ui/probe_panel.cpp
  src/ui/overlay_panel.cpp
  src/ui/scene_panel.cpp
  src/ui/probe_window.cpp
  src/ui/shadow_map_window.cpp
  src/ui/load_progress_bar.cpp
  src/ui/pitfall_notice.cpp
)
target_link_libraries(lightlab_ui PUBLIC lightlab_reference PkgConfig::IMGUI)

# app: the commands (render, grid, bench); the window in lightlab_app_window
add_library(lightlab_app STATIC
  src/app/data_dir.cpp
  src/app/render_job.cpp
  src/app/label_text.cpp
  src/app/bench_command.cpp
  src/app/alloc_counter.cpp
  src/app/load_progress.cpp
  src/app/ui_layer.cpp
  src/app/size_option.cpp
  src/app/window_options.cpp
  src/app/load_queue.cpp
  src/app/view_layout.cpp
  src/app/shader_watcher.cpp
  src/app/screenshot_name.cpp
  src/app/frame_timing.cpp
  src/app/selection_bounds.cpp
  src/app/exercise_command.cpp
  src/app/student_draw.cpp
  src/app/self_spawn.cpp
  src/app/grade_command.cpp
  src/app/exercise_files.cpp
  src/app/shader_editor.cpp
  src/app/background_check.cpp
  src/app/exercise_views.cpp
  src/app/exercise_layout.cpp
  src/app/exercise_panel.cpp
  src/app/pitfall_visibility.cpp
  src/app/pitfall_demos.cpp
)
# `lightlab grade` writes the version into its results.json.
target_compile_definitions(lightlab_app PRIVATE LIGHTLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(lightlab_app PUBLIC lightlab_gpu lightlab_grade lightlab_platform lightlab_ui PkgConfig::IMGUI Threads::Threads)
add_library(lightlab_app_window STATIC
  src/app/window_app.cpp
  src/app/window_loads.cpp
  src/app/window_pitfalls.cpp
  src/app/window_probe.cpp
  src/app/window_session.cpp
  src/app/camera_input.cpp
  src/app/key_bindings.cpp
  src/app/exercise_window.cpp
  src/app/imgui_session.cpp
)
target_link_libraries(lightlab_app_window PUBLIC lightlab_app lightlab_platform_window)
target_link_libraries(lightlab_app PUBLIC CLI11::CLI11)

# The command line (app/cli.hpp) dispatches to every command, the window's too.
add_executable(lightlab src/app/main.cpp src/app/cli.cpp)
target_link_libraries(lightlab PRIVATE lightlab_app_window)
target_compile_definitions(lightlab PRIVATE LIGHTLAB_VERSION="${PROJECT_VERSION}")

# --- tests ---
enable_testing()
include(GoogleTest)
file(GLOB CPU_TEST_SOURCES CONFIGURE_DEPENDS tests/cpu/*.cpp)
# The window's load queue, the view layouts and the pitfalls' demonstrations
# are tested without a window or GL: they need scene and ui code only; the
# shaders' header text (gpu/glsl_header) calls no GL either.
add_executable(test_cpu ${CPU_TEST_SOURCES} tests/test_env_guard.cpp src/app/load_queue.cpp src/app/view_layout.cpp
  src/app/exercise_layout.cpp src/app/pitfall_demos.cpp src/app/data_dir.cpp src/gpu/glsl_header.cpp)
target_link_libraries(test_cpu PRIVATE lightlab_ui lightlab_exercise lightlab_grade GTest::gtest_main)
target_compile_definitions(test_cpu PRIVATE LIGHTLAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
  LIGHTLAB_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# Importers that crash, loop or use too much memory on purpose, in place of
# LightLab's (tests/importer/fake_importer.cpp): 5 GiB is over the 4 GiB
# ceiling (kImporterMemoryBytes), 256 MiB within it.
set(FAKE_IMPORTER_crash FAKE_IMPORTER_CRASH)
set(FAKE_IMPORTER_loop FAKE_IMPORTER_LOOP)
set(FAKE_IMPORTER_hog FAKE_IMPORTER_HOG_BYTES=5368709120ull)
set(FAKE_IMPORTER_hog_within FAKE_IMPORTER_HOG_BYTES=268435456ull)
foreach(name crash loop hog hog_within)
  add_executable(fake_importer_${name} tests/importer/fake_importer.cpp)
  target_link_libraries(fake_importer_${name} PRIVATE lightlab_scene)
  target_compile_definitions(fake_importer_${name} PRIVATE ${FAKE_IMPORTER_${name}})
  add_dependencies(test_cpu fake_importer_${name})
endforeach()
target_compile_definitions(test_cpu PRIVATE LIGHTLAB_FAKE_IMPORTER_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# The real importer is LightLab (LIGHTLAB_IMPORTER below).
add_dependencies(test_cpu lightlab)
# Every test runs with this environment: the mesh cache, embedded textures
# and Mesa's shader cache (all under XDG_CACHE_HOME) and anything else that
# looks in the home folder land in the build tree, never in the user's.
# tests/cpu/test_environment.cpp and the scripts' libraries check it is set.
set(LIGHTLAB_TEST_HOME "${CMAKE_CURRENT_BINARY_DIR}/test-home")
set(LIGHTLAB_TEST_ENV
  "HOME=${LIGHTLAB_TEST_HOME}"
  "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/test-cache"
  "XDG_CONFIG_HOME=${LIGHTLAB_TEST_HOME}/.config"
  "XDG_DATA_HOME=${LIGHTLAB_TEST_HOME}/.local/share"
  "LIGHTLAB_TEST_HOME=${LIGHTLAB_TEST_HOME}"
  # The model importer process (scene/importer_process.hpp) is LightLab
  # itself: the GoogleTest binaries are not, so they are told where it is,
  # in the environment rather than compiled in, so that the launcher below,
  # the scripts and a hand-run binary all name the same one.
  "LIGHTLAB_IMPORTER=$<TARGET_FILE:lightlab>")
file(MAKE_DIRECTORY "${LIGHTLAB_TEST_HOME}")
# gtest_discover_tests splits a list given in its PROPERTIES (CMake 3.25
# keeps only the first of several ENVIRONMENT entries), so the GoogleTest
# binaries get the same environment from a launcher, which it puts in front
# of both the discovery and each test (cpu.TestEnvironment.* checks it).
list(JOIN LIGHTLAB_TEST_ENV "' '" LIGHTLAB_TEST_ENV_WORDS)  # each quoted: a build folder may have spaces
set(LIGHTLAB_TEST_ENV_WORDS "'${LIGHTLAB_TEST_ENV_WORDS}'")
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/test-env.sh" CONTENT "#!/bin/sh\nexec env ${LIGHTLAB_TEST_ENV_WORDS} \"$@\"\n"
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set_target_properties(test_cpu PROPERTIES CROSSCOMPILING_EMULATOR "${CMAKE_CURRENT_BINARY_DIR}/test-env.sh")
gtest_discover_tests(test_cpu DISCOVERY_MODE PRE_TEST TEST_PREFIX "cpu.")

file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS tests/gl/*.cpp)
add_executable(test_gl ${GL_TEST_SOURCES} tests/test_env_guard.cpp)  # the guard: see the file
target_link_libraries(test_gl PRIVATE lightlab_app GTest::gtest_main)
add_dependencies(test_gl lightlab)  # the model importer (LIGHTLAB_IMPORTER below)
target_compile_definitions(test_gl PRIVATE
  LIGHTLAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
  LIGHTLAB_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/reference"
  LIGHTLAB_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/test-out")
set_target_properties(test_gl PROPERTIES CROSSCOMPILING_EMULATOR "${CMAKE_CURRENT_BINARY_DIR}/test-env.sh")
gtest_discover_tests(test_gl DISCOVERY_MODE PRE_TEST TEST_PREFIX "gl.")

# A plain clone (no ../shared): the ray-traced reference tests skip, none
# fails, checked in place with the folder hidden (tests/plain_clone/).
add_test(NAME plain_clone.reference_tests_skip
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/plain_clone/reference_tests_skip.sh
          ${CMAKE_CURRENT_BINARY_DIR}/test-env.sh $<TARGET_FILE:test_gl>)

# The layer check (.ci/check-layers.sh): includes and library lists one way.
add_test(NAME lint.layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/.ci/check-layers.sh ${CMAKE_CURRENT_SOURCE_DIR})
# Whose crash a fuzzer's crash log shows (scripts/fuzz-crash-owner.sh, used by make fuzz), on saved logs.
add_test(NAME lint.fuzz_crash_owner COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/crash_owner_test.sh ${CMAKE_CURRENT_SOURCE_DIR})
# The figures check (.ci/check-figures.sh): docs/figures/ made from the current scene files.
add_test(NAME lint.figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/.ci/check-figures.sh ${CMAKE_CURRENT_SOURCE_DIR})

# Command-line and window tests drive the real binary.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS tests/cli/*.sh)
foreach(t ${CLI_TESTS})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t} $<TARGET_FILE:lightlab> ${CMAKE_CURRENT_BINARY_DIR}/test-out/cli)
  set_tests_properties(cli.${n} PROPERTIES ENVIRONMENT "${LIGHTLAB_TEST_ENV}")
endforeach()
file(GLOB WINDOW_TESTS CONFIGURE_DEPENDS tests/window/*.sh)
foreach(t ${WINDOW_TESTS})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME window.${n} COMMAND bash ${t} $<TARGET_FILE:lightlab> ${CMAKE_CURRENT_BINARY_DIR}/test-out/window)
  set_tests_properties(window.${n} PROPERTIES RUN_SERIAL TRUE ENVIRONMENT "${LIGHTLAB_TEST_ENV}")
endforeach()

# --- bench/: the baseline (the floor), model loading, the CPU benchmarks, the
# plot. Built by `make bench` only (bench/run.sh; docs/performance.md). ---
add_executable(lightlab_baseline EXCLUDE_FROM_ALL bench/baseline.cpp)
target_link_libraries(lightlab_baseline PRIVATE lightlab_scene lightlab_platform PkgConfig::EPOXY)
add_executable(load_bench EXCLUDE_FROM_ALL bench/load_bench.cpp)
target_link_libraries(load_bench PRIVATE lightlab_scene)
add_executable(bench_plot EXCLUDE_FROM_ALL bench/plot.cpp)
target_link_libraries(bench_plot PRIVATE lightlab_app)
if(benchmark_FOUND)
  add_executable(cpu_bench EXCLUDE_FROM_ALL bench/cpu_bench.cpp)
  target_link_libraries(cpu_bench PRIVATE lightlab_reference benchmark::benchmark)
endif()

# --- libFuzzer targets (`make fuzz`: clang, a separate build-fuzz/) ---
if(LIGHTLAB_FUZZ)
  foreach(f scene_file model_import model_memory texture_decode)
    add_executable(fuzz_${f} tests/fuzz/fuzz_${f}.cpp)
    target_link_libraries(fuzz_${f} PRIVATE lightlab_scene)
    target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
