// GL tests of real files (tests/data): loaded models and textures of every
// format render as the CPU reference draws them; a texture over the GPU's
// limit is scaled with a warning; a missing one is a checker; the KHR_debug
// hook really fails a test on a GL error.
// Tolerances as in test_gl_images.cpp (see there for why).
#include "gl_test_support.hpp"

#include "app/load_progress.hpp"
#include "scene/model_loader.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace lightlab;
using namespace lightlab::test;

namespace {

std::string data(const std::string& rel) { return std::string(LIGHTLAB_TEST_DATA) + "/" + rel; }

constexpr Tolerance kUntextured{};


// Pixels that differ from the background: the model is really there.
int drawn_pixels(const Image& img, glm::vec3 background) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(img.at(x, y)[c] - int(background[c] * 255.0f + 0.5f)) > 2) {
                    ++n;
                    break;
                }
    return n;
}

Scene model_scene(const std::string& mesh, bool fit = true) {
    Scene s = sphere_scene(LightType::Point);
    s.objects.clear();
    Object o;
    o.shape = ShapeKind::Mesh;
    o.params.mesh = mesh;
    o.params.fit = fit;
    o.transform.rotate_axis = {1.0f, 1.0f, 0.0f};
    o.transform.rotate_degrees = 30.0f;  // see three sides of a box
    o.transform.scale = glm::vec3(2.0f);
    s.objects.push_back(o);
    return s;
}

class GlFiles : public GlTest {};

TEST_F(GlFiles, ProvokedGlErrorIsCaughtByTheDebugHook) {
    glEnable(0xDEAD);  // GL_INVALID_ENUM
    EXPECT_THROW(check_gl_errors(), std::runtime_error);
    EXPECT_NO_THROW(check_gl_errors());  // reported once, then cleared (TearDown stays green)
}

TEST_F(GlFiles, ModelsOfEveryFormatMatchTheReference) {
    for (const char* rel : {"models/cylinder.obj", "models/two_parts.obj", "models/cube_flipped.obj",
                            "models/tetra_binary.ply", "models/tetra_ascii.stl", "models/two_triangles.glb"}) {
        SCOPED_TRACE(rel);
        for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
            Scene s = model_scene(data(rel));
            ViewSettings v = ViewSettings::from_scene(s);
            v.shading = mode;
            Rendered r = render_both(s, v, 96, 72);
            EXPECT_GT(drawn_pixels(r.gpu, s.background), 300) << "the fitted model fills part of the view";
            std::string name = test_name() + "-" + std::filesystem::path(rel).stem().string() + "-" + to_string(mode);
            expect_matches_reference(r, name, kUntextured);
        }
    }
}

TEST_F(GlFiles, TexturedObjCubeMatchesTheReference) {
    Scene s = model_scene(data("models/cube.obj"));  // map_Kd ../textures/checker.png
    // Large enough that the 16x16 texture is magnified (the reference samples
    // the base level; mipmaps would differ).
    Rendered r = render_both(s, ViewSettings::from_scene(s), 240, 180);
    expect_matches_reference(r, test_name(), kTextured);
}

// A .glb whose base colour (and emissive) texture is a PNG inside the file,
// and a .gltf with it as a data URI (tests/data/make_corpus.py): the quad
// shows the red/white checker as the CPU reference draws it (the reference
// reads the same extracted file), with no warning.
TEST_F(GlFiles, EmbeddedGltfTexturesMatchTheReference) {
    for (const char* rel : {"models/textured_quad.glb", "models/textured_quad_data_uri.gltf"}) {
        SCOPED_TRACE(rel);
        Scene s = model_scene(data(rel));
        s.objects[0].transform.rotate_degrees = 20.0f;
        std::vector<std::string> warnings = sync_scene(s);
        EXPECT_TRUE(warnings.empty()) << warnings[0];
        // Magnified, as the other textured tests (the reference samples the base level).
        Rendered r = render_both(s, ViewSettings::from_scene(s), 240, 180);
        expect_matches_reference(r, test_name() + "-" + std::filesystem::path(rel).extension().string().substr(1),
                                 kTextured);
        int red = 0, white = 0;  // the checker's two colours, lit: strongly red pixels and grey-white ones
        for (int y = 0; y < r.gpu.height; ++y)
            for (int x = 0; x < r.gpu.width; ++x) {
                const std::uint8_t* p = r.gpu.at(x, y);
                if (p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]) ++red;
                else if (p[0] > 120 && std::abs(p[0] - p[1]) < 12 && std::abs(p[1] - p[2]) < 12) ++white;
            }
        EXPECT_GT(red, 500) << "the checker's red squares are drawn";
        EXPECT_GT(white, 500) << "and its white ones";
    }
}

// The window's background load hands its geometry over (scene/geometry_job.hpp):
// sync() uses what it was given for that key instead of reading the file
// (here one that does not exist), once.
TEST_F(GlFiles, ProvidedGeometryIsUsedInsteadOfLoadingTheFile) {
    Scene s = model_scene(data("models/nosuch.obj"), false);
    assets().provide(geometry_key(s, s.objects[0]), load_model(data("models/cube.obj")));
    EXPECT_NO_THROW(sync_scene(s));
    EXPECT_EQ(renderer().triangle_count(), 12u);
    s.objects[0].params.fit = true;  // another key: nothing given for it, so the file is read (and missing)
    EXPECT_THROW(sync_scene(s), GeometryError);
    EXPECT_EQ(renderer().triangle_count(), 12u) << "the previous state stays";
}

TEST_F(GlFiles, TexturesOfEveryFormatAndKind) {
    for (const char* rel : {"textures/checker.png", "textures/checker.jpg", "textures/checker.tga",
                            "textures/checker.bmp", "textures/grey.png", "textures/grey_alpha.png",
                            "textures/npot.png", "textures/rgba.png"}) {
        SCOPED_TRACE(rel);
        Scene s = plane_scene(1);
        s.objects[0].material.texture = data(rel);
        s.objects[0].material.lighting.ambient = glm::vec3(0.6f);
        EXPECT_TRUE(sync_scene(s).empty()) << "no warning for a good texture";
        Rendered r = render_both(s, ViewSettings::from_scene(s), 64, 64);
        expect_matches_reference(r, test_name() + "-" + std::filesystem::path(rel).filename().string(), kTextured);
    }
}

TEST_F(GlFiles, MissingTextureWarnsAndShowsTheChecker) {
    Scene s = plane_scene(1);
    s.objects[0].material.texture = data("textures/nosuch.png");
    std::vector<std::string> w = sync_scene(s);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("nosuch.png"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("checker"), std::string::npos) << w[0];
    // The 64x64 checker, magnified (see above).
    Rendered r = render_both(s, ViewSettings::from_scene(s), 200, 200);
    expect_matches_reference(r, test_name(), kTextured);  // the reference draws the same checker
}

TEST_F(GlFiles, TextureLargerThanTheGpuLimitIsScaledWithAWarning) {
    const int limit = Texture::max_side();
    if (limit >= kMaxImageSide) GTEST_SKIP() << "GL_MAX_TEXTURE_SIZE " << limit << " >= our file limit";
    // A strip one texel taller than the GPU allows (small as a PNG).
    Image tall(2, limit + 1, 4);
    for (int y = 0; y < tall.height; ++y)
        for (int x = 0; x < 2; ++x) {
            std::uint8_t* p = tall.at(x, y);
            p[0] = 200, p[1] = std::uint8_t(y * 255 / tall.height), p[2] = 40, p[3] = 255;
        }
    std::filesystem::create_directories(LIGHTLAB_TEST_OUT);
    const std::string path = std::string(LIGHTLAB_TEST_OUT) + "/tall-texture.png";
    write_png(tall, path);
    Scene s = plane_scene(1);
    s.objects[0].material.texture = path;
    std::vector<std::string> w = sync_scene(s);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("larger than this GPU's limit"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("scaled down"), std::string::npos) << w[0];
    Image frame = render_view(renderer(), s, ViewSettings::from_scene(s), 32, 32, 0);
    EXPECT_GT(drawn_pixels(frame, s.background), 100);
}

// The command line's progress line (no GL needed; lives here because it is
// app code, which only the GL tests link).
TEST(StderrLoadProgress, SilentForFastLoadsThenALinePerTenPercent) {
    char* buf = nullptr;
    std::size_t len = 0;
    std::FILE* f = open_memstream(&buf, &len);
    {
        StderrLoadProgress fast(1.0, f);
        fast("small.obj", 0.5f);
        fast("small.obj", 1.0f);
    }
    std::fflush(f);
    EXPECT_EQ(len, 0u) << "a load under a second prints nothing";
    StderrLoadProgress slow(0.0, f);
    for (int i = 0; i <= 100; ++i) slow("big.obj", float(i) / 100.0f);
    std::fflush(f);
    std::string out(buf, len);
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 11) << out;  // 0%, 10%, ..., 100%
    EXPECT_NE(out.find("loading big.obj: 50%\n"), std::string::npos) << out;
    EXPECT_NE(out.find("loading big.obj: 100%\n"), std::string::npos) << out;
    EXPECT_TRUE(slow.printed());
    std::fclose(f);
    std::free(buf);
}

}  // namespace
