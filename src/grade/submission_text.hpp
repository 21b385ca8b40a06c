// Text for the submissions' notes and work folders, inside grade/ only:
// names from a hostile archive made printable for a note, or plain ASCII
// for a folder's name; lists and sizes as the notes write them.
// See also grade/submissions.hpp (the public API).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::grade_detail {

std::string lower(std::string s);  // ASCII letters only: names compare as the zip tools write them
bool ends_with(const std::string& s, std::string_view tail);

// A name as it may go into a note, a report or JSON: one line of valid
// UTF-8 (control characters and invalid bytes become '?').
std::string printable(std::string_view s);
// A control character (C0, DEL, C1) among the valid UTF-8 of `s`.
bool has_control(std::string_view s);

// Letters and digits, accents dropped, anything else one '_'; at most
// `most` characters. Never empty, never '.' or '/'.
std::string ascii_safe(std::string_view s, std::size_t most);

std::string join(const std::vector<std::string>& parts, std::size_t from = 0, std::string_view sep = "/");
// "a, b, c", shortened after `most`: "a, b, ... (12 more)".
std::string listed(const std::vector<std::string>& items, std::size_t most = 10);
// "64 MiB", "32 KiB", "1000 bytes": a limit as the teacher set it.
std::string size_text(std::uint64_t bytes);

}  // namespace lightlab::grade_detail
