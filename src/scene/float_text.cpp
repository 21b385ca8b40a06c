// Shortest float text (see float_text.hpp).
#include "scene/float_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lightlab {

std::string float_text(float f) {
    char buf[32];
#ifdef __EMSCRIPTEN__
    // emscripten's libc++ (LLVM 14) has no floating-point to_chars: the
    // fewest %g digits that read back as the same float.
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, double(f));
        if (std::strtof(buf, nullptr) == f || std::isnan(f)) break;
    }
    return buf;
#else
    auto r = std::to_chars(buf, buf + sizeof buf, f);
    return std::string(buf, r.ptr);
#endif
}

}  // namespace lightlab
