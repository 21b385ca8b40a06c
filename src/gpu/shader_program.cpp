// Shader programs from files, with our own #include and file:line errors.
#include "gpu/shader_program.hpp"

#include "gpu/gl_features.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <algorithm>
#include <cstring>
#include <sstream>
#include <utility>

namespace lightlab {

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ShaderError(path + ": cannot open shader file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string expand(const std::string& shader_dir, const std::string& path, std::vector<std::string>& files,
                   int depth) {
    if (depth > 8) throw ShaderError(path + ": includes nested too deeply");
    int file_index = int(files.size());
    files.push_back(path);
    std::string text = read_text((std::filesystem::path(shader_dir) / path).string());
    std::istringstream in(text);
    std::ostringstream out;
    std::string line;
    int line_no = 0;
    static const std::regex include_re(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    bool after_version = false;
    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::smatch m;
        if (std::regex_match(line, m, include_re)) {
            out << expand(shader_dir, m[1].str(), files, depth + 1);
            out << "#line " << line_no + 1 << ' ' << file_index << '\n';
            continue;
        }
        out << line << '\n';
        // #line must follow #version, which must come first.
        if (!after_version && line.find("#version") != std::string::npos) {
            after_version = true;
            out << "#line " << line_no + 1 << ' ' << file_index << '\n';
        }
    }
    if (depth > 0) {
        // An included file starts at its own line 1.
        return "#line 1 " + std::to_string(file_index) + "\n" + out.str();
    }
    return out.str();
}

// The info log of a shader (glGetShaderiv, glGetShaderInfoLog) or a program
// (glGetProgramiv, glGetProgramInfoLog), up to its terminating NUL.
template <typename GetParameter, typename GetLog>
std::string info_log(GLuint object, GetParameter get_parameter, GetLog get_log) {
    GLint len = 0;
    get_parameter(object, GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    get_log(object, std::max(len, 1), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
}

// The compiled shader, or 0 and the driver's log in `log`.
GLuint compile_source(GLenum stage, const std::string& source, std::string& log) {
    GLuint sh = glCreateShader(stage);
    const char* src = source.c_str();
    glShaderSource(sh, 1, &src, nullptr);
    glCompileShader(sh);
    GLint ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        log = info_log(sh, glGetShaderiv, glGetShaderInfoLog);
        glDeleteShader(sh);
        return 0;
    }
    return sh;
}

GLuint compile(GLenum stage, const std::string& source, const std::vector<std::string>& files) {
    std::string log;
    const GLuint sh = compile_source(stage, source, log);
    if (!sh) throw ShaderError(map_log_to_files(log, files));
    return sh;
}

}  // namespace

std::string expand_includes(const std::string& shader_dir, const std::string& path,
                            std::vector<std::string>& files) {
    return expand(shader_dir, path, files, 0);
}

std::string map_log_to_files(const std::string& log, const std::vector<std::string>& files) {
    // Mesa writes "0:12(5): error: ...", NVIDIA "0(12) : error ...".
    static const std::regex pos_re(R"((\d+):(\d+)\((\d+)\)|(\d+)\((\d+)\))");
    std::string out;
    std::istringstream in(log);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::smatch m;
        std::string mapped = line;
        if (std::regex_search(line, m, pos_re)) {
            int file = std::stoi(m[1].matched ? m[1].str() : m[4].str());
            std::string ln = m[2].matched ? m[2].str() : m[5].str();
            std::string name = file >= 0 && file < int(files.size()) ? "shaders/" + files[file] : "?";
            std::string rest = m.suffix().str();
            while (!rest.empty() && (rest[0] == ':' || rest[0] == ' ')) rest.erase(0, 1);
            mapped = m.prefix().str() + name + ":" + ln + ": " + rest;
        }
        if (!first) out += '\n';
        out += mapped;
        first = false;
    }
    return out;
}

ShaderProgram::ShaderProgram(const std::string& shader_dir, const std::vector<ShaderSource>& sources,
                             const std::string& defines) {
    std::vector<GLuint> shaders;
    auto cleanup = [&] {
        for (GLuint s : shaders) glDeleteShader(s);
    };
    try {
        for (const ShaderSource& s : sources) {
            std::vector<std::string> files;
            std::string text = expand_includes(shader_dir, s.path, files);
            if (!defines.empty()) {  // after "#version ...\n", before the #line that follows it
                std::size_t v = text.find("#version");
                std::size_t eol = v == std::string::npos ? std::string::npos : text.find('\n', v);
                if (eol != std::string::npos) text.insert(eol + 1, defines);
            }
            text = with_glsl_header(text);  // 330 core, or 300 es in a browser (gpu/gl_features.hpp)
            for (auto& f : files)
                if (std::find(files_.begin(), files_.end(), f) == files_.end()) files_.push_back(f);
            shaders.push_back(compile(s.stage, text, files));
        }
    } catch (...) {
        cleanup();
        throw;
    }
    program_ = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(program_, s);
    glBindAttribLocation(program_, 0, "vs_in_pos");
    glLinkProgram(program_);
    cleanup();
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(program_, glGetProgramiv, glGetProgramInfoLog);
        glDeleteProgram(program_);
        program_ = 0;
        std::string names;
        for (const ShaderSource& s : sources) names += (names.empty() ? "shaders/" : " + shaders/") + s.path;
        throw ShaderError(names + ": link error: " + log);
    }
}

ShaderBuildError::ShaderBuildError(std::vector<std::string> compile, std::string link)
    : ShaderError(link.empty() ? "a stage did not compile" : "link error: " + link),
      compile_logs(std::move(compile)), link_log(std::move(link)) {}

ShaderProgram ShaderProgram::from_texts(const std::vector<ShaderText>& stages,
                                        const std::vector<AttributeLocation>& attributes) {
    std::vector<GLuint> shaders;
    std::vector<std::string> logs(stages.size());
    bool compiled = true;
    for (std::size_t i = 0; i < stages.size(); ++i) {
        const GLuint sh = compile_source(stages[i].stage, stages[i].text, logs[i]);
        if (sh) shaders.push_back(sh);
        if (!sh && logs[i].find_first_not_of(" \t\r\n") == std::string::npos) logs[i] = "the shader did not compile";
        compiled = compiled && sh != 0;
    }
    auto cleanup = [&] {
        for (GLuint s : shaders) glDeleteShader(s);
    };
    if (!compiled) {
        cleanup();
        throw ShaderBuildError(std::move(logs), "");
    }
    ShaderProgram out;
    out.program_ = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(out.program_, s);
    for (const AttributeLocation& a : attributes) glBindAttribLocation(out.program_, a.location, a.name.c_str());
    glLinkProgram(out.program_);
    cleanup();
    GLint ok = 0;
    glGetProgramiv(out.program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string log = info_log(out.program_, glGetProgramiv, glGetProgramInfoLog);
        if (log.find_first_not_of(" \t\r\n") == std::string::npos) log = "the program did not link";
        throw ShaderBuildError(std::move(logs), std::move(log));  // `out` deletes the program
    }
    return out;
}

ShaderProgram::~ShaderProgram() {
    if (program_) glDeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& o) noexcept
    : program_(o.program_), files_(std::move(o.files_)), locations_(std::move(o.locations_)) {
    o.program_ = 0;
}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& o) noexcept {
    if (this != &o) {
        if (program_) glDeleteProgram(program_);
        program_ = o.program_;
        files_ = std::move(o.files_);
        locations_ = std::move(o.locations_);
        o.program_ = 0;
    }
    return *this;
}

GLint ShaderProgram::location(const char* name) {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    GLint loc = glGetUniformLocation(program_, name);
    locations_.emplace(name, loc);
    return loc;
}

void ShaderProgram::bind_uniform_block(const char* name, GLuint binding) {
    GLuint index = glGetUniformBlockIndex(program_, name);
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(program_, index, binding);
}

}  // namespace lightlab
