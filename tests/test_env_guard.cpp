// Linked into test_cpu and test_gl: a GoogleTest binary run by hand outside
// the test environment (LIGHTLAB_TEST_ENV in CMakeLists.txt, which ctest
// and the scripts put in front of it through test-env.sh) stops at once.
// Without LIGHTLAB_IMPORTER the model importer would be /proc/self/exe
// (scene/importer_process.cpp), that is this test binary, which would run
// the whole suite again for each model it was asked to import, and so on
// without end; and without the test home its caches would land in the
// user's.
#include <cstdio>
#include <cstdlib>

namespace {

bool set(const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
}

const bool kInTestEnvironment = [] {
    if (set("LIGHTLAB_IMPORTER") && set("LIGHTLAB_TEST_HOME")) return true;
    std::fprintf(stderr,
                 "not in the test environment (LIGHTLAB_IMPORTER, LIGHTLAB_TEST_HOME unset): run the tests "
                 "through ctest, or as BUILD/test-env.sh BUILD/test_cpu (or test_gl) [--gtest_filter=...]\n");
    std::exit(2);
}();

}  // namespace
