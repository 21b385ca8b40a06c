# LightLab: an interactive lighting laboratory (see README.md).
cmake_minimum_required(VERSION 3.22)
project(LightLab LANGUAGES C CXX)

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
endif()
if(LIGHTLAB_FUZZ)
  # Coverage instrumentation for all our code; the fuzz targets add the
  # libFuzzer main (tests/fuzz/, `make fuzz`).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
add_compile_options(-Wall -Wextra)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)
find_package(Threads REQUIRED)

# Where the program finds shaders/, scenes/ and assets/ when run from the
# build tree; LIGHTLAB_DATA_DIR in the environment overrides it.
set(LIGHTLAB_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# --- lightlab_core: pure C++ (lighting maths, scene, CPU reference); no GL ---
add_library(lightlab_core STATIC
  src/lighting/lighting.cpp
  src/scene/scene.cpp
  src/scene/shapes.cpp
  src/scene/teapot_data.cpp
  src/scene/scene_file.cpp
  src/scene/geometry.cpp
  src/scene/draw_order.cpp
  src/scene/animation.cpp
  src/scene/shadows.cpp
  src/scene/model_loader.cpp
  src/scene/mesh_cache.cpp
  src/scene/embedded_texture.cpp
  src/scene/geometry_job.cpp
  src/scene/mesh_repair.cpp
  src/scene/image.cpp
  src/scene/orbit_camera.cpp
  src/reference/rasterizer.cpp
  src/reference/shadow_rays.cpp
  src/ui/probe.cpp
  src/ui/strings.cpp
  src/ui/overlay.cpp
  src/gpu/light_culling.cpp   # pure maths (no GL) beside the renderer that uploads it; tests/cpu checks it
  src/exercise/exercise.cpp
  src/exercise/student_files.cpp
  src/exercise/judge.cpp
)
target_include_directories(lightlab_core PUBLIC src)
target_compile_definitions(lightlab_core PUBLIC GLM_FORCE_CXX17 LIGHTLAB_SOURCE_DATA_DIR="${LIGHTLAB_SOURCE_DATA_DIR}")
target_link_libraries(lightlab_core PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::STB PkgConfig::ASSIMP Threads::Threads)

# --- lightlab_gpu: the only code that calls GL, plus the platform contexts ---
add_library(lightlab_gpu STATIC
  src/platform/egl_context.cpp
  src/platform/driver_pin.cpp
  src/gpu/shader_program.cpp
  src/gpu/mesh_buffer.cpp
  src/gpu/texture.cpp
  src/gpu/framebuffer.cpp
  src/gpu/renderer.cpp
  src/gpu/screen_capture.cpp
  src/platform/sdl_window.cpp
  src/gpu/overlay_renderer.cpp
  src/gpu/pixel_readback.cpp
  src/gpu/layer_cache.cpp
  src/gpu/student_program.cpp
)
target_link_libraries(lightlab_gpu PUBLIC lightlab_core PkgConfig::EPOXY PkgConfig::SDL2 ${CMAKE_DL_LIBS})

# --- lightlab_ui: Dear ImGui panels and the UI font; edit structs, call no GL ---
add_library(lightlab_ui STATIC
  src/ui/ui_font.cpp
  src/ui/probe_panel.cpp
  src/ui/overlay_panel.cpp
)
target_link_libraries(lightlab_ui PUBLIC lightlab_core PkgConfig::IMGUI)

# --- lightlab_app: the commands (render, grid, window, bench) ---
add_library(lightlab_app STATIC
  src/app/data_dir.cpp
  src/app/render_job.cpp
  src/app/label_text.cpp
  src/app/cli.cpp
  src/app/camera_input.cpp
  src/app/window_app.cpp
  src/ui/scene_panel.cpp
  src/app/bench_command.cpp
  src/app/alloc_counter.cpp
  src/app/load_progress.cpp
  src/app/ui_layer.cpp
  src/app/exercise_command.cpp
  src/app/exercise_window.cpp
)
target_link_libraries(lightlab_app PUBLIC lightlab_gpu lightlab_ui PkgConfig::SDL2 PkgConfig::IMGUI Threads::Threads)

add_executable(lightlab src/app/main.cpp)
target_link_libraries(lightlab PRIVATE lightlab_app)

# --- tests ---
enable_testing()
include(GoogleTest)
file(GLOB CPU_TEST_SOURCES CONFIGURE_DEPENDS tests/cpu/*.cpp)
add_executable(test_cpu ${CPU_TEST_SOURCES})
target_link_libraries(test_cpu PRIVATE lightlab_core GTest::gtest_main)
target_compile_definitions(test_cpu PRIVATE LIGHTLAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
# Tests keep the mesh cache (src/scene/mesh_cache.hpp) in the build tree, not the user's.
set(LIGHTLAB_TEST_ENV "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/test-cache")
gtest_discover_tests(test_cpu DISCOVERY_MODE PRE_TEST TEST_PREFIX "cpu." PROPERTIES ENVIRONMENT "${LIGHTLAB_TEST_ENV}")

file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS tests/gl/*.cpp)
add_executable(test_gl ${GL_TEST_SOURCES})
target_link_libraries(test_gl PRIVATE lightlab_app GTest::gtest_main)
target_compile_definitions(test_gl PRIVATE
  LIGHTLAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
  LIGHTLAB_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/reference"
  LIGHTLAB_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/test-out")
gtest_discover_tests(test_gl DISCOVERY_MODE PRE_TEST TEST_PREFIX "gl." PROPERTIES ENVIRONMENT "${LIGHTLAB_TEST_ENV}")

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
  set_tests_properties(window.${n} PROPERTIES RUN_SERIAL TRUE)
endforeach()

# --- bench/: the baseline (the floor), model loading, the CPU benchmarks, the
# plot. Built by `make bench` only (bench/run.sh; docs/performance.md). ---
add_executable(lightlab_baseline EXCLUDE_FROM_ALL bench/baseline.cpp)
target_link_libraries(lightlab_baseline PRIVATE lightlab_core PkgConfig::EPOXY)
add_executable(load_bench EXCLUDE_FROM_ALL bench/load_bench.cpp)
target_link_libraries(load_bench PRIVATE lightlab_core)
add_executable(bench_plot EXCLUDE_FROM_ALL bench/plot.cpp)
target_link_libraries(bench_plot PRIVATE lightlab_app)
if(benchmark_FOUND)
  add_executable(cpu_bench EXCLUDE_FROM_ALL bench/cpu_bench.cpp)
  target_link_libraries(cpu_bench PRIVATE lightlab_core benchmark::benchmark)
endif()

# --- libFuzzer targets (`make fuzz`: clang, a separate build-fuzz/) ---
if(LIGHTLAB_FUZZ)
  foreach(f scene_file model_import)
    add_executable(fuzz_${f} tests/fuzz/fuzz_${f}.cpp)
    target_link_libraries(fuzz_${f} PRIVATE lightlab_core)
    target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
