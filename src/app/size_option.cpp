// WxH size options (see size_option.hpp): the parser and its CLI11 check,
// apart from the command line (app/cli.cpp) so that headless commands and
// tests use them without the window.
#include "app/size_option.hpp"

#include "app/cli.hpp"

#include <cctype>
#include <stdexcept>
#include <string>

namespace lightlab {

namespace {

constexpr int kMaxSide = 16384;

}  // namespace

CLI::Validator size_validator() {
    return CLI::Validator(
        [](std::string& v) -> std::string {
            try {
                parse_size(v);
                return "";
            } catch (const std::invalid_argument& e) {
                return e.what();
            }
        },
        "WxH");
}

std::pair<int, int> parse_size(const std::string& text) {
    auto x = text.find('x');
    auto bad = [&] {
        return std::invalid_argument("expected a size WxH with 1 <= W, H <= " + std::to_string(kMaxSide) +
                                     ", got \"" + text + "\"");
    };
    if (x == std::string::npos || x == 0 || x + 1 >= text.size()) throw bad();
    for (std::size_t i = 0; i < text.size(); ++i)
        if (i != x && !std::isdigit(static_cast<unsigned char>(text[i]))) throw bad();
    if (x > 6 || text.size() - x - 1 > 6) throw bad();
    int w = std::stoi(text.substr(0, x)), h = std::stoi(text.substr(x + 1));
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide) throw bad();
    return {w, h};
}

}  // namespace lightlab
