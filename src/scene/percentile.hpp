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
// The rank (1-based, ascending) of the p-th percentile of n values.
inline std::size_t percentile_rank(std::size_t n, int percent) {
    if (n == 0) throw std::invalid_argument("percentile of no values");
    if (percent < 0 || percent > 100) throw std::invalid_argument("percentile outside 0..100");
    return std::max<std::size_t>(1, (static_cast<std::size_t>(percent) * n + 99) / 100);
}

inline double percentile(std::vector<double> values, int percent) {
    const std::size_t rank = percentile_rank(values.size(), percent);
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank - 1), values.end());
    return values[rank - 1];
}

// The same percentile of values 0..counts.size()-1 given as how many times
// each occurs (a histogram): the value of that rank, without the values.
template <typename Counts>
int percentile_of_counts(const Counts& counts, int percent) {
    std::size_t n = 0;
    for (auto c : counts) n += static_cast<std::size_t>(c);
    const std::size_t rank = percentile_rank(n, percent);
    std::size_t seen = 0;
    for (std::size_t v = 0; v < counts.size(); ++v)
        if ((seen += static_cast<std::size_t>(counts[v])) >= rank) return static_cast<int>(v);
    return static_cast<int>(counts.size()) - 1;  // not reached: rank <= n
}

}  // namespace lightlab
