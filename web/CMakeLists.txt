# LightLab in the browser (docs/web.md): the same sources as the desktop
# program, compiled to WebAssembly by emscripten, with WebGL2 for OpenGL
# ES 3.0. Configured by `make web`:
#   emcmake cmake -S web -B build-web -DLIGHTLAB_WEB_DEPS=build-web/deps
# LIGHTLAB_WEB_DEPS holds the sources of SDL2 and Dear ImGui 1.86 from
# Debian's source packages (scripts/web-deps.sh).
cmake_minimum_required(VERSION 3.22)
project(LightLabWeb VERSION 0.1 LANGUAGES C CXX)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ is the browser build: configure it with emcmake (make web)")
endif()
# C++ exceptions on: the program reports bad files by them (emscripten's
# default ignores them, and a throw would abort the page).
add_compile_options(-fexceptions)
add_link_options(-fexceptions)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(LIGHTLAB_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/..")
set(LIGHTLAB_WEB_DEPS "${CMAKE_CURRENT_BINARY_DIR}/deps" CACHE PATH "SDL2 and ImGui sources (scripts/web-deps.sh)")
option(LIGHTLAB_WERROR "Treat compiler warnings as errors" OFF)

# The header-only libraries come from Debian's own packages, as on the
# desktop; only their folders are put on the path (a staging folder of
# links), never /usr/include itself, whose C library is not emscripten's.
set(staging "${CMAKE_CURRENT_BINARY_DIR}/host-headers")
file(MAKE_DIRECTORY "${staging}")
foreach(h glm nlohmann CLI stb tiny_obj_loader.h tiny_gltf.h)
  if(NOT EXISTS "/usr/include/${h}")
    message(FATAL_ERROR "/usr/include/${h} is missing (scripts/web-deps.sh installs it)")
  endif()
  file(CREATE_LINK "/usr/include/${h}" "${staging}/${h}" SYMBOLIC)
endforeach()

# --- SDL2 from Debian's source, with the configuration SDL ships for
# emscripten (include/SDL_config_emscripten.h): no configure step and its
# hundreds of slow emcc link checks. ---
set(SDL "${LIGHTLAB_WEB_DEPS}/SDL2")
set(sdl_dirs . atomic audio audio/disk audio/dummy audio/emscripten cpuinfo events file filesystem/emscripten
  haptic haptic/dummy joystick joystick/emscripten joystick/virtual libm loadso/dlopen locale locale/emscripten
  misc misc/emscripten power power/emscripten render render/opengles2 render/software sensor sensor/dummy
  stdlib thread thread/generic timer timer/unix video video/emscripten video/yuv2rgb video/dummy)
set(sdl_sources "")
foreach(d ${sdl_dirs})
  file(GLOB s "${SDL}/src/${d}/*.c")
  list(APPEND sdl_sources ${s})
endforeach()
add_library(sdl2_web STATIC ${sdl_sources})
target_include_directories(sdl2_web PUBLIC "${SDL}/include")
target_compile_options(sdl2_web PRIVATE -w)  # SDL's own code, its own warnings

# --- Dear ImGui 1.86 from Debian's source, built as Debian builds it: with
# Debian's stb for the font rasterizer and rectangle packer. ---
set(IMGUI "${LIGHTLAB_WEB_DEPS}/imgui")
add_library(imgui_web STATIC
  ${IMGUI}/imgui.cpp ${IMGUI}/imgui_draw.cpp ${IMGUI}/imgui_tables.cpp ${IMGUI}/imgui_widgets.cpp
  ${IMGUI}/misc/cpp/imgui_stdlib.cpp
  ${IMGUI}/backends/imgui_impl_sdl.cpp ${IMGUI}/backends/imgui_impl_opengl3.cpp
  stb_implementation.c)
target_include_directories(imgui_web PUBLIC "${IMGUI}" "${IMGUI}/backends" "${IMGUI}/misc/cpp" "${staging}/stb")
target_include_directories(imgui_web SYSTEM PUBLIC "${staging}")
target_compile_definitions(imgui_web PUBLIC
  IMGUI_DISABLE_STB_RECT_PACK_IMPLEMENTATION IMGUI_STB_RECT_PACK_FILENAME=<stb/stb_rect_pack.h>
  IMGUI_DISABLE_STB_TRUETYPE_IMPLEMENTATION IMGUI_STB_TRUETYPE_FILENAME=<stb/stb_truetype.h>
  IMGUI_IMPL_OPENGL_ES3)
target_link_libraries(imgui_web PUBLIC sdl2_web)
target_compile_options(imgui_web PRIVATE -w)

# --- LightLab: every source of src/ but the desktop's platform parts ---
file(GLOB_RECURSE lightlab_sources CONFIGURE_DEPENDS "${LIGHTLAB_ROOT}/src/*.cpp")
# Desktop only: the headless EGL context and the driver pin (the browser
# gives the context), the CLI commands that need them (bench, check,
# and check's child: app/student_draw, app/self_spawn), assimp's importer in its own
# process (no processes in a browser: scene/model_loader_web.cpp reads
# OBJ and glTF in-process),
# the exercise's background check in a child process (the page runs it
# inline: app/background_check_web.cpp), the frame loop and the page's
# services of the desktop (platform/frame_loop_web.cpp,
# platform/page_services_web.cpp are the page's), and main() with the
# command line (web/web_main.cpp reads the page's query).
set(desktop_only
  platform/egl_context.cpp platform/driver_pin.cpp
  app/main.cpp app/cli.cpp app/bench_command.cpp app/exercise_command.cpp app/student_draw.cpp app/self_spawn.cpp
  scene/model_import_assimp.cpp scene/importer_process.cpp app/background_check.cpp
  platform/frame_loop.cpp platform/page_services.cpp)
foreach(f ${desktop_only})
  list(REMOVE_ITEM lightlab_sources "${LIGHTLAB_ROOT}/src/${f}")
endforeach()
# Grading a class (src/grade/, `lightlab grade`): a teacher's command, with
# libarchive and OpenSSL, which the page has not.
list(FILTER lightlab_sources EXCLUDE REGEX "/src/grade/|/src/app/grade_command\\.cpp$")
add_executable(lightlab ${lightlab_sources} web_main.cpp)
target_include_directories(lightlab PRIVATE "${LIGHTLAB_ROOT}/src" "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_definitions(lightlab PRIVATE GLM_FORCE_CXX17 LIGHTLAB_SOURCE_DATA_DIR="/lightlab"
  LIGHTLAB_VERSION="${PROJECT_VERSION}")
target_compile_options(lightlab PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual)
if(LIGHTLAB_WERROR)
  target_compile_options(lightlab PRIVATE -Werror)
endif()
target_link_libraries(lightlab PRIVATE imgui_web sdl2_web)
set(font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
# The data the program reads (shaders, scenes, models, textures, the
# exercises, the UI font) packed at the paths it reads them from.
target_link_options(lightlab PRIVATE
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sFULL_ES3=1
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB -sTOTAL_STACK=4MB
  -sEXPORTED_RUNTIME_METHODS=ccall,FS -sEXPORTED_FUNCTIONS=_main,_lightlab_web_open_file,_lightlab_web_capture,_lightlab_web_paste
  -sFORCE_FILESYSTEM=1 -lidbfs.js
  "SHELL:--preload-file ${LIGHTLAB_ROOT}/shaders@/lightlab/shaders"
  "SHELL:--preload-file ${LIGHTLAB_ROOT}/scenes@/lightlab/scenes"
  "SHELL:--preload-file ${LIGHTLAB_ROOT}/assets@/lightlab/assets"
  "SHELL:--preload-file ${LIGHTLAB_ROOT}/exercises@/lightlab/exercises"
  "SHELL:--preload-file ${font}@${font}"
  "SHELL:--shell-file ${CMAKE_CURRENT_SOURCE_DIR}/shell.html" -sMINIFY_HTML=0)
set_target_properties(lightlab PROPERTIES SUFFIX ".html" OUTPUT_NAME index
  # The page is linked from shell.html: a change to it links again.
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shell.html")
# The page's own script (what a person reads when something is missing,
# the course's files, the hand-in), beside index.html.
configure_file(page.js "${CMAKE_CURRENT_BINARY_DIR}/page.js" COPYONLY)
