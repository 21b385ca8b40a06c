// Shader files: includes, errors reported as file:line of the file the
// line is really in, and a failed reload that keeps the last good programs.
#include "gl_test_support.hpp"

#include <filesystem>
#include <fstream>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlShaders : public GlTest {
protected:
    void SetUp() override {
        dir_ = std::filesystem::path(LIGHTLAB_TEST_OUT) / ("shaders-" + test_name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
    std::filesystem::path dir_;
};

}  // namespace

TEST_F(GlShaders, ErrorInTheMainFileNamesFileAndLine) {
    write("a.frag", "#version 330 core\nout vec4 c;\nvoid main() {\n    c = vec4(1.0)\n}\n");
    try {
        ShaderProgram p(dir_.string(), {{GL_FRAGMENT_SHADER, "a.frag"}});
        FAIL() << "compiled a broken shader";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("shaders/a.frag:5"), std::string::npos) << e.what();
    }
}

TEST_F(GlShaders, ErrorInAnIncludedFileNamesThatFile) {
    write("lib.glsl", "// a library\nfloat f() {\n    return undefined_name;\n}\n");
    write("b.frag", "#version 330 core\n#include \"lib.glsl\"\nout vec4 c;\nvoid main() { c = vec4(f()); }\n");
    try {
        ShaderProgram p(dir_.string(), {{GL_FRAGMENT_SHADER, "b.frag"}});
        FAIL() << "compiled a broken shader";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("shaders/lib.glsl:3"), std::string::npos) << e.what();
    }
}

TEST_F(GlShaders, LinesAfterAnIncludeKeepTheirNumbers) {
    write("lib.glsl", "float f() { return 1.0; }\n");
    write("c.frag", "#version 330 core\n#include \"lib.glsl\"\nout vec4 c;\n\nvoid main() { c = vec4(f()) + nope; }\n");
    try {
        ShaderProgram p(dir_.string(), {{GL_FRAGMENT_SHADER, "c.frag"}});
        FAIL() << "compiled a broken shader";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("shaders/c.frag:5"), std::string::npos) << e.what();
    }
}

TEST_F(GlShaders, FailedReloadKeepsTheLastGoodPrograms) {
    for (const auto& f : std::filesystem::directory_iterator(shader_dir()))  // every shader, new ones too
        std::filesystem::copy_file(f.path(), dir_ / f.path().filename());
    Renderer r(dir_.string());
    Scene scene = sphere_scene(LightType::Point);
    sync_scene(r, scene);
    Image before = render_view(r, scene, ViewSettings::from_scene(scene), 64, 64, 0);

    write("phong.frag", "#version 330 core\nvoid main() { broken }\n");
    std::string error;
    EXPECT_FALSE(r.reload_shaders(&error));
    EXPECT_NE(error.find("shaders/phong.frag:2"), std::string::npos) << error;
    Image after = render_view(r, scene, ViewSettings::from_scene(scene), 64, 64, 0);
    EXPECT_EQ(diff_images(before, after, {}).max, 0) << "the last good program still draws";
}

TEST(ShaderLog, MapsMesaAndNvidiaPositions) {
    std::vector<std::string> files{"phong.frag", "lighting.glsl"};
    EXPECT_EQ(map_log_to_files("1:12(5): error: x", files), "shaders/lighting.glsl:12: error: x");
    EXPECT_EQ(map_log_to_files("0(7) : error C1: y", files), "shaders/phong.frag:7: error C1: y");
}

// The renderer compiles specialised programs on first use (terms, specular
// model, light storage fixed at compile time). One that cannot compile, a
// file broken on disk since the last good build, leaves the generic program
// to draw: the image is still the reference's.
TEST_F(GlShaders, ASpecialisedProgramThatFailsFallsBackToTheGenericOne) {
    for (const auto& f : std::filesystem::directory_iterator(shader_dir()))
        std::filesystem::copy_file(f.path(), dir_ / f.path().filename());
    Renderer r(dir_.string());
    Scene scene = sphere_scene(LightType::Point);
    sync_scene(r, scene);
    ViewSettings ads = ViewSettings::from_scene(scene);
    Image before = render_view(r, scene, ads, 64, 64, 0);  // compiles the ads variant

    write("lighting.glsl", "#version 330 core\nbroken\n");  // every new variant fails now
    ViewSettings ad = ads;
    ad.terms = TermSet::AD;
    Image generic = render_view(r, scene, ad, 64, 64, 0);
    std::vector<ObjectGeometry> geometry{build_geometry(scene, scene.objects[0])};
    ReferenceOptions opt;
    opt.width = opt.height = 64;
    ReferenceImage ref = render_reference(scene, geometry, ad, opt);
    DiffStats d = diff_images(generic, ref.to_image(), comparable_mask(ref));
    EXPECT_LE(d.max, 2) << "the generic program draws the ad view";
    EXPECT_LT(d.mean, 0.1);
    Image again = render_view(r, scene, ads, 64, 64, 0);  // the compiled variant is kept
    EXPECT_EQ(diff_images(before, again, {}).max, 0);
}

// render, grid and bench build a generic program only when a draw needs one
// (Renderer::GenericPrograms::OnDemand): the specialised programs draw, and
// each generic one costs llvmpipe about 3 MiB (docs/performance.md).
TEST_F(GlShaders, OnDemandGenericProgramsAreBuiltOnlyWhenADrawNeedsOne) {
    Renderer eager(shader_dir());
    EXPECT_EQ(eager.generic_programs_built(), 5u) << "four passes and the shadow pass, at start";

    Renderer r(shader_dir(), Renderer::GenericPrograms::OnDemand);
    EXPECT_EQ(r.generic_programs_built(), 0u);
    Scene scene = sphere_scene(LightType::Point);
    sync_scene(r, scene);
    ViewSettings view = ViewSettings::from_scene(scene);
    Image specialised = render_view(r, scene, view, 64, 64, 0);
    EXPECT_EQ(r.generic_programs_built(), 0u) << "a specialised program drew it";
    r.set_specialised_programs(false);
    Image generic = render_view(r, scene, view, 64, 64, 0);
    EXPECT_EQ(r.generic_programs_built(), 1u) << "the Phong pass's only";
    EXPECT_LE(diff_images(specialised, generic, {}).max, 1);
    r.set_specialised_programs(true);
}

TEST_F(GlShaders, OnDemandBrokenFileFailsTheDrawWithFileAndLine) {
    for (const auto& f : std::filesystem::directory_iterator(shader_dir()))
        std::filesystem::copy_file(f.path(), dir_ / f.path().filename());
    write("phong.frag", "#version 330 core\nvoid main() { broken }\n");
    Renderer r(dir_.string(), Renderer::GenericPrograms::OnDemand);  // reads nothing yet: no throw
    Scene scene = sphere_scene(LightType::Point);
    sync_scene(r, scene);
    try {
        render_view(r, scene, ViewSettings::from_scene(scene), 64, 64, 0);
        FAIL() << "drew with a broken shader";
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("shaders/phong.frag:2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(Renderer(dir_.string()), ShaderError) << "AtStart finds it at once";
}
