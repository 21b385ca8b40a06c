// See driver_pin.hpp.
#include "platform/driver_pin.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstring>
#include <string>
#include <vector>

namespace lightlab {

namespace {

bool is_driver_object(const char* path) {
    const char* base = std::strrchr(path, '/');
    base = base ? base + 1 : path;
    return std::strstr(base, "_dri.so") || std::strncmp(base, "libgallium", 10) == 0 ||
           std::strncmp(base, "libLLVM", 7) == 0;
}

}  // namespace

int pin_gl_driver() {
    std::vector<std::string> paths;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) {
            if (info->dlpi_name && *info->dlpi_name && is_driver_object(info->dlpi_name))
                static_cast<std::vector<std::string>*>(data)->emplace_back(info->dlpi_name);
            return 0;
        },
        &paths);
    int pinned = 0;
    for (const std::string& p : paths) {
        // RTLD_NOLOAD: only an object already mapped; RTLD_NODELETE makes the
        // loader ignore the driver's own dlclose later. The handle's extra
        // reference is never dropped, on purpose.
        if (dlopen(p.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE)) ++pinned;
    }
    return pinned;
}

}  // namespace lightlab
