#include <random>

#include <gtest/gtest.h>

#include "bootstrap.h"

namespace ssao::metrics {
namespace {

// A 128 x 128 grey pair: reference 0.5, test 0.5 + Gaussian noise of sigma.
Pair noisy_pair(double sigma, std::uint64_t seed) {
    const int n = 128;
    Planes ref{n, n, {std::vector<float>(static_cast<std::size_t>(n) * n, 0.5f)}};
    Planes test = ref;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    for (float& v : test.c[0]) {
        v = static_cast<float>(0.5 + noise(rng));
    }
    return make_pair(Encoding::LinearGrey, ref, test, nullptr, nullptr, "ref", "test");
}

// The 95% interval covers the true RMSE in about 95% of 60 independent
// images (binomial: 95% +- 3 standard errors of 2.8% each).
TEST(Bootstrap, IntervalCoversTheTrueRmse) {
    int covered = 0;
    const int trials = 60;
    for (int t = 0; t < trials; ++t) {
        const Interval i =
            rmse_interval(block_errors(noisy_pair(0.1, 100 + static_cast<std::uint64_t>(t)), 16));
        EXPECT_LT(i.low, i.high);
        covered += i.low <= 0.1 && 0.1 <= i.high;
    }
    EXPECT_GE(covered, static_cast<int>(0.95 * trials - 3 * std::sqrt(0.95 * 0.05 * trials)));
}

TEST(Bootstrap, PairedDifferenceSeparatesDifferentErrorsOnly) {
    const BlockErrors a = block_errors(noisy_pair(0.10, 1), 16);
    const BlockErrors b = block_errors(noisy_pair(0.12, 2), 16);
    const Interval ab = paired_difference_interval(a, b);
    EXPECT_LT(ab.high, 0.0); // a is better, significantly
    const Interval aa = paired_difference_interval(a, a);
    EXPECT_EQ(aa.low, 0.0);
    EXPECT_EQ(aa.high, 0.0);
}

} // namespace
} // namespace ssao::metrics
