// The drivers' logs as file:line messages (see shader_log.hpp).
#include "exercise/shader_log.hpp"

#include <cctype>
#include <regex>
#include <sstream>

namespace lightlab {

namespace {

// The log's lines, without their CR and without blank ones.
std::vector<std::string> log_lines(const std::string& log) {
    std::vector<std::string> lines;
    std::istringstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
    }
    return lines;
}

bool starts_with_severity(const std::string& s) {
    std::string head;
    for (std::size_t i = 0; i < s.size() && i < 7; ++i) head += char(std::tolower(static_cast<unsigned char>(s[i])));
    return head.rfind("error", 0) == 0 || head.rfind("warning", 0) == 0;
}

}  // namespace

std::optional<LogPosition> parse_log_position(const std::string& line) {
    static const std::regex mesa_re(R"(^\s*(\d+):(\d+)\(\d+\):\s*(.*)$)");
    static const std::regex nvidia_re(R"(^\s*(\d+)\((\d+)\)\s*:\s*(.*)$)");
    // ANGLE, AMD, Intel (and Apple): the severity, then source:line.
    static const std::regex severity_re(R"(^\s*(ERROR|WARNING|error|warning):\s*(\d+):(\d+):\s*(.*)$)");
    std::smatch m;
    if (std::regex_match(line, m, mesa_re) || std::regex_match(line, m, nvidia_re))
        return LogPosition{std::stoi(m[1].str()), std::stoi(m[2].str()), m[3].str()};
    if (std::regex_match(line, m, severity_re)) {
        std::string message = m[4].str();
        // AMD repeats the severity ("ERROR: 0:49: error(#132) ..."); ANGLE and Intel do not.
        if (!starts_with_severity(message)) {
            std::string severity = m[1].str();
            for (char& c : severity) c = char(std::tolower(static_cast<unsigned char>(c)));
            message = severity + ": " + message;
        }
        return LogPosition{std::stoi(m[2].str()), std::stoi(m[3].str()), message};
    }
    return std::nullopt;
}

std::vector<ShaderMessage> parse_compile_log(const std::string& log, const std::string& file) {
    static const std::regex summary_re(R"(^\s*(ERROR|WARNING|error|warning):\s*\d+\s+compilation (errors?|warnings?)\..*$)");
    const std::vector<std::string> lines = log_lines(log);
    std::vector<std::optional<LogPosition>> at;
    bool placed = false;
    for (const std::string& line : lines) {
        at.push_back(parse_log_position(line));
        placed = placed || at.back().has_value();
    }
    std::vector<ShaderMessage> out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (at[i]) {
            out.push_back({file, at[i]->line, at[i]->message});
        } else if (!placed || !std::regex_match(lines[i], summary_re)) {  // a summary only counts the lines above
            out.push_back({file, 0, lines[i]});
        }
    }
    if (out.empty()) out.push_back({file, 0, "the shader did not compile (the driver gave no log)"});
    return out;
}

std::vector<ShaderMessage> parse_link_log(const std::string& log, const std::string& vertex_file,
                                          const std::string& fragment_file) {
    std::vector<ShaderMessage> out;
    for (const std::string& line : log_lines(log)) {
        const bool vertex = line.find("vertex") != std::string::npos && line.find("fragment") == std::string::npos;
        out.push_back({vertex ? vertex_file : fragment_file, 0, line});
    }
    if (out.empty()) out.push_back({fragment_file, 0, "the program did not link (the driver gave no log)"});
    return out;
}

}  // namespace lightlab
