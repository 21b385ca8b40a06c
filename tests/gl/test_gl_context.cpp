// The headless context's teardown helpers (src/platform/driver_pin.hpp).
#include <link.h>

#include <cstring>
#include <string>

#include "gl_test_support.hpp"
#include "platform/driver_pin.hpp"

using namespace lightlab;
using namespace lightlab::test;

namespace {
// The loaded objects whose file name contains `part`.
int loaded_objects_named(const char* part) {
    struct Q {
        const char* part;
        int n;
    } q{part, 0};
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) {
            auto* query = static_cast<Q*>(data);
            if (info->dlpi_name && std::strstr(info->dlpi_name, query->part)) ++query->n;
            return 0;
        },
        &q);
    return q.n;
}
}  // namespace

class GlContext : public GlTest {};

TEST_F(GlContext, PinFindsTheLoadedMesaDriver) {
    // make test-asan relies on it: were Mesa's files renamed, nothing would
    // be pinned, the teardown would unload the driver and LeakSanitizer
    // would report its allocations at addresses no suppression names.
    if (context().renderer().find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not Mesa's llvmpipe";
    int drivers = loaded_objects_named("_dri.so") + loaded_objects_named("libgallium");
    ASSERT_GE(drivers, 1) << "the context is current, so its driver is mapped";
    EXPECT_GE(pin_gl_driver(), drivers) << "every driver object is pinned (and libLLVM with it)";
    EXPECT_EQ(pin_gl_driver(), pin_gl_driver()) << "pinning twice changes nothing";
}
