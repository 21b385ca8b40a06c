// The shaders' header lines as text (see glsl_header.hpp).
#include "gpu/glsl_header.hpp"

#include <cctype>

namespace lightlab {

const std::string& glsl_header_text(bool es) {
    static const std::string desktop = "#version 330 core\n";
    // ES 3.00 has no default precision for floats in fragment shaders, nor
    // for the integer and shadow samplers; highp everywhere, as desktop GL.
    static const std::string es_header =
        "#version 300 es\n"
        "precision highp float;\n"
        "precision highp int;\n"
        "precision highp sampler2D;\n"
        "precision highp usampler2D;\n"
        "precision highp sampler2DShadow;\n"
        "precision highp samplerCube;\n";
    return es ? es_header : desktop;
}

namespace {

// The offset of the '#' of the #version directive; npos when none.
std::size_t version_directive_at(const std::string& source) {
    bool in_block = false;  // inside a /* */ comment carried over from an earlier line
    bool at_start = true;   // only blanks and comments so far on this line
    for (std::size_t i = 0; i < source.size(); ++i) {
        const char c = source[i];
        if (c == '\n') {
            at_start = true;
            continue;
        }
        if (in_block) {
            if (c == '*' && i + 1 < source.size() && source[i + 1] == '/') {
                in_block = false;
                ++i;
            }
            continue;
        }
        if (c == '/' && i + 1 < source.size() && source[i + 1] == '*') {
            in_block = true;
            ++i;
            continue;
        }
        if (c == '/' && i + 1 < source.size() && source[i + 1] == '/') {
            while (i + 1 < source.size() && source[i + 1] != '\n') ++i;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') continue;
        if (at_start && c == '#') {
            std::size_t j = i + 1;
            while (j < source.size() && (source[j] == ' ' || source[j] == '\t')) ++j;
            const std::size_t k = j + 7;  // after "version": not a longer word
            const bool word = k < source.size() &&
                              (std::isalnum(static_cast<unsigned char>(source[k])) || source[k] == '_');
            if (source.compare(j, 7, "version") == 0 && !word)
                return i;
        }
        at_start = false;
    }
    return std::string::npos;
}

}  // namespace

int glsl_version_line(const std::string& source) {
    const std::size_t at = version_directive_at(source);
    if (at == std::string::npos) return -1;
    int line = 0;
    for (std::size_t i = 0; i < at; ++i) line += source[i] == '\n';
    return line;
}

std::string replace_glsl_version(const std::string& source, const std::string& header) {
    const std::size_t begin = version_directive_at(source);
    if (begin == std::string::npos) return source;
    // From the '#' on: a comment that ends before it on its line stays whole.
    const std::size_t eol = source.find('\n', begin);
    std::string out = source;
    out.erase(begin, eol == std::string::npos ? std::string::npos : eol + 1 - begin);
    return header + out;
}

std::string without_uniform_initializers(const std::string& source) {
    std::string out;
    out.reserve(source.size());
    std::size_t i = 0;
    int depth = 0;
    bool line_comment = false, block_comment = false;
    auto word_at = [&](std::size_t at, const char* word) {
        const std::size_t n = std::char_traits<char>::length(word);
        auto is_name = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
        return source.compare(at, n, word) == 0 && (at == 0 || !is_name(source[at - 1])) &&
               (at + n >= source.size() || !is_name(source[at + n]));
    };
    while (i < source.size()) {
        const char c = source[i];
        if (line_comment) {
            line_comment = c != '\n';
        } else if (block_comment) {
            if (c == '*' && i + 1 < source.size() && source[i + 1] == '/') block_comment = false, out += "*/", i += 2;
            if (!block_comment) continue;
        } else if (c == '/' && i + 1 < source.size() && (source[i + 1] == '/' || source[i + 1] == '*')) {
            (source[i + 1] == '/' ? line_comment : block_comment) = true;
            out += source.substr(i, 2);
            i += 2;
            continue;
        } else if (c == '{' || c == '}') {
            depth += c == '{' ? 1 : -1;
        } else if (depth == 0 && word_at(i, "uniform")) {
            // The declaration up to its ';': what follows a top-level '='
            // goes, but its newlines stay (lines keep their numbers).
            const std::size_t end = source.find(';', i);
            const std::size_t eq = source.find('=', i);
            if (end != std::string::npos && eq != std::string::npos && eq < end) {
                out += source.substr(i, eq - i);
                while (!out.empty() && (out.back() == ' ' || out.back() == '\t')) out.pop_back();
                for (std::size_t k = eq; k < end; ++k)
                    if (source[k] == '\n') out += '\n';
                i = end;
                continue;
            }
        }
        out += c;
        ++i;
    }
    return out;
}

}  // namespace lightlab
