// The student's shader files as students save them (issue 20), without GL:
// the text the compiler is given (BOM, CRLF, no #version, what may not
// reach a file), the five driver log formats read as file:line, and the
// #version rewrite the page makes for WebGL2 (gpu/glsl_header).
#include "exercise/shader_log.hpp"
#include "exercise/student_files.hpp"
#include "gpu/glsl_header.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace lightlab;

namespace {

const std::string kBom = "\xEF\xBB\xBF";

// The line `n` (1-based) of `text`.
std::string line_of(const std::string& text, int n) {
    std::size_t begin = 0;
    for (int l = 1; l < n; ++l) begin = text.find('\n', begin) + 1;
    return text.substr(begin, text.find('\n', begin) - begin);
}

// The line `n` as the compiler numbers it (the lines after "#line 1"),
// without the blanks at its ends.
std::string compiled_line(const PreparedShader& p, int n) {
    const std::size_t at = p.compiled.find("#line 1\n");
    EXPECT_NE(at, std::string::npos) << p.compiled;
    const std::string line = line_of(p.compiled.substr(at + 8), n);
    const std::size_t first = line.find_first_not_of(" \t");
    return first == std::string::npos ? "" : line.substr(first, line.find_last_not_of(" \t") + 1 - first);
}

}  // namespace

// --- The text the compiler is given ---

TEST(ShaderText, AByteOrderMarkIsRemovedAndTheLinesStay) {
    const std::string text = kBom + "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n";
    const PreparedShader p = prepare_shader_text("lights.frag", text);
    ASSERT_FALSE(p.problem);
    EXPECT_TRUE(p.warnings.empty());
    EXPECT_EQ(p.text, text.substr(3));
    EXPECT_EQ(p.compiled.find(kBom), std::string::npos);
    EXPECT_EQ(p.compiled.rfind("#version 330 core\n#line 1\n", 0), 0u) << p.compiled;
    EXPECT_EQ(compiled_line(p, 1), "");  // the #version line, blanked in its place
    EXPECT_EQ(compiled_line(p, 2), "out vec4 c;");
    EXPECT_EQ(compiled_line(p, 3), "void main() { c = vec4(1); }");
}

TEST(ShaderText, CrlfLinesBecomeLfAndKeepTheirNumbers) {
    const PreparedShader p = prepare_shader_text("lights.vert", "// a\r\n#version 150\r\nvoid main() {}\r\n");
    ASSERT_FALSE(p.problem);
    EXPECT_EQ(p.text, "// a\n#version 150\nvoid main() {}\n");
    EXPECT_EQ(p.compiled.find('\r'), std::string::npos);
    EXPECT_EQ(p.compiled.rfind("#version 150\n#line 1\n", 0), 0u) << p.compiled;
    EXPECT_EQ(compiled_line(p, 1), "// a");
    EXPECT_EQ(compiled_line(p, 3), "void main() {}");
}

TEST(ShaderText, NoVersionIsCompiledAs330CoreWithAWarning) {
    const PreparedShader p = prepare_shader_text("lights.frag", "out vec4 c;\nvoid main() { c = vec4(1); }\n");
    ASSERT_FALSE(p.problem);
    EXPECT_EQ(p.compiled.rfind("#version 330 core\n#line 1\nout vec4 c;\n", 0), 0u) << p.compiled;
    ASSERT_EQ(p.warnings.size(), 1u);
    EXPECT_EQ(p.warnings[0].file, "lights.frag");
    EXPECT_EQ(p.warnings[0].line, 0);
    EXPECT_EQ(p.warnings[0].message, "no #version line: compiled as #version 330 core");
}

TEST(ShaderText, TheVersionsOfOpenGl33CoreStayOthersBecome330Core) {
    for (const char* v : {"130", "140", "150", "150 core", "330", "330 core"}) {
        const PreparedShader p = prepare_shader_text("a.vert", std::string("#version ") + v + "\nvoid main() {}\n");
        EXPECT_EQ(p.compiled.rfind(std::string("#version ") + v + "\n#line 1\n", 0), 0u) << v;
        EXPECT_TRUE(p.warnings.empty()) << v;
    }
    for (const char* v : {"120", "150 compatibility", "300 es", "450", "430 core"}) {
        const PreparedShader p =
            prepare_shader_text("a.vert", std::string("// first\n  #  version ") + v + "\nvoid main() {}\n");
        EXPECT_EQ(p.compiled.rfind("#version 330 core\n#line 1\n// first\n", 0), 0u) << v << p.compiled;
        EXPECT_EQ(compiled_line(p, 2), "") << v;
        EXPECT_EQ(compiled_line(p, 3), "void main() {}") << v;
        ASSERT_EQ(p.warnings.size(), 1u) << v;
        EXPECT_EQ(p.warnings[0].line, 2) << v;
        EXPECT_EQ(p.warnings[0].message, std::string("#version ") + v + " is compiled as #version 330 core, the exercise's version");
    }
    // A comment on the #version line stays, even one that goes on below it.
    const PreparedShader k = prepare_shader_text("a.vert", "#version 150 /* old\n */ void main() {}\n");
    EXPECT_EQ(k.compiled, "#version 150\n#line 1\n  /* old\n */ void main() {}\n");
    // A #version in a comment is not the file's.
    const PreparedShader c = prepare_shader_text("a.vert", "/* #version 450\n */ void main() {}\n");
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_EQ(c.warnings[0].message, "no #version line: compiled as #version 330 core");
}

TEST(ShaderText, IncludesAndWhatCouldNameAFileAreRefusedAtTheirLine) {
    struct Case {
        std::string text;
        int line;
        std::string message_start;
    };
    const std::string head = "#version 330 core\n// comment\n";
    for (const Case& c : {
             Case{head + "#include \"/etc/passwd\"\nvoid main() {}\n", 3, "#include is not allowed"},
             Case{head + "  #  include <lighting.glsl>\nvoid main() {}\n", 3, "#include is not allowed"},
             Case{head + "#inc\\\nlude \"/etc/passwd\"\nvoid main() {}\n", 3, "#include is not allowed"},  // joined
             Case{head + "void main() {}\r\n#include \"x\"\r\n", 4, "#include is not allowed"},
             Case{kBom + head + "#extension GL_ARB_shading_language_include : require\nvoid main() {}\n", 3,
                  "#extension GL_ARB_shading_language_include : require is not allowed"},
             Case{head + "#extension GL_GOOGLE_include_directive : enable\nvoid main() {}\n", 3,
                  "#extension GL_GOOGLE_include_directive : enable is not allowed"},
             Case{head + "void main() {}\n#line 7 \"/etc/passwd\"\n", 4, "#line is not allowed"},
             Case{head + "#line 20\nvoid main() {}\n", 3, "#line is not allowed"},
         }) {
        const PreparedShader p = prepare_shader_text("lights.frag", c.text);
        ASSERT_TRUE(p.problem) << c.text;
        EXPECT_EQ(p.problem->file, "lights.frag");
        EXPECT_EQ(p.problem->line, c.line) << c.text;
        EXPECT_EQ(p.problem->message.rfind(c.message_start, 0), 0u) << p.problem->message;
        EXPECT_EQ(p.problem->message.find('\n'), std::string::npos);  // one line
        EXPECT_TRUE(p.compiled.empty());
    }
    // In comments, or not at a line's start, they are no directives.
    const PreparedShader ok = prepare_shader_text(
        "lights.frag", head + "// #include \"x\"\n/*\n#include \"y\"\n*/\nvoid main() {} // #line 3\n");
    EXPECT_FALSE(ok.problem) << ok.problem->message;
    EXPECT_FALSE(prepare_shader_text("a.frag", head + "#extension GL_ARB_gpu_shader5 : enable\nvoid main() {}\n").problem);
}

// --- The drivers' logs, one sample of each format ---

TEST(ShaderLog, FiveDriversFormatsGiveTheFileAndLine) {
    struct Case {
        const char* driver;
        const char* log;
        int line;
        const char* message;
    };
    for (const Case& c : {
             Case{"Mesa", "0:12(5): error: syntax error, unexpected IDENTIFIER, expecting ',' or ';'\n", 12,
                  "error: syntax error, unexpected IDENTIFIER, expecting ',' or ';'"},
             Case{"NVIDIA", "0(12) : error C0000: syntax error, unexpected identifier, expecting \"::\" at token \"x\"\n", 12,
                  "error C0000: syntax error, unexpected identifier, expecting \"::\" at token \"x\""},
             Case{"ANGLE", "ERROR: 0:49: 'xyz' : syntax error\nERROR: 1 compilation errors.  No code generated.\n\n", 49,
                  "error: 'xyz' : syntax error"},
             Case{"AMD", "ERROR: 0:49: error(#132) Syntax error: \"xyz\" parse error\nERROR: error(#273) 1 compilation errors.  No code generated\n",
                  49, "error(#132) Syntax error: \"xyz\" parse error"},
             Case{"Intel", "ERROR: 0:49: 'vec3' : syntax error: syntax error\r\n", 49,
                  "error: 'vec3' : syntax error: syntax error"},
         }) {
        const std::vector<ShaderMessage> m = parse_compile_log(c.log, "lights.frag");
        ASSERT_GE(m.size(), 1u) << c.driver;
        EXPECT_EQ(m[0].file, "lights.frag") << c.driver;
        EXPECT_EQ(m[0].line, c.line) << c.driver;
        EXPECT_EQ(m[0].message, c.message) << c.driver;
    }
    // ANGLE's closing count says nothing more than the message above it.
    EXPECT_EQ(parse_compile_log("ERROR: 0:49: 'xyz' : syntax error\nERROR: 1 compilation errors.  No code generated.\n",
                                "lights.vert").size(), 1u);
    // The same log read for the other stage names the other file.
    EXPECT_EQ(parse_compile_log("ERROR: 0:3: 'x' : undeclared identifier", "lights.vert")[0].file, "lights.vert");
}

TEST(ShaderLog, LinesOfNoFormatAreKeptWholeAndAnEmptyLogSaysSo) {
    const std::vector<ShaderMessage> m = parse_compile_log("0:2(1): error: a\nsomething else\n", "a.frag");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[1].line, 0);
    EXPECT_EQ(m[1].message, "something else");
    const std::vector<ShaderMessage> only = parse_compile_log("ERROR: 1 compilation errors.  No code generated.", "a.frag");
    ASSERT_EQ(only.size(), 1u);  // nothing better to show: the count stays
    EXPECT_EQ(only[0].line, 0);
    EXPECT_EQ(parse_compile_log("", "a.frag")[0].message, "the shader did not compile (the driver gave no log)");
    const std::optional<LogPosition> warning = parse_log_position("WARNING: 0:7: 'x' : unused");
    ASSERT_TRUE(warning);
    EXPECT_EQ(warning->line, 7);
    EXPECT_EQ(warning->message, "warning: 'x' : unused");
    EXPECT_FALSE(parse_log_position("error: vertex shader lacks `main'"));
}

TEST(ShaderLog, LinkMessagesGoToTheStageTheyName) {
    const std::vector<ShaderMessage> m = parse_link_log(
        "error: vertex shader lacks `main'\nerror: fragment shader input `vs_out_norm' has no matching output in the vertex shader\n"
        "error: something\n",
        "lights.vert", "lights.frag");
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m[0].file, "lights.vert");
    EXPECT_EQ(m[0].line, 0);
    EXPECT_EQ(m[0].message, "error: vertex shader lacks `main'");
    EXPECT_EQ(m[1].file, "lights.frag");
    EXPECT_EQ(m[2].file, "lights.frag");
}

// --- The page's #version rewrite (WebGL2: GLSL ES 3.00) ---

TEST(GlslHeader, EveryDesktopVersionBecomesTheEsHeader) {
    const std::string es = glsl_header_text(true);
    EXPECT_EQ(es.rfind("#version 300 es\nprecision highp float;\n", 0), 0u);
    EXPECT_EQ(glsl_header_text(false), "#version 330 core\n");
    for (const char* v : {"#version 130", "#version 140", "#version 150", "#version 150 core", "#version 330",
                          "#version 330 core"}) {
        const std::string student = std::string(v) + "\n#line 1\nvoid main() {}\n";
        EXPECT_EQ(replace_glsl_version(student, es), es + "#line 1\nvoid main() {}\n") << v;
    }
    // The lab's files: comments first, the #version line after them, a #version in a comment left alone.
    EXPECT_EQ(replace_glsl_version("// uses #version 330\n/* a\n */ #version 330 core\n#line 3 0\nx\n", es),
              es + "// uses #version 330\n/* a\n */ #line 3 0\nx\n");
    EXPECT_EQ(glsl_version_line("// #version 1\n#versionX\n#version_2\n  # version 330"), 3);
    EXPECT_EQ(replace_glsl_version("void main() {}\n", es), "void main() {}\n");  // none: as it is
}

// The page's GLSL ES 3.00 has no uniform initializers: they are taken out,
// lines kept; function bodies, comments and other declarations untouched.
TEST(GlslHeader, UniformInitializersAreTakenOutForES) {
    const std::string in = "uniform vec3 light_pos = vec3( 0, 5, 5 );\n"
                           "uniform vec4 La = vec4(0.1f,\n  0.1f, 0.1f, 1);\n"
                           "uniform sampler2D texImage;\n"
                           "// uniform float x = 1.0;\n"
                           "void main() { float k = 2.0; }\n";
    EXPECT_EQ(without_uniform_initializers(in), "uniform vec3 light_pos;\n"
                                                "uniform vec4 La\n;\n"
                                                "uniform sampler2D texImage;\n"
                                                "// uniform float x = 1.0;\n"
                                                "void main() { float k = 2.0; }\n");
}
