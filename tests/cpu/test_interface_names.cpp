// The interface's names in a student's text (exercise/interface_names.hpp):
// declarations found with their lines, the course's spellings accepted,
// the solution's varyings renamed to the student's, and names LightLab
// never sets reported with the nearest known one.
#include "exercise/interface_names.hpp"

#include <gtest/gtest.h>

using namespace lightlab;

namespace {

const char* kFragment = R"(#version 330 core
// uniform vec4 commented_out;
in vec3 vs_out_pos;
in vec3 vs_out_normal;
layout(location = 0) out vec4 fs_out_col;

uniform vec3 light_pos = vec3( 0, 5, 5 );
uniform float specular_pow;
/* uniform vec4 also_commented; */
uniform sampler2D texImage;

void main()
{
	vec3 n = normalize(vs_out_normal);
	fs_out_col = vec4(n, specular_pow);
}
)";

}  // namespace

TEST(InterfaceNames, DeclarationsHaveTheirLines) {
    const std::vector<Declaration> d = declarations(kFragment);
    ASSERT_EQ(d.size(), 6u);
    EXPECT_EQ(d[0].storage + " " + d[0].type + " " + d[0].name, "in vec3 vs_out_pos");
    EXPECT_EQ(d[0].line, 3);
    EXPECT_EQ(d[2].name, "fs_out_col");  // behind its layout qualifier
    EXPECT_EQ(d[2].line, 5);
    EXPECT_EQ(d[3].name, "light_pos");  // with a default value
    EXPECT_EQ(d[3].line, 7);
    EXPECT_EQ(d[5].name, "texImage");
    EXPECT_EQ(d[5].line, 10);
}

TEST(InterfaceNames, TheCoursesSpellingsAreKnown) {
    const ExerciseInterface interface;
    EXPECT_EQ(declared_name(kFragment, "in", interface.find(interface.varyings, "vs_out_norm")->names), "vs_out_normal");
    EXPECT_EQ(declared_name(kFragment, "in", interface.find(interface.varyings, "vs_out_tex")->names), "");
    // The solution's vertex shader then writes the student's names.
    const std::string solution = "out vec3 vs_out_norm;\nvoid main() { vs_out_norm = vec3(1); }\n";
    EXPECT_EQ(with_student_varyings(solution, kFragment, interface),
              "out vec3 vs_out_normal;\nvoid main() { vs_out_normal = vec3(1); }\n");
    // Whole words only.
    EXPECT_EQ(rename_word("vs_out_norm vs_out_normal", "vs_out_norm", "n"), "n vs_out_normal");
    EXPECT_EQ(student_varying("out vec3 vs_out_normal;", "vs_out_norm", interface), "vs_out_normal");
    EXPECT_EQ(student_varying("out vec3 other;", "vs_out_norm", interface), "vs_out_norm");
}

TEST(InterfaceNames, UnknownNamesAreWarnedWithTheNearestKnownOne) {
    const ExerciseInterface interface;
    const std::vector<ShaderMessage> w = unknown_names("lights.frag", kFragment, false, interface);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].file, "lights.frag");
    EXPECT_EQ(w[0].line, 8);
    EXPECT_EQ(w[0].message, "`specular_pow` is never set by LightLab: did you mean `specular_power`?");
    // In the chosen language.
    const std::vector<ShaderMessage> hu = unknown_names("lights.frag", kFragment, false, interface, Language::Hungarian);
    ASSERT_EQ(hu.size(), 1u);
    EXPECT_EQ(hu[0].message, "`specular_pow` értékét a LightLab sosem állítja be: talán `specular_power`?");
    // A vertex input the mesh does not have; a name far from every known one has no guess.
    const std::vector<ShaderMessage> v =
        unknown_names("lights.vert", "in vec3 vs_in_position;\nuniform mat4 projectionMatrix;\nvoid main() {}\n", true, interface);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0].message, "`vs_in_position` is never fed by LightLab (the mesh has no such data): did you mean `vs_in_pos`?");
    EXPECT_EQ(v[1].line, 2);
    EXPECT_EQ(v[1].message, "`projectionMatrix` is never set by LightLab");
    // A fragment output other than the interface's is never read.
    const std::vector<ShaderMessage> o = unknown_names("lights.frag", "out vec4 fs_out_color;\nvoid main() {}\n", false, interface);
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(o[0].message, "`fs_out_color` is never read by LightLab: did you mean `fs_out_col`?");
    // The sheet's own files: nothing to say.
    EXPECT_TRUE(unknown_names("lights.frag", "uniform vec4 light_pos;\nuniform vec3 light_dir;\nin vec2 vs_out_tex0;\n", false,
                              interface)
                    .empty());
}

TEST(InterfaceNames, EditDistance) {
    EXPECT_EQ(edit_distance("light_pos", "light_pos"), 0u);
    EXPECT_EQ(edit_distance("light_po", "light_pos"), 1u);
    EXPECT_EQ(edit_distance("lihgt_pos", "light_pos"), 2u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
}
