// exercise/loop_guard: the text of a student's shader with its loops
// guarded (the GL test draws one: tests/gl/test_gl_exercise.cpp).
#include "exercise/loop_guard.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

TEST(LoopGuard, EveryKindOfLoopAsksTheGuard) {
    const std::string src =
        "#version 330 core\n"
        "out vec4 fs_out_col;\n"
        "void main() {\n"
        "  float s = 0.0;\n"
        "  for (int i = 0; i < f(2, (3)); ++i) s += 1.0;\n"
        "  for (;;) { break; }\n"
        "  while (s > 0.0) s -= 1.0;\n"
        "  do { s += 1.0; } while (s < 4.0);\n"
        "  fs_out_col = vec4(s);\n"
        "}\n";
    const std::optional<std::string> g = guard_loops(src, 7, "fs_out_col = vec4(1.0, 0.0, 1.0, 1.0);");
    ASSERT_TRUE(g);
    EXPECT_NE(g->find("for (int i = 0; ( i < f(2, (3))) && lightlab_loop_guard(); ++i)"), std::string::npos) << *g;
    EXPECT_NE(g->find("for (; lightlab_loop_guard();)"), std::string::npos) << *g;
    EXPECT_NE(g->find("while ((s > 0.0) && lightlab_loop_guard())"), std::string::npos) << *g;
    EXPECT_NE(g->find("while ((s < 4.0) && lightlab_loop_guard())"), std::string::npos) << *g;
    EXPECT_EQ(count(*g, "&& lightlab_loop_guard()") + count(*g, " lightlab_loop_guard();)"), 4u) << *g;
    // main renamed and wrapped; the guard's limit; #version still first.
    EXPECT_NE(g->find("void lightlab_student_main() {"), std::string::npos);
    EXPECT_NE(g->find("if (lightlab_loop_count > 7)"), std::string::npos);
    EXPECT_NE(g->find("lightlab_student_main();\n    if (lightlab_loop_capped) {\n        fs_out_col = vec4(1.0, 0.0, 1.0, 1.0);"),
              std::string::npos)
        << *g;
    EXPECT_EQ(g->rfind("#version 330 core\n", 0), 0u);
}

TEST(LoopGuard, CommentsAndNamesThatOnlyContainTheKeywordsStay) {
    const std::string src =
        "#version 330 core\n"
        "// for (;;) in a comment\n"
        "/* while (true) */\n"
        "float forward = 1.0; float awhile = 2.0;\n"
        "void main() { float before = forward + awhile; }\n";
    const std::optional<std::string> g = guard_loops(src, 10, "");
    ASSERT_TRUE(g);
    EXPECT_EQ(count(*g, "lightlab_loop_guard()"), 1u) << *g;  // its definition only
    EXPECT_NE(g->find("// for (;;) in a comment\n/* while (true) */\n"), std::string::npos);
    EXPECT_NE(g->find("float before = forward + awhile;"), std::string::npos);
}

TEST(LoopGuard, LinesOfTheStudentsCodeKeepTheirOrderAndNoMainIsRefused) {
    EXPECT_FALSE(guard_loops("#version 330 core\nvoid mainly() {}\n", 10, ""));
    const std::string src = "#version 330 core\nvoid main()\n{\n  while (true)\n  {\n  }\n}\n";
    const std::optional<std::string> g = guard_loops(src, 10, "");
    ASSERT_TRUE(g);
    EXPECT_NE(g->find("void lightlab_student_main()\n{\n  while ((true) && lightlab_loop_guard())\n  {\n  }\n}\n"),
              std::string::npos)
        << *g;
}

TEST(LoopGuard, TheFragmentOutputsName) {
    EXPECT_EQ(fragment_output_name("in vec3 p;\nout vec4 fs_out_col;\n"), "fs_out_col");
    EXPECT_EQ(fragment_output_name("layout(location = 0) out highp vec4 colour ;"), "colour");
    EXPECT_EQ(fragment_output_name("out vec4 a;\nout vec4 b;\n"), "");  // two: not the exercise's shape
    EXPECT_EQ(fragment_output_name("vec4 without_out;\n"), "");
}

TEST(LoopGuard, TheMarkerColourIsFound) {
    Image img(2, 1, 3);
    img.pixels = {255, 0, 254, 10, 20, 30};
    EXPECT_FALSE(shows_capped_loop(img));
    img.pixels[2] = 255;
    EXPECT_TRUE(shows_capped_loop(img));
}

}  // namespace
}  // namespace lightlab
