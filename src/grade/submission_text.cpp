// Text for the submissions' notes and work folders (see
// submission_text.hpp): UTF-8 decoded by hand so that a hostile name's
// invalid bytes and control characters are seen, never passed on.
#include "grade/submission_text.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

namespace lightlab::grade_detail {

namespace {

// The code point of the UTF-8 sequence at s[i], advancing i past it; none
// (i advanced by one byte) for an invalid sequence.
std::optional<char32_t> next_code_point(std::string_view s, std::size_t& i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    int extra = 0;
    char32_t cp = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the second byte's range (overlongs, surrogates, > U+10FFFF out)
    if (c < 0x80) {
        ++i;
        return c;
    } else if (c >= 0xC2 && c <= 0xDF) {
        extra = 1, cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
        extra = 2, cp = c & 0x0F;
        if (c == 0xE0) lo = 0xA0;
        if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        extra = 3, cp = c & 0x07;
        if (c == 0xF0) lo = 0x90;
        if (c == 0xF4) hi = 0x8F;
    } else {
        ++i;
        return std::nullopt;
    }
    if (i + std::size_t(extra) >= s.size() || byte(i + 1) < lo || byte(i + 1) > hi) {
        ++i;
        return std::nullopt;
    }
    for (int k = 1; k <= extra; ++k) {
        const unsigned char b = byte(i + std::size_t(k));
        if ((b & 0xC0) != 0x80) {
            ++i;
            return std::nullopt;
        }
        cp = (cp << 6) | (b & 0x3F);
    }
    i += std::size_t(extra) + 1;
    return cp;
}

bool is_control(char32_t cp) { return cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0); }

// The ASCII letter of a Latin letter with a diacritic ("á" -> 'a', "ő" ->
// 'o'), for the work folder's names; 0 for anything else.
char ascii_letter(char32_t cp) {
    static constexpr std::string_view latin1 =  // U+00C0..U+00FF
        "AAAAAAACEEEEIIIIDNOOOOO_OUUUUYTsaaaaaaaceeeeiiiidnooooo_ouuuuyty";
    static constexpr std::string_view extended_a =  // U+0100..U+017F
        "AaAaAaCcCcCcCcDdDdEeEeEeEeEeGgGgGgGgHhHhIiIiIiIiIiIiJjKkkLlLlLlL"
        "lLlNnNnNnnNnOoOoOoOoRrRrRrSsSsSsSsTtTtTtUuUuUuUuUuUuWwYyYZzZzZzs";
    if (cp >= 0xC0 && cp <= 0xFF) return latin1[cp - 0xC0];
    if (cp >= 0x100 && cp <= 0x17F) return extended_a[cp - 0x100];
    return 0;
}

}  // namespace

std::string lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return s;
}

bool ends_with(const std::string& s, std::string_view tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string printable(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t start = i;
        const std::optional<char32_t> cp = next_code_point(s, i);
        if (!cp || is_control(*cp))
            out += '?';
        else
            out.append(s.substr(start, i - start));
    }
    return out;
}

bool has_control(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::optional<char32_t> cp = next_code_point(s, i);
        if (cp && is_control(*cp)) return true;
    }
    return false;
}

std::string ascii_safe(std::string_view s, std::size_t most) {
    std::string out;
    for (std::size_t i = 0; i < s.size() && out.size() < most;) {
        const std::optional<char32_t> cp = next_code_point(s, i);
        char c = 0;
        if (cp && *cp < 0x80 && std::isalnum(static_cast<unsigned char>(*cp)))
            c = char(*cp);
        else if (cp)
            c = ascii_letter(*cp);
        if (c == 0 || c == '_') {
            if (!out.empty() && out.back() != '_') out += '_';
        } else {
            out += c;
        }
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out.empty() ? "student" : out;
}

std::string join(const std::vector<std::string>& parts, std::size_t from, std::string_view sep) {
    std::string out;
    for (std::size_t i = from; i < parts.size(); ++i) {
        if (i > from) out += sep;
        out += parts[i];
    }
    return out;
}

std::string listed(const std::vector<std::string>& items, std::size_t most) {
    std::vector<std::string> shown(items.begin(), items.begin() + std::ptrdiff_t(std::min(most, items.size())));
    std::string out = join(shown, 0, ", ");
    if (items.size() > most) out += ", ... (" + std::to_string(items.size() - most) + " more)";
    return out;
}

std::string size_text(std::uint64_t bytes) {
    if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
    if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
    return std::to_string(bytes) + " bytes";
}

}  // namespace lightlab::grade_detail
