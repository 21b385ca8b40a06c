// Every test runs in the test environment (LIGHTLAB_TEST_ENV in
// CMakeLists.txt): a home and caches in the build tree, so no test reads or
// writes the user's cache or settings. The command-line and window scripts
// check the same in tests/cli/cli_lib.bash.
#include "scene/embedded_texture.hpp"
#include "scene/importer_process.hpp"
#include "scene/mesh_cache.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace lightlab {
namespace {

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

std::string build_dir_file(const std::string& name) { return std::string(LIGHTLAB_BUILD_DIR) + "/" + name; }

bool below(const std::string& path, const std::string& folder) { return path.rfind(folder + "/", 0) == 0; }

TEST(TestEnvironment, HomeAndCachesAreInTheBuildTree) {
    const std::string build = LIGHTLAB_BUILD_DIR;
    EXPECT_EQ(env("HOME"), build + "/test-home") << "run the tests through ctest";
    EXPECT_EQ(env("XDG_CACHE_HOME"), build + "/test-cache");
    EXPECT_TRUE(below(env("XDG_CONFIG_HOME"), build)) << env("XDG_CONFIG_HOME");
    EXPECT_TRUE(below(mesh_cache_dir(), build)) << mesh_cache_dir();
}

// This binary is not LightLab: the model importer process is started from
// the LightLab the environment names (scene/importer_process.hpp).
TEST(TestEnvironment, TheModelImporterIsLightLab) {
    EXPECT_EQ(default_importer_executable(), build_dir_file("lightlab")) << "run the tests through ctest";
}

}  // namespace
}  // namespace lightlab
