// Texture upload: the mipmap chain LightLab builds on the CPU (gpu/texture.cpp)
// holds 2x2 box averages, in linear light for sRGB textures, down to 1x1.
#include "gl_test_support.hpp"

#include "gpu/texture.hpp"
#include "lighting/lighting.hpp"

#include <cmath>

using namespace lightlab;
using namespace lightlab::test;

namespace {

class GlTextures : public GlTest {};

std::vector<std::uint8_t> level_of(const Texture& t, int level, int w, int h) {
    std::vector<std::uint8_t> px(std::size_t(w) * std::size_t(h) * 4);
    t.bind(0);
    GLint lw = 0, lh = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &lw);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &lh);
    EXPECT_EQ(lw, w);
    EXPECT_EQ(lh, h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    return px;
}

// 8x4 opaque: columns alternate 0 and 200 in red, green 100 everywhere.
Image stripes() {
    Image img(8, 4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* p = img.at(x, y);
            p[0] = x % 2 ? 200 : 0;
            p[1] = 100;
            p[2] = std::uint8_t(x * 30);
            p[3] = 255;
        }
    return img;
}

}  // namespace

TEST_F(GlTextures, MipmapLevelsAreBoxAverages) {
    Texture t(stripes());
    const auto l1 = level_of(t, 1, 4, 2);
    for (int i = 0; i < 4 * 2; ++i) {
        const int x = i % 4;
        EXPECT_NEAR(l1[std::size_t(4 * i)], 100, 1);  // (0 + 200) / 2
        EXPECT_NEAR(l1[std::size_t(4 * i + 1)], 100, 1);
        EXPECT_NEAR(l1[std::size_t(4 * i + 2)], (2 * x * 30 + (2 * x + 1) * 30) / 2.0, 1);
        EXPECT_EQ(l1[std::size_t(4 * i + 3)], 255);
    }
    const auto last = level_of(t, 3, 1, 1);  // 8x4 -> 4x2 -> 2x1 -> 1x1
    EXPECT_NEAR(last[0], 100, 1);
    EXPECT_NEAR(last[2], 105, 2);  // the mean of 0, 30, ..., 210
}

TEST_F(GlTextures, SrgbMipmapsAverageInLinearLight) {
    Texture t(stripes(), /*srgb=*/true);
    const auto l1 = level_of(t, 1, 4, 2);
    // sRGB 0 and 200 average to linear (0 + 0.578) / 2 = 0.289, sRGB ~146, not 100.
    const float expected = 255.0f * linear_to_srgb(0.5f * srgb_to_linear(200.0f / 255.0f));
    EXPECT_NEAR(l1[0], expected, 1.5f);
    EXPECT_GT(l1[0], 130);
}

// A TexturePair makes its sRGB decoding on first use, from the linear one's
// level 0: it must equal a texture made from the image directly, mipmaps
// included, and leave the texture bindings as they were.
TEST_F(GlTextures, SrgbDecodingMadeOnFirstUseEqualsTheDirectOne) {
    for (int channels : {3, 4}) {
        Image img(13, 7, channels);
        for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = std::uint8_t((i * 37 + 11) % 256);
        TexturePair pair(img);
        EXPECT_FALSE(pair.has_srgb());
        Texture sentinel(stripes());
        sentinel.bind(5);  // unit 5 active, the sentinel bound there
        const Texture& made = pair.srgb();
        GLint active = 0, bound = 0;
        glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
        EXPECT_EQ(active, GL_TEXTURE0 + 5);
        EXPECT_EQ(GLuint(bound), sentinel.id()) << "the unit's binding survives";
        EXPECT_TRUE(pair.has_srgb());
        EXPECT_EQ(pair.srgb().id(), made.id()) << "made once";
        EXPECT_NE(made.id(), pair.linear().id());
        Texture direct(img, true);
        for (int level = 0, w = 13, h = 7;; ++level) {
            EXPECT_EQ(level_of(made, level, w, h), level_of(direct, level, w, h))
                << channels << " channels, level " << level;
            if (w == 1 && h == 1) break;
            w = std::max(1, w / 2);
            h = std::max(1, h / 2);
        }
        glActiveTexture(GL_TEXTURE0);
    }
}
