// The student's shader files as text (see student_files.hpp).
#include "exercise/student_files.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace lightlab {

namespace {

// The byte offset of the first invalid UTF-8 sequence; npos when valid.
std::size_t invalid_utf8_at(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
        if (extra < 0 || i + std::size_t(extra) >= s.size() + (extra == 0 ? 1 : 0)) return i;  // bad lead, cut short
        for (int k = 1; k <= extra; ++k)
            if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return i;
        i += std::size_t(extra) + 1;
    }
    return std::string::npos;
}

}  // namespace

std::string without_comments(const std::string& text) {
    std::string out = text;
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '/' && out[i + 1] == '/') {
            while (i < out.size() && out[i] != '\n') out[i++] = ' ';
        } else if (out[i] == '/' && out[i + 1] == '*') {
            std::size_t end = out.find("*/", i + 2);
            end = end == std::string::npos ? out.size() : end + 2;
            for (; i < end; ++i)
                if (out[i] != '\n') out[i] = ' ';
            --i;
        }
    }
    return out;
}


std::optional<ShaderMessage> check_shader_text(const std::string& file, const std::string& text) {
    if (text.size() > kMaxShaderBytes)
        return ShaderMessage{file, 0,
                             std::to_string(text.size()) + " bytes: longer than a shader may be here (" +
                                 std::to_string(kMaxShaderBytes >> 10) + " KiB)"};
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        return ShaderMessage{file, 0, "the file is empty"};
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\n') ++line;
        if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f')
            return ShaderMessage{file, line, "not a text file (a control byte " + std::to_string(c) + " at offset " +
                                                 std::to_string(i) + ")"};
    }
    if (std::size_t at = invalid_utf8_at(text); at != std::string::npos)
        return ShaderMessage{file, 0, "not a text file (not UTF-8 at offset " + std::to_string(at) + ")"};
    static const std::regex main_re(R"(\bvoid\s+main\s*\()");
    if (!std::regex_search(without_comments(text), main_re))
        return ShaderMessage{file, 0, "no main function (void main() { ... })"};
    return std::nullopt;
}

ShaderFile read_shader_file(const std::string& dir, const std::string& file) {
    namespace fs = std::filesystem;
    ShaderFile out;
    out.file = file;
    const fs::path path = fs::path(dir) / file;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        out.problem = ShaderMessage{file, 0, fs::exists(path, ec) ? "not a regular file" : "no such file"};
        return out;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        out.problem = ShaderMessage{file, 0, "cannot be read"};
        return out;
    }
    // Read at most one byte more than allowed: an absurd file is not loaded whole.
    out.text.resize(kMaxShaderBytes + 1);
    in.read(out.text.data(), std::streamsize(out.text.size()));
    out.text.resize(std::size_t(in.gcount()));
    if (out.text.size() > kMaxShaderBytes) {
        const auto size = fs::file_size(path, ec);
        out.problem = ShaderMessage{file, 0,
                                    std::to_string(ec ? out.text.size() : size) +
                                        " bytes: longer than a shader may be here (" +
                                        std::to_string(kMaxShaderBytes >> 10) + " KiB)"};
        return out;
    }
    out.problem = check_shader_text(file, out.text);
    return out;
}

bool accepted_glsl_version(int number, const std::string& profile) {
    if (number == 130 || number == 140) return profile.empty();  // profiles came with 1.50
    if (number == 150 || number == 330) return profile.empty() || profile == "core";
    return false;
}

PreparedShader prepare_shader_text(const std::string& file, const std::string& text) {
    PreparedShader out;
    // --- The student's lines: no BOM, LF ends ---
    const std::size_t bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    out.text.reserve(text.size());
    for (std::size_t i = bom; i < text.size(); ++i)
        if (!(text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) out.text += text[i];

    // --- The directives, as the preprocessor reads them ---
    // A backslash at a line's end joins the next line first (`#inc\` +
    // `lude` is an #include to a compiler), then comments go; each joined
    // line remembers the student's line it starts on.
    std::string joined;
    std::vector<int> first_line{1};
    int line = 1;
    for (std::size_t i = 0; i < out.text.size(); ++i) {
        if (out.text[i] == '\\' && i + 1 < out.text.size() && out.text[i + 1] == '\n') {
            ++i;
            ++line;
            continue;
        }
        joined += out.text[i];
        if (out.text[i] == '\n') first_line.push_back(++line);
    }
    static const std::regex directive_re(R"(^\s*#\s*(\w+)\s*(.*?)\s*$)");
    static const std::regex version_re(R"(^(\d+)(?:\s+(\w+))?$)");
    std::istringstream in(without_comments(joined));
    std::string code;
    int version_line = 0;  // the student's line of #version; 0: none
    std::smatch version;
    std::string version_args;
    for (std::size_t n = 0; std::getline(in, code); ++n) {
        std::smatch m;
        if (!std::regex_match(code, m, directive_re)) continue;
        const std::string name = m[1].str(), args = m[2].str();
        const int at = first_line[n];
        auto refuse = [&](const std::string& why) { out.problem = ShaderMessage{file, at, why}; };
        std::string lower_args = args;
        for (char& c : lower_args) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (name == "include") {
            refuse("#include is not allowed: each of the exercise's shaders is one file, compiled from its own "
                   "text (write the code here)");
        } else if (name == "extension" && lower_args.find("include") != std::string::npos) {
            refuse("#extension " + args + " is not allowed: the exercise's shaders may not include other files");
        } else if (name == "line") {
            refuse("#line is not allowed: it would name another file or other lines than this file's own");
        } else if (name == "version" && version_line == 0) {
            version_line = at;
            version_args = args;
        }
        if (out.problem) return out;
    }

    // --- The #version line first, then the student's lines from line 1 ---
    std::string header = "#version 330 core";
    if (version_line == 0) {
        out.warnings.push_back({file, 0, "no #version line: compiled as #version 330 core"});
    } else if (std::regex_match(version_args, version, version_re) &&
               accepted_glsl_version(std::stoi(version[1].str()), version[2].str())) {
        header = "#version " + version_args;
    } else {
        out.warnings.push_back({file, version_line,
                                "#version " + version_args + " is compiled as #version 330 core, the exercise's version"});
    }
    // The #version directive taken out where it was (a continued one: on all
    // its lines), its comments and the line ends left, so that every other
    // line keeps its number under `#line 1` and a comment it opens stays one.
    std::string body;
    std::size_t begin = 0, end = 0;
    if (version_line) {
        for (int l = 1; l < version_line; ++l) begin = out.text.find('\n', begin) + 1;
        for (end = begin; end < out.text.size() && out.text[end] != '\n'; ++end)
            if (out.text[end] == '\\' && end + 1 < out.text.size() && out.text[end + 1] == '\n') ++end;
    }
    const std::string code_only = without_comments(out.text);  // same length, comments blank
    for (std::size_t i = 0; i < out.text.size(); ++i) {
        const bool directive = i >= begin && i < end && code_only[i] != ' ' && code_only[i] != '\t' && code_only[i] != '\n';
        if (!directive) body += out.text[i];
    }
    out.compiled = header + "\n#line 1\n" + body;
    return out;
}

std::vector<ShaderMessage> parse_shader_log(const std::string& log, const std::string& vertex_file,
                                            const std::string& fragment_file) {
    std::vector<ShaderMessage> out;
    static const std::regex at_re(R"(^(?:shaders/)?([^:\s]+):(\d+): ?(.*)$)");
    static const std::regex link_re(R"(^.*: link error: ?(.*)$)");
    std::istringstream in(log);
    std::string line;
    bool in_link = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        std::smatch m;
        if (!in_link && std::regex_match(line, m, at_re)) {
            out.push_back({m[1].str(), std::stoi(m[2].str()), m[3].str()});
            continue;
        }
        std::string message = line;
        if (std::regex_match(line, m, link_re)) {
            in_link = true;
            message = m[1].str();
            if (message.find_first_not_of(" \t") == std::string::npos) continue;
        }
        // A link message: the stage it names, else the fragment shader (where
        // inputs meet outputs and the output is written).
        const bool vertex = message.find("vertex") != std::string::npos && message.find("fragment") == std::string::npos;
        out.push_back({vertex ? vertex_file : fragment_file, 0, message});
    }
    if (out.empty()) out.push_back({fragment_file, 0, log.empty() ? "the program did not build" : log});
    return out;
}

int find_name_line(const std::string& text, const std::string& name) {
    const std::string code = without_comments(text);
    const std::regex word("\\b" + name + "\\b");
    std::istringstream in(code);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
        if (std::regex_search(line, word)) return n;
    return 0;
}

std::string skeleton_vertex_shader() {
    return R"(#version 330 core
// LightLab exercise: lab 8, 01_Lights (docs/exercise.md). `lightlab check .` says which steps are done.
// LightLab gyakorlat: 8. labor, 01_Lights. A `lightlab check .` megmondja, mely lépések készek.

// The pipeline's channels / A csővezeték csatornái
layout(location = 0) in vec3 vs_in_pos;
layout(location = 1) in vec3 vs_in_norm;
layout(location = 2) in vec2 vs_in_tex;

out vec3 vs_out_pos;   // world position / pozíció világkoordinátákban
out vec3 vs_out_norm;  // world normal / normálvektor világkoordinátákban
out vec2 vs_out_tex;   // texture coordinates / textúrakoordináták

uniform mat4 MVP;      // projection * view * world
uniform mat4 world;    // world matrix / világ-mátrix
uniform mat4 worldIT;  // inverse transpose of world / a világ-mátrix inverz transzponáltja

void main()
{
	gl_Position = MVP * vec4(vs_in_pos, 1);
	vs_out_tex = vs_in_tex;

	// Step world_position: the position in world space (world times the position).
	// world_position lépés: a pozíció világkoordinátákban (világ-mátrix szorozva a pozícióval).

	// Step world_normal: the normal by the inverse transpose, with the homogeneous coordinate set to 0.
	// world_normal lépés: a normálvektor az inverz transzponálttal, a homogén koordináta 0.
}
)";
}

std::string skeleton_fragment_shader() {
    return R"(#version 330 core
// LightLab exercise: lab 8, 01_Lights (docs/exercise.md). Phong shading: the light is computed per fragment.
// LightLab gyakorlat: 8. labor, 01_Lights. Phong-árnyalás: a fényt fragmentenként számoljuk.

in vec3 vs_out_pos;
in vec3 vs_out_norm;
in vec2 vs_out_tex;

out vec4 fs_out_col;

uniform vec3 eye_pos;    // camera position (world) / a kamera pozíciója (világkoordinátákban)
// w = 1: a point light at xyz; w = 0: a directional light, xyz the direction towards the light.
// w = 1: pont fényforrás az xyz pontban; w = 0: irány fényforrás, xyz a fényforrás felé mutató irány.
uniform vec4 light_pos;

uniform vec4 La;         // ambient light / ambiens fény
uniform vec4 Ld;         // diffuse light / diffúz fény
uniform vec4 Ls;         // specular light / spekuláris fény

uniform vec4 Ka;         // material: ambient / anyagjellemző: ambiens
uniform vec4 Kd;         // material: diffuse / anyagjellemző: diffúz
uniform vec4 Ks;         // material: specular / anyagjellemző: spekuláris

uniform float specular_power;  // shininess / fényesség (spekuláris hatvány)
uniform sampler2D texImage;

void main()
{
	// Step ambient: ambient = La * Ka.
	// ambient lépés: ambient = La * Ka.

	// Step diffuse: di = clamp(dot(toLight, normal), 0, 1); diffuse = Ld * Kd * di.
	// diffuse lépés: di = clamp(dot(toLight, normal), 0, 1); diffuse = Ld * Kd * di.

	// Step specular: si = pow(clamp(dot(e, r), 0, 1), specular_power); specular = Ls * Ks * si.
	// specular lépés: si = pow(clamp(dot(e, r), 0, 1), specular_power); specular = Ls * Ks * si.

	// Step specular_gate: no specular where di <= 0 (the light is behind the surface).
	// specular_gate lépés: ahol di <= 0, ott nincs spekuláris fény (a fényforrás a felület mögött van).

	// Steps point_light, directional_light: light_pos.w says which.
	// point_light, directional_light lépések: a light_pos.w mondja meg, melyik.

	// Step texture: fs_out_col = (ambient + diffuse + specular) * texture(texImage, vs_out_tex).
	// texture lépés: fs_out_col = (ambient + diffuse + specular) * texture(texImage, vs_out_tex).
	fs_out_col = texture(texImage, vs_out_tex);
}
)";
}

}  // namespace lightlab
