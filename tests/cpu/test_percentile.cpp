// percentile() (scene/percentile.hpp): the nearest rank, checked against
// hand-counted ranks.
#include "scene/percentile.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numeric>
#include <random>

using lightlab::percentile;
using lightlab::percentile_of_counts;

namespace {

// 1, 2, ..., n in a shuffled order: the value of rank r is r.
std::vector<double> shuffled(int n) {
    std::vector<double> v(static_cast<std::size_t>(n));
    std::iota(v.begin(), v.end(), 1.0);
    std::shuffle(v.begin(), v.end(), std::mt19937(42));
    return v;
}

TEST(Percentile, IsTheNearestRank) {
    EXPECT_EQ(percentile(shuffled(100), 95), 95.0);  // ceil(95 * 100 / 100) = 95
    EXPECT_EQ(percentile(shuffled(20), 95), 19.0);   // ceil(19.0)
    EXPECT_EQ(percentile(shuffled(21), 95), 20.0);   // ceil(19.95)
    EXPECT_EQ(percentile(shuffled(10), 95), 10.0);   // ceil(9.5)
    EXPECT_EQ(percentile(shuffled(7), 30), 3.0);     // ceil(2.1)
}

TEST(Percentile, MedianOfAnEvenCountIsTheLowerMiddleValue) {
    EXPECT_EQ(percentile(shuffled(100), 50), 50.0);
    EXPECT_EQ(percentile(shuffled(4), 50), 2.0);
    EXPECT_EQ(percentile(shuffled(5), 50), 3.0);
}

TEST(Percentile, EndsAreTheSmallestAndLargest) {
    EXPECT_EQ(percentile(shuffled(9), 0), 1.0);
    EXPECT_EQ(percentile(shuffled(9), 100), 9.0);
    EXPECT_EQ(percentile({7.5}, 0), 7.5);
    EXPECT_EQ(percentile({7.5}, 95), 7.5);
}

TEST(Percentile, RefusesNoValuesAndPercentsOutOfRange) {
    EXPECT_THROW(percentile({}, 50), std::invalid_argument);
    EXPECT_THROW(percentile({1.0}, -1), std::invalid_argument);
    EXPECT_THROW(percentile({1.0}, 101), std::invalid_argument);
}

}  // namespace

// A histogram's percentile (scene/image_compare's p99) is the values' own,
// at every percent, for counts with gaps and a single tall bin.
TEST(Percentile, OfCountsIsThePercentileOfTheValuesCounted) {
    const std::array<int, 8> counts{3, 0, 1, 0, 0, 40, 2, 1};
    std::vector<double> values;
    for (std::size_t v = 0; v < counts.size(); ++v) values.insert(values.end(), std::size_t(counts[v]), double(v));
    for (int p = 0; p <= 100; ++p) EXPECT_EQ(percentile_of_counts(counts, p), int(percentile(values, p))) << p;
    EXPECT_THROW(percentile_of_counts(std::array<int, 3>{}, 50), std::invalid_argument);
}
