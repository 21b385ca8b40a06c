// The text hygiene of the grading outputs (declared in grade/output_text.hpp):
// every text a student controls (names, folders, file paths, compile logs)
// made valid UTF-8 and escaped for the XML, HTML or CSV it goes into.
#include "grade/output_text.hpp"

namespace lightlab::output_text {

namespace {

// Valid UTF-8: invalid bytes replaced by U+FFFD.
std::string valid_utf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t at = 0; at < text.size();) append_utf8(out, next_code_point(text, at));
    return out;
}

// RFC 4180: quoted when it holds a comma, a quote or a line break, quotes doubled.
std::string csv_field(std::string_view text) {
    const std::string clean = valid_utf8(text);
    if (clean.find_first_of(",\"\r\n") == std::string::npos) return clean;
    std::string out = "\"";
    for (char c : clean) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

char32_t next_code_point(std::string_view text, std::size_t& at) {
    const unsigned char c = static_cast<unsigned char>(text[at]);
    if (c < 0x80) return ++at, c;
    std::size_t length = 0;
    char32_t cp = 0, least = 0;
    if ((c & 0xE0) == 0xC0) length = 2, cp = c & 0x1F, least = 0x80;
    else if ((c & 0xF0) == 0xE0) length = 3, cp = c & 0x0F, least = 0x800;
    else if ((c & 0xF8) == 0xF0) length = 4, cp = c & 0x07, least = 0x10000;
    else return ++at, 0xFFFD;
    if (text.size() - at < length) return ++at, 0xFFFD;
    for (std::size_t i = 1; i < length; ++i) {
        const unsigned char d = static_cast<unsigned char>(text[at + i]);
        if ((d & 0xC0) != 0x80) return ++at, 0xFFFD;
        cp = (cp << 6) | (d & 0x3F);
    }
    if (cp < least || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return ++at, 0xFFFD;
    at += length;
    return cp;
}

void append_utf8(std::string& out, char32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

bool markup_forbidden(char32_t cp) {
    return (cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r') || (cp >= 0x7F && cp <= 0x9F) || cp == 0xFFFE ||
           cp == 0xFFFF;
}

std::string escape_markup(std::string_view text, bool attribute) {
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (std::size_t at = 0; at < text.size();) {
        const char32_t cp = next_code_point(text, at);
        if (markup_forbidden(cp)) continue;
        switch (cp) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            case '\t': out += attribute ? "&#9;" : "\t"; break;
            case '\n': out += attribute ? "&#10;" : "\n"; break;
            case '\r': out += attribute ? "&#13;" : "\r"; break;
            default: append_utf8(out, cp);
        }
    }
    return out;
}

std::string spreadsheet_safe(const std::string& text) {
    if (!text.empty() && std::string_view("=+-@\t\r").find(text[0]) != std::string_view::npos) return "'" + text;
    return text;
}

std::string csv_row(const std::vector<std::string>& fields) {
    std::string line;
    for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csv_field(fields[i]);
    return line + "\r\n";
}

}  // namespace lightlab::output_text
