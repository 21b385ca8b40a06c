// Screenshot names (see screenshot_name.hpp).
#include "app/screenshot_name.hpp"

#include <ctime>
#include <filesystem>

namespace lightlab {

std::string screenshot_name() {
    namespace fs = std::filesystem;
    std::time_t t = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
    std::string base = std::string("lightlab-") + stamp;
    std::string name = base + ".png";
    for (int i = 2; fs::exists(name); ++i) name = base + "-" + std::to_string(i) + ".png";
    return fs::absolute(name).string();
}

}  // namespace lightlab
