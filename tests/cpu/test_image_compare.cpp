// compare_images() (scene/image_compare.hpp) on small hand-made images:
// the mean, max and where, p99 and counts over a threshold counted by hand,
// with and without a mask.
#include "scene/image_compare.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace lightlab;

namespace {

// 10x10 RGBA, black against: row 1 five levels of red; (5,5) R 4, G 9, B 2
// (the pixel's difference is its largest channel, 9); (0,9) 20; (3,2) 50;
// (7,5) 60; (9,9) alpha only, which is not compared. 86 pixels equal.
Image ten_by_ten() {
    Image b(10, 10, 4);
    for (int x = 0; x < 10; ++x) b.at(x, 1)[0] = 5;
    b.at(5, 5)[0] = 4, b.at(5, 5)[1] = 9, b.at(5, 5)[2] = 2;
    b.at(0, 9)[0] = 20;
    b.at(3, 2)[1] = 50;
    b.at(7, 5)[2] = 60;
    b.at(9, 9)[3] = 200;
    return b;
}

}  // namespace

TEST(ImageCompare, MeanMaxWhereP99AndCountsOverAllPixels) {
    const ImageDifference d = compare_images(Image(10, 10, 4), ten_by_ten());
    EXPECT_EQ(d.compared, 100);
    EXPECT_DOUBLE_EQ(d.mean, (10 * 5 + 9 + 20 + 50 + 60) / 100.0);
    EXPECT_EQ(d.max, 60);
    EXPECT_EQ(d.x, 7);
    EXPECT_EQ(d.y, 5);
    EXPECT_EQ(d.p99, 50);  // rank 99 of 100: the second largest
    EXPECT_EQ(d.over(4), 14);
    EXPECT_EQ(d.over(5), 4);  // more than, not at least
    EXPECT_EQ(d.over(59), 1);
    EXPECT_EQ(d.over(60), 0);
    EXPECT_DOUBLE_EQ(d.over_fraction(4), 0.14);
    EXPECT_EQ(d.histogram[0], 86);
    EXPECT_EQ(d.histogram[5], 10);
    EXPECT_EQ(d.histogram[9], 1);
}

TEST(ImageCompare, OnlyTheMaskedPixelsCount) {
    std::vector<std::uint8_t> mask(100, 1);
    for (int y = 0; y < 10; ++y) mask[std::size_t(y) * 10 + 7] = 0;  // column 7 out: (7,5) and (7,1)
    const ImageDifference d = compare_images(Image(10, 10, 4), ten_by_ten(), mask);
    EXPECT_EQ(d.compared, 90);
    EXPECT_DOUBLE_EQ(d.mean, (9 * 5 + 9 + 20 + 50) / 90.0);
    EXPECT_EQ(d.max, 50);
    EXPECT_EQ(d.x, 3);
    EXPECT_EQ(d.y, 2);
    EXPECT_EQ(d.p99, 50);  // rank ceil(89.1) = 90 of 90
    EXPECT_EQ(d.over(4), 12);
    EXPECT_EQ(d.over(5), 3);
    EXPECT_DOUBLE_EQ(d.over_fraction(5), 3 / 90.0);
}

TEST(ImageCompare, TheFirstLargestPixelInRowOrderIsWhere) {
    Image a(3, 2, 3), b(3, 2, 4);  // RGB against RGBA: the channel counts may differ
    b.at(2, 0)[0] = 7;
    b.at(0, 1)[1] = 7;
    a.at(1, 1)[2] = 3;
    const ImageDifference d = compare_images(a, b);
    EXPECT_EQ(d.max, 7);
    EXPECT_EQ(d.x, 2);
    EXPECT_EQ(d.y, 0);
    EXPECT_EQ(d.p99, 7);
    EXPECT_DOUBLE_EQ(d.mean, 17 / 6.0);
    EXPECT_EQ(pixel_difference(a.at(1, 1), b.at(1, 1)), 3);
}

TEST(ImageCompare, EqualImagesAndAnEmptyMaskDifferNowhere) {
    const Image a = ten_by_ten();
    const ImageDifference same = compare_images(a, a);
    EXPECT_EQ(same.compared, 100);
    EXPECT_EQ(same.max, 0);
    EXPECT_EQ(same.x, -1);
    EXPECT_EQ(same.y, -1);
    EXPECT_EQ(same.mean, 0.0);
    EXPECT_EQ(same.p99, 0);
    EXPECT_EQ(same.over(0), 0);

    const ImageDifference none = compare_images(Image(10, 10, 4), a, std::vector<std::uint8_t>(100, 0));
    EXPECT_EQ(none.compared, 0);
    EXPECT_EQ(none.mean, 0.0);
    EXPECT_EQ(none.max, 0);
    EXPECT_EQ(none.p99, 0);
    EXPECT_EQ(none.over_fraction(0), 0.0);
}

TEST(ImageCompare, ImagesThatCannotBeComparedAreAsDifferentAsCanBe) {
    EXPECT_FALSE(comparable(Image(3, 2, 4), Image(2, 3, 4)));
    EXPECT_FALSE(comparable(Image(3, 2, 1), Image(3, 2, 1)));
    const ImageDifference d = compare_images(Image(3, 2, 4), Image(4, 2, 4));
    EXPECT_EQ(d.compared, 0);
    EXPECT_EQ(d.mean, 255.0);
    EXPECT_EQ(d.max, 255);
    EXPECT_EQ(d.p99, 255);
    EXPECT_THROW(compare_images(Image(3, 2, 4), Image(3, 2, 4), std::vector<std::uint8_t>(5, 1)),
                 std::invalid_argument);
}
