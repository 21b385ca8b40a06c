// Loops guarded (see loop_guard.hpp).
#include "exercise/loop_guard.hpp"

#include <cctype>
#include <regex>
#include <vector>

namespace lightlab {

namespace {

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The index just past a comment starting at i, or i when none starts there.
std::size_t skip_comment(const std::string& s, std::size_t i) {
    if (s.compare(i, 2, "//") == 0) {
        std::size_t e = s.find('\n', i);
        return e == std::string::npos ? s.size() : e;
    }
    if (s.compare(i, 2, "/*") == 0) {
        std::size_t e = s.find("*/", i + 2);
        return e == std::string::npos ? s.size() : e + 2;
    }
    return i;
}

// The ')' matching the '(' at `open`, skipping comments; npos when none.
std::size_t matching_paren(const std::string& s, std::size_t open) {
    int depth = 0;
    for (std::size_t i = open; i < s.size();) {
        std::size_t after = skip_comment(s, i);
        if (after != i) {
            i = after;
            continue;
        }
        if (s[i] == '(') ++depth;
        if (s[i] == ')' && --depth == 0) return i;
        ++i;
    }
    return std::string::npos;
}

bool blank(const std::string& s) {
    for (char c : s)
        if (!std::isspace(static_cast<unsigned char>(c))) return false;
    return true;
}

// A for loop's "init; cond; step" with the condition guarded.
std::string guard_for_header(const std::string& inside) {
    std::vector<std::size_t> semicolons;
    int depth = 0;
    for (std::size_t i = 0; i < inside.size(); ++i) {
        if (inside[i] == '(') ++depth;
        if (inside[i] == ')') --depth;
        if (inside[i] == ';' && depth == 0) semicolons.push_back(i);
    }
    if (semicolons.size() != 2) return inside;  // not a for header GLSL would take: left to the compiler
    const std::string cond = inside.substr(semicolons[0] + 1, semicolons[1] - semicolons[0] - 1);
    const std::string guarded = blank(cond) ? " lightlab_loop_guard()" : " (" + cond + ") && lightlab_loop_guard()";
    return inside.substr(0, semicolons[0] + 1) + guarded + inside.substr(semicolons[1]);
}

}  // namespace

std::optional<std::string> guard_loops(const std::string& source, int limit, const std::string& when_capped) {
    std::string out;
    out.reserve(source.size() + 512);
    for (std::size_t i = 0; i < source.size();) {
        std::size_t after = skip_comment(source, i);
        if (after != i) {
            out.append(source, i, after - i);
            i = after;
            continue;
        }
        if (!ident_char(source[i])) {
            out += source[i++];
            continue;
        }
        std::size_t end = i;
        while (end < source.size() && ident_char(source[end])) ++end;
        const std::string word = source.substr(i, end - i);
        out += word;
        i = end;
        if (word != "for" && word != "while") continue;
        std::size_t open = i;  // the '(' after the keyword, past spaces and comments
        for (;;) {
            std::size_t c = skip_comment(source, open);
            if (c != open) open = c;
            else if (open < source.size() && std::isspace(static_cast<unsigned char>(source[open]))) ++open;
            else break;
        }
        if (open >= source.size() || source[open] != '(') continue;
        const std::size_t close = matching_paren(source, open);
        if (close == std::string::npos) continue;  // unbalanced: the compiler says so
        const std::string inside = source.substr(open + 1, close - open - 1);
        out.append(source, i, open - i);
        out += "(" + (word == "for" ? guard_for_header(inside) : "(" + inside + ") && lightlab_loop_guard()") + ")";
        i = close + 1;
    }

    std::smatch m;
    static const std::regex main_decl(R"(\bvoid\s+main\s*\()");
    if (!std::regex_search(out, m, main_decl)) return std::nullopt;
    const std::size_t name_at = out.find("main", std::size_t(m.position(0)));
    out.replace(name_at, 4, "lightlab_student_main");

    const std::string guard = "int lightlab_loop_count = 0;\n"
                              "bool lightlab_loop_capped = false;\n"
                              "bool lightlab_loop_guard() {\n"
                              "    lightlab_loop_count += 1;\n"
                              "    if (lightlab_loop_count > " + std::to_string(limit) + ") {\n"
                              "        lightlab_loop_capped = true;\n"
                              "        return false;\n"
                              "    }\n"
                              "    return true;\n"
                              "}\n";
    // After the #version line (which must come first), else at the top.
    std::size_t at = 0;
    if (std::size_t v = out.find("#version"); v != std::string::npos) {
        std::size_t eol = out.find('\n', v);
        at = eol == std::string::npos ? out.size() : eol + 1;
    }
    out.insert(at, guard);
    out += "\nvoid main() {\n    lightlab_student_main();\n    if (lightlab_loop_capped) {\n        " + when_capped +
           "\n    }\n}\n";
    return out;
}

std::string fragment_output_name(const std::string& source) {
    static const std::regex out_decl(R"((?:^|[;\s)])out\s+(?:(?:highp|mediump|lowp)\s+)?vec4\s+([A-Za-z_]\w*)\s*;)");
    std::string name;
    for (auto it = std::sregex_iterator(source.begin(), source.end(), out_decl); it != std::sregex_iterator(); ++it) {
        if (!name.empty()) return "";  // more than one: not this exercise's shape
        name = (*it)[1];
    }
    return name;
}

bool shows_capped_loop(const Image& image) {
    if (image.channels < 3) return false;
    for (std::size_t i = 0; i + 2 < image.pixels.size(); i += std::size_t(image.channels))
        if (image.pixels[i] == 255 && image.pixels[i + 1] == 0 && image.pixels[i + 2] == 255) return true;
    return false;
}

}  // namespace lightlab
