// The CLI11 check for WxH size options (render --size, grid --cell,
// --window-size, bench --size), shared by every command that has one.
#pragma once

#include <CLI/CLI.hpp>

namespace lightlab {

// Accepts what parse_size() (app/cli.hpp) accepts; its message otherwise.
CLI::Validator size_validator();

}  // namespace lightlab
