// A JSON reader that reports every problem as one line with where it is:
// a key path (`objects[1].material.shininess`) for a value, "line L,
// column C" for a syntax error. It parses through a SAX handler that builds
// the DOM, so it bounds the nesting depth, warns about duplicate keys with
// their path and places number overflows (1e999). Nothing here knows the
// scene's schema: scene_file.cpp reads its keys with these functions.
// See also tests/cpu/test_scene_file.cpp, which pins the messages.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::json_reader {

using json = nlohmann::json;

// Limits, documented in docs/scene-format.md.
constexpr std::size_t max_text_bytes = 64u << 20;  // 64 MiB
constexpr std::size_t max_depth = 64;              // nested arrays/objects
constexpr std::size_t max_warnings = 100;          // more are counted, not listed

// A problem at `where` (a JSON path, "line L, column C", or empty); the
// caller prefixes the file name.
struct Problem {
    std::string where;
    std::string what;
};

[[noreturn]] inline void fail(const std::string& where, const std::string& what) { throw Problem{where, what}; }

// --- Message pieces ---

// Cut to at most `max` bytes on a UTF-8 character boundary.
std::string shorten(std::string s, std::size_t max);
// The value as the user wrote it, compact and escaped (so always one line).
std::string got(const json& v);
// Path of a member: `camera.eye`, or `objects[0]["odd key"]` for keys that
// are not plain names (dots, spaces, control characters...).
std::string child(const std::string& path, std::string_view key);
std::string index(const std::string& path, std::size_t i);
// 1-based line and column (in characters, not bytes) of byte `offset`.
std::string line_column(std::string_view text, std::size_t offset);

// Warnings of one file, "<name>: <path>: <what>"; past max_warnings they
// are counted in a last line.
class Warnings {
public:
    explicit Warnings(std::string name) : name_(std::move(name)) {}
    void add(const std::string& path, const std::string& what);
    std::vector<std::string> take();
    // The first warning as added, path and text apart (a reader that makes
    // warnings errors, exercise/exercise.cpp, reports it at its own path).
    const std::optional<Problem>& first() const { return first_; }

private:
    std::string name_;
    std::vector<std::string> lines_;
    std::size_t hidden_ = 0;
    std::optional<Problem> first_;
};

// Parse JSON text (at most max_text_bytes, nested at most max_depth deep).
// Duplicate keys are warnings (the last one is used). Throws Problem.
json parse_json(std::string_view text, Warnings& warnings);

// --- Values: each reader names the path of the value it rejects and what
// it expected ---

const json* find(const json& object, std::string_view key);  // nullptr when absent
const json& expect_object(const json& v, const std::string& path);
const json& expect_array(const json& v, const std::string& path);
// A warning for each key that is neither in `known` nor in `also_known`.
void warn_unknown(const json& object, const std::string& path, Warnings& warnings,
                  std::initializer_list<std::string_view> known,
                  std::span<const std::string_view> also_known = {});
// Any number that fits a float; `expected` words the rejection of a
// non-number (e.g. "a number > 0").
float read_float(const json& v, const std::string& path, const std::string& expected);
float read_positive(const json& v, const std::string& path);      // > 0 as a float
float read_non_negative(const json& v, const std::string& path);  // >= 0
// A whole number (3 and 3.0 alike) >= min; `limit` bounds allocations.
int read_int(const json& v, const std::string& path, int min, int limit);
bool read_bool(const json& v, const std::string& path);
std::string read_string(const json& v, const std::string& path);

}  // namespace lightlab::json_reader
