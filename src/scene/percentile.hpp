// The one percentile of the timings LightLab reports (bench, the window's
// --timing, bench/baseline.cpp): the nearest rank. The p-th percentile of n
// values is the smallest value that at least p% of them are less than or
// equal to: the value of rank ceil(p * n / 100) in ascending order (rank 1
// for p = 0). It is always one of the values, never an interpolation, so
// the median of an even count is the lower of the two middle values.
// See also tests/cpu/test_percentile.cpp.
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace lightlab {

// `percent` in 0..100 (whole numbers: the rank is exact integer arithmetic).
// Throws std::invalid_argument for no values or a percent out of range.
inline double percentile(std::vector<double> values, int percent) {
    if (values.empty()) throw std::invalid_argument("percentile of no values");
    if (percent < 0 || percent > 100) throw std::invalid_argument("percentile outside 0..100");
    const std::size_t n = values.size();
    const std::size_t rank = std::max<std::size_t>(1, (static_cast<std::size_t>(percent) * n + 99) / 100);
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank - 1), values.end());
    return values[rank - 1];
}

}  // namespace lightlab
