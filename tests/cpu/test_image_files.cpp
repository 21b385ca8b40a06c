// Texture files of the corpus through load_image (scene/image.hpp): every
// format and kind, and the broken ones refused with one line naming them.
#include "scene/image.hpp"

#include "cpu_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lightlab {
namespace {

using lightlab::test::data;

TEST(ImageFiles, EveryFormatGivesTheSameChecker) {
    Image png = load_image(data("textures/checker.png"));
    ASSERT_EQ(png.width, 16);
    ASSERT_EQ(png.channels, 4);
    EXPECT_EQ(png.at(0, 0)[0], 230);
    EXPECT_EQ(png.at(4, 0)[1], 250);
    for (const char* rel : {"textures/checker.tga", "textures/checker.bmp", "textures/checker.jpg"}) {
        SCOPED_TRACE(rel);
        Image img = load_image(data(rel));
        ASSERT_EQ(img.width, 16);
        ASSERT_EQ(img.height, 16);
        const int tolerance = std::string(rel).ends_with(".jpg") ? 40 : 0;  // JPEG is lossy at the edges
        for (int y = 1; y < 16; y += 4)
            for (int x = 1; x < 16; x += 4)
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(x, y)[c], png.at(x, y)[c], tolerance);
    }
}

TEST(ImageFiles, GreyAlphaAndOddSizesBecomeRgba) {
    Image grey = load_image(data("textures/grey.png"));
    EXPECT_EQ(grey.channels, 4);
    EXPECT_EQ(grey.at(0, 0)[0], 200);
    EXPECT_EQ(grey.at(0, 0)[1], 200);
    EXPECT_EQ(grey.at(0, 0)[3], 255);
    Image ga = load_image(data("textures/grey_alpha.png"));
    EXPECT_EQ(ga.at(1, 0)[2], 30);
    EXPECT_EQ(ga.at(1, 0)[3], 100);
    Image npot = load_image(data("textures/npot.png"));
    EXPECT_EQ(npot.width, 5);
    EXPECT_EQ(npot.height, 3);
    EXPECT_EQ(npot.at(1, 0)[1], 255);  // green on odd texels
}

void expect_refused(const std::string& rel, const std::string& problem) {
    test::expect_refused<ImageError>([](const std::string& path) { load_image(path); }, data(rel), problem);
}

TEST(ImageFiles, BrokenImagesAreRefusedWithTheFileName) {
    expect_refused("textures/nosuch.png", "No such file");
    expect_refused("textures", "is a directory");
    expect_refused("broken/empty.obj", "empty file");
    expect_refused("broken/garbage.png", "not a readable image");
    expect_refused("broken/text.png", "not a readable image");
    expect_refused("broken/truncated.png", "");
    // The header claims 9000x9000: refused before any pixel is decoded.
    expect_refused("broken/huge_claim.png", "larger than the limit");
    // A 94-byte PNG whose second IDAT chunk claims 1.2 GB: refused before
    // stb_image allocates for it (fuzz_texture_decode found it).
    expect_refused("broken/chunk_claim.png", "a PNG chunk of 1224736781 bytes runs past the end of the file");
}

// stb_image's 16-bit PNM decoding crashed (fuzz_texture_decode): such a
// file, whole and well formed, is refused with one line; 8 bits decode.
TEST(ImageFiles, SixteenBitPnmIsRefusedAndEightBitDecodes) {
    std::string wide = "P6 2 2 65535\n" + std::string(2 * 2 * 3 * 2, '\x40');
    try {
        decode_image("wide.ppm", std::span(reinterpret_cast<const std::uint8_t*>(wide.data()), wide.size()));
        ADD_FAILURE() << "a 16-bit PNM was decoded";
    } catch (const ImageError& e) {
        EXPECT_EQ(std::string(e.what()), "wide.ppm: not a readable image (a 16-bit PNM; save it with 8 bits per channel)");
    }
    std::string narrow = "P6 2 2 255\n" + std::string(2 * 2 * 3, '\x40');
    Image img = decode_image("narrow.ppm", std::span(reinterpret_cast<const std::uint8_t*>(narrow.data()), narrow.size()));
    EXPECT_EQ(img.width, 2);
    EXPECT_EQ(img.at(1, 1)[0], 0x40);
}

TEST(ImageFiles, ResizeToFitKeepsTheAspectAndTheColour) {
    Image img(300, 100, 4);
    for (std::size_t i = 0; i < img.pixels.size(); i += 4)
        img.pixels[i] = 10, img.pixels[i + 1] = 200, img.pixels[i + 2] = 30, img.pixels[i + 3] = 255;
    Image small = resize_to_fit(img, 64);
    EXPECT_EQ(small.width, 64);
    EXPECT_EQ(small.height, 21);
    EXPECT_NEAR(small.at(10, 10)[1], 200, 1);
    Image same = resize_to_fit(img, 300);
    EXPECT_EQ(same.width, 300);
    EXPECT_EQ(same.pixels, img.pixels);
}

}  // namespace
}  // namespace lightlab
