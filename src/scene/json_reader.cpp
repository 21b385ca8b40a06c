// The JSON reader with key paths and line/column (see json_reader.hpp).
#include "scene/json_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

namespace lightlab::json_reader {

namespace {

bool is_identifier(std::string_view key) {
    if (key.empty() || key.size() > 64) return false;
    if (std::isdigit(static_cast<unsigned char>(key[0]))) return false;
    return std::all_of(key.begin(), key.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
}

}  // namespace

// ---------------------------------------------------------------------------
// Message pieces
// ---------------------------------------------------------------------------

std::string shorten(std::string s, std::size_t max) {
    if (s.size() <= max) return s;
    std::size_t cut = max;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    s.resize(cut);
    return s + "...";
}

std::string got(const json& v) {
    return shorten(v.dump(-1, ' ', false, json::error_handler_t::replace), 48);
}

std::string child(const std::string& path, std::string_view key) {
    if (is_identifier(key)) return path.empty() ? std::string(key) : path + "." + std::string(key);
    return path + "[" + got(json(std::string(key))) + "]";
}

std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}

std::string line_column(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1, line_start = 0;
    for (std::size_t i = 0; i < offset; ++i)
        if (text[i] == '\n') ++line, line_start = i + 1;
    std::size_t column = 1;
    for (std::size_t i = line_start; i < offset; ++i)
        if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

void Warnings::add(const std::string& path, const std::string& what) {
    if (!first_) first_ = Problem{path, what};
    if (lines_.size() < max_warnings) lines_.push_back(name_ + ": " + path + ": " + what);
    else ++hidden_;
}

std::vector<std::string> Warnings::take() {
    if (hidden_ > 0) lines_.push_back(name_ + ": " + std::to_string(hidden_) + " more warnings not shown");
    return std::move(lines_);
}

namespace {

// nlohmann's what() is "[json.exception.parse_error.101] parse error at
// line 1, column 2: syntax error ..."; keep only the problem itself.
std::string clean_parse_message(const std::string& what) {
    std::string s = what;
    if (s.rfind("[json.exception.", 0) == 0) {
        std::size_t close = s.find("] ");
        if (close != std::string::npos) s.erase(0, close + 2);
    }
    if (s.rfind("parse error", 0) == 0) {
        std::size_t colon = s.find(": ");
        if (colon != std::string::npos) s.erase(0, colon + 2);
    }
    return s;
}

// Offset of the first bracket nested deeper than max_depth, or npos. Only
// called once the parser has stopped there, so the text before it is valid
// JSON and the string tracking is exact.
std::size_t find_too_deep(std::string_view text) {
    bool in_string = false, escaped = false;
    std::size_t depth = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_depth) return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::string::npos;
}

// ---------------------------------------------------------------------------
// Parsing: a SAX handler that builds the DOM so that it can bound the
// nesting depth, warn about duplicate keys with their path, and learn where
// a syntax error is (nlohmann reports number overflow, e.g. 1e999, without a
// position otherwise).
// ---------------------------------------------------------------------------

class DomBuilder {
public:
    DomBuilder(json& root, Warnings& warnings) : root_(root), warnings_(warnings) {}

    bool null() { return put(nullptr); }
    bool boolean(bool b) { return put(b); }
    bool number_integer(json::number_integer_t v) { return put(v); }
    bool number_unsigned(json::number_unsigned_t v) { return put(v); }
    bool number_float(json::number_float_t v, const json::string_t&) { return put(v); }
    bool string(json::string_t& s) { return put(std::move(s)); }
    bool binary(json::binary_t&) { return false; }  // JSON text has none

    bool start_object(std::size_t) { return open(json::object()); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(json::string_t& k) {
        Frame& top = stack_.back();
        if (top.value->contains(k))
            warnings_.add(child(path_of_top(), k), "duplicate key (the last one is used)");
        top.key = std::move(k);
        return true;
    }

    bool parse_error(std::size_t position, const std::string& last_token, const json::exception& e) {
        error_message = clean_parse_message(e.what());
        if (e.id == 406) {
            // Number overflow: the token is exactly the number; point at its start.
            error_offset = position >= last_token.size() ? position - last_token.size() : 0;
            return false;
        }
        error_offset = position > 0 ? position - 1 : 0;  // the last character read
        // Drop "; last read: '...'": it holds everything since the previous
        // token (e.g. '1,<U+000A>  x'), possibly a megabyte-long string.
        std::string quoted = "; last read: '" + last_token + "'";
        std::size_t at = error_message.find(quoted);
        if (at != std::string::npos) error_message.erase(at, quoted.size());
        error_message = shorten(error_message, 200);
        return false;
    }

    bool too_deep = false;
    std::size_t error_offset = 0;
    std::string error_message;

private:
    struct Frame {
        json* value;      // stays valid: nothing is added to a parent while a child is open
        std::string key;  // objects: the member being read
    };

    // Stores a value where the parser is; returns where it went.
    json* place(json&& v) {
        if (stack_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& top = stack_.back();
        if (top.value->is_array()) {
            top.value->push_back(std::move(v));
            return &top.value->back();
        }
        json& slot = (*top.value)[top.key];  // a duplicate key replaces the earlier value
        slot = std::move(v);
        return &slot;
    }

    bool put(json&& v) {
        place(std::move(v));
        return true;
    }

    bool open(json&& container) {
        if (stack_.size() >= max_depth) {
            too_deep = true;
            return false;
        }
        stack_.push_back({place(std::move(container)), {}});
        return true;
    }

    bool close() {
        stack_.pop_back();
        return true;
    }

    // Built only for a warning, so deep paths cost nothing otherwise.
    std::string path_of_top() const {
        std::string path;
        for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {
            const Frame& f = stack_[i];
            path = f.value->is_array() ? index(path, f.value->size() - 1) : child(path, f.key);
        }
        return path;
    }

    json& root_;
    Warnings& warnings_;
    std::vector<Frame> stack_;
};

}  // namespace

json parse_json(std::string_view text, Warnings& warnings) {
    if (text.size() > max_text_bytes) fail("", "too large (more than 64 MiB)");
    json root;
    DomBuilder builder(root, warnings);
    if (json::sax_parse(text.begin(), text.end(), &builder, json::input_format_t::json, true, false))
        return root;
    if (builder.too_deep)
        fail(line_column(text, find_too_deep(text)),
             "nesting deeper than " + std::to_string(max_depth) + " levels");
    fail(line_column(text, builder.error_offset), builder.error_message);
}

// ---------------------------------------------------------------------------
// Values
// ---------------------------------------------------------------------------

const json* find(const json& object, std::string_view key) {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

const json& expect_object(const json& v, const std::string& path) {
    if (!v.is_object()) fail(path, "expected an object, got " + got(v));
    return v;
}

const json& expect_array(const json& v, const std::string& path) {
    if (!v.is_array()) fail(path, "expected an array, got " + got(v));
    return v;
}

void warn_unknown(const json& object, const std::string& path, Warnings& warnings,
                  std::initializer_list<std::string_view> known,
                  std::span<const std::string_view> also_known) {
    for (const auto& item : object.items()) {
        const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture those
        auto is = [&](std::string_view k) { return k == key; };
        if (std::none_of(known.begin(), known.end(), is) &&
            std::none_of(also_known.begin(), also_known.end(), is))
            warnings.add(child(path, key), "unknown key (ignored)");
    }
}

float read_float(const json& v, const std::string& path, const std::string& expected) {
    if (!v.is_number()) fail(path, "expected " + expected + ", got " + got(v));
    double d = v.get<double>();
    // Up to half a float ulp beyond FLT_MAX still rounds to FLT_MAX (its
    // shortest text, 3.4028235e+38, is such a number); beyond that, inf.
    constexpr double float_limit = 0x1.ffffffp+127;
    if (!(std::abs(d) < float_limit))
        fail(path, "expected a number between -3.4e38 and 3.4e38, got " + got(v));
    return static_cast<float>(d);
}

// Checked after the conversion to float, so 1e-50 (0 as a float) is not > 0.
float read_positive(const json& v, const std::string& path) {
    float x = read_float(v, path, "a number > 0");
    if (!(x > 0.0f)) fail(path, "expected a number > 0, got " + got(v));
    return x;
}

float read_non_negative(const json& v, const std::string& path) {
    float x = read_float(v, path, "a number >= 0");
    if (!(x >= 0.0f)) fail(path, "expected a number >= 0, got " + got(v));
    return x;
}

int read_int(const json& v, const std::string& path, int min, int limit) {
    std::string expected = "an integer >= " + std::to_string(min);
    if (!v.is_number()) fail(path, "expected " + expected + ", got " + got(v));
    double d = v.get<double>();
    if (!std::isfinite(d) || std::floor(d) != d || d < min)
        fail(path, "expected " + expected + ", got " + got(v));
    if (d > limit) fail(path, "expected an integer <= " + std::to_string(limit) + ", got " + got(v));
    return static_cast<int>(d);
}

bool read_bool(const json& v, const std::string& path) {
    if (!v.is_boolean()) fail(path, "expected true or false, got " + got(v));
    return v.get<bool>();
}

std::string read_string(const json& v, const std::string& path) {
    if (!v.is_string()) fail(path, "expected a string, got " + got(v));
    return v.get<std::string>();
}

}  // namespace lightlab::json_reader
