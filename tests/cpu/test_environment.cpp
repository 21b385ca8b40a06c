// Every test runs in the test environment (LIGHTLAB_TEST_ENV in
// CMakeLists.txt): a home and caches in the build tree, so no test reads or
// writes the user's cache or settings. The command-line and window scripts
// check the same in tests/cli/cli_lib.bash.
#include "scene/embedded_texture.hpp"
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

bool below(const std::string& path, const std::string& folder) { return path.rfind(folder + "/", 0) == 0; }

TEST(TestEnvironment, HomeAndCachesAreInTheBuildTree) {
    const std::string build = LIGHTLAB_BUILD_DIR;
    EXPECT_EQ(env("HOME"), build + "/test-home") << "run the tests through ctest";
    EXPECT_EQ(env("XDG_CACHE_HOME"), build + "/test-cache");
    EXPECT_TRUE(below(env("XDG_CONFIG_HOME"), build)) << env("XDG_CONFIG_HOME");
    EXPECT_TRUE(below(mesh_cache_dir(), build)) << mesh_cache_dir();
}

}  // namespace
}  // namespace lightlab
