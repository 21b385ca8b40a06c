// The one image comparison (see image_compare.hpp).
#include "scene/image_compare.hpp"

#include "scene/percentile.hpp"

#include <stdexcept>

namespace lightlab {

int ImageDifference::over(int levels) const {
    int n = 0;
    for (int d = levels < 0 ? 0 : levels + 1; d < int(histogram.size()); ++d) n += histogram[std::size_t(d)];
    return n;
}

double ImageDifference::over_fraction(int levels) const { return compared ? double(over(levels)) / compared : 0.0; }

bool comparable(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels >= 3 && b.channels >= 3;
}

ImageDifference compare_images(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
    ImageDifference d;
    if (!comparable(a, b)) {
        d.mean = d.max = d.p99 = 255;
        return d;
    }
    if (!mask.empty() && mask.size() != std::size_t(a.width) * std::size_t(a.height))
        throw std::invalid_argument("compare_images: the mask is not one entry per pixel");
    long long sum = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!mask.empty() && !mask[std::size_t(y) * std::size_t(a.width) + std::size_t(x)]) continue;
            const int e = pixel_difference(a.at(x, y), b.at(x, y));
            ++d.histogram[std::size_t(e)];
            ++d.compared;
            sum += e;
            if (e > d.max) {  // strictly: the first pixel of the largest
                d.max = e;
                d.x = x;
                d.y = y;
            }
        }
    if (d.compared == 0) return d;
    d.mean = double(sum) / d.compared;
    d.p99 = percentile_of_counts(d.histogram, 99);
    return d;
}

}  // namespace lightlab
