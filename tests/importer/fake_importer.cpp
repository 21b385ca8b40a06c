// Importers that misbehave on purpose, started by the CPU tests in place of
// LightLab (ModelOptions::importer_executable), so that the parent's real
// handling of an importer process that crashes, loops or needs too much
// memory is what the tests prove (tests/cpu/test_model_loader.cpp). One
// source, built once per behaviour (FAKE_IMPORTER_CRASH, FAKE_IMPORTER_LOOP,
// FAKE_IMPORTER_HOG_BYTES in CMakeLists.txt); each is started as
// `NAME import-model --model=PATH`.
#include "scene/importer_process.hpp"

#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstddef>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::string path;
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]).rfind("--model=", 0) == 0) path = std::string(argv[i]).substr(8);
#if defined(FAKE_IMPORTER_CRASH)
    std::signal(SIGSEGV, SIG_DFL);  // the sanitizers' handler would exit instead
    std::raise(SIGSEGV);
#elif defined(FAKE_IMPORTER_LOOP)
    std::atomic<unsigned long> spin{0};  // an observable side effect: the loop stays
    for (;;) spin.fetch_add(1, std::memory_order_relaxed);
#elif defined(FAKE_IMPORTER_HOG_BYTES)
    // The real importer's limits and replies (serve_model_import), with an
    // import that first fills this many bytes, then reads the file with assimp.
    lightlab::serve_model_import(lightlab::kImporterResultFd, path, false, [&](const lightlab::ModelOptions& options) {
        std::vector<std::uint8_t> hog(std::size_t(FAKE_IMPORTER_HOG_BYTES), 1);  // std::bad_alloc past the ceiling
        if (hog.back() != 1) std::abort();
        return lightlab::import_model_file(path, options);
    });
#endif
    return 3;
}
