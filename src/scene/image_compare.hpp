// The one image comparison of LightLab: two pictures of the same size, pixel
// by pixel, each pixel's difference the largest of |dR|, |dG|, |dB| in 8-bit
// levels (alpha is not compared), over an optional mask. The exercise
// checker (exercise/judge.hpp), the window's pitfall measurement
// (app/pitfall_visibility.hpp) and the GL tests (tests/gl/gl_test_support.hpp)
// all read their mean, max and where, p99 and counts over a threshold here.
// See also tests/cpu/test_image_compare.cpp.
#pragma once

#include "scene/image.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace lightlab {

struct ImageDifference {
    int compared = 0;    // pixels in the mask (all without one)
    double mean = 0.0;   // mean difference over the compared pixels; 0 when none
    int max = 0;         // the largest difference
    int x = -1, y = -1;  // its first pixel in row order (top row 0); -1 when nothing differs
    int p99 = 0;         // the 99th percentile, nearest rank (scene/percentile.hpp); 0 when none
    std::array<int, 256> histogram{};  // compared pixels by difference

    int over(int levels) const;             // compared pixels differing by more than `levels`
    double over_fraction(int levels) const;  // the same as a share of the compared pixels; 0 when none
};

// The difference of one pixel: the largest of |dR|, |dG|, |dB|.
inline int pixel_difference(const std::uint8_t* a, const std::uint8_t* b) {
    int d = 0;
    for (int c = 0; c < 3; ++c) {
        const int e = a[c] > b[c] ? a[c] - b[c] : b[c] - a[c];
        d = e > d ? e : d;
    }
    return d;
}

// Same width and height and at least RGB each (the channel counts may differ).
bool comparable(const Image& a, const Image& b);

// `mask`: one entry per pixel, row order from the top, non-zero where
// compared; empty compares every pixel. Images that are not comparable()
// are as different as can be: mean, max and p99 255, nothing compared.
// Throws std::invalid_argument for a mask of the wrong size.
ImageDifference compare_images(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask = {});

}  // namespace lightlab
