// The model importer's own process: assimp 5.2 crashes or loops on some
// malformed files (fuzz_model_import finds such inputs in seconds:
// tests/data/broken/ply_assimp_crash.ply), so on the desktop the import runs
// in a fresh process, LightLab itself started again with a hidden
// subcommand (`lightlab import-model`, app/cli.cpp), which sends back what it
// read through a pipe; if it dies, the file is refused with a message and
// our process lives on. Its limits (memory, CPU seconds without progress)
// are in scene/model_loader.hpp and docs/files.md.
#pragma once

#include "scene/model_import.hpp"

#include <functional>
#include <string>

namespace lightlab {

// The hidden subcommand that runs the importer, and the descriptor its
// results go to (stdout and stderr are /dev/null: assimp's parsers print).
inline constexpr const char* kImporterSubcommand = "import-model";
constexpr int kImporterResultFd = 3;

// The importer executable when ModelOptions::importer_executable is empty:
// $LIGHTLAB_IMPORTER when set (programs that are not LightLab: the test and
// fuzz binaries, the benchmarks), else this program (/proc/self/exe).
std::string default_importer_executable();

// The parent's side: starts the importer process on `path` (posix_spawn,
// never fork: the caller may have threads), reads its messages, applies
// the watchdog and options.cancel. Throws GeometryError or LoadCancelled.
ImportedModel import_in_importer_process(const std::string& path, const ModelOptions& options);

// The importer process's side: its limits set (no core file, the memory
// ceiling), `import` run with progress on `fd` when asked, then the result
// or the error sent on `fd`. Ends the process.
using ImportFunction = std::function<ImportedModel(const ModelOptions& options)>;
[[noreturn]] void serve_model_import(int fd, const std::string& path, bool report_progress,
                                     const ImportFunction& import);

// `lightlab import-model`: serve_model_import with assimp on kImporterResultFd
// (scene/model_import_assimp.cpp).
[[noreturn]] void run_model_importer(const std::string& path, bool report_progress);

}  // namespace lightlab
