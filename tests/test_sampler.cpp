#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "reference/sampler.h"

namespace ssao::sampling {
namespace {

TEST(Sampler, SobolLeadingPoints) {
    const float expected0[] = {0, 0.5f, 0.25f, 0.75f, 0.125f};
    const float expected1[] = {0, 0.5f, 0.75f, 0.25f, 0.625f};
    for (std::uint32_t i = 0; i < 5; ++i) {
        EXPECT_FLOAT_EQ(to_unit_float(sobol_dim0(i)), expected0[i]) << i;
        EXPECT_FLOAT_EQ(to_unit_float(sobol_dim1(i)), expected1[i]) << i;
    }
}

// Every elementary interval of area 1/16 holds exactly one of 16 points.
void expect_net(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pts) {
    for (int bits0 = 0; bits0 <= 4; ++bits0) {
        std::set<std::pair<std::uint64_t, std::uint64_t>> cells;
        for (const auto& [a, b] : pts) {
            cells.insert({std::uint64_t{a} >> (32 - bits0), std::uint64_t{b} >> (28 + bits0)});
        }
        EXPECT_EQ(cells.size(), 16u) << "partition " << (1 << bits0) << "x" << (16 >> bits0);
    }
}

TEST(Sampler, ScrambledBatchesStayNets) {
    for (std::uint32_t seed : {1u, 0xdeadbeefu, 12345u}) {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> pts;
        for (std::uint32_t i = 0; i < 16; ++i) {
            pts.push_back({nested_scramble(sobol_dim0(i), seed),
                           nested_scramble(sobol_dim1(i), seed * 7 + 1)});
        }
        expect_net(pts);
    }
}

// A scrambled point is uniform over seeds: its mean is 1/2 and its second
// moment 1/3, within 4 standard errors over 200000 seeds.
TEST(Sampler, ScrambledPointIsUniformOverSeeds) {
    const int n = 200000;
    for (std::uint32_t value : {0u, sobol_dim1(3), 0x80000000u}) {
        double sum = 0;
        double sum2 = 0;
        std::uint32_t seed = 0x9e3779b9u;
        for (int i = 0; i < n; ++i) {
            seed = seed * 747796405u + 2891336453u; // an LCG is enough to vary the seed
            const double u = to_unit_float(nested_scramble(value, seed));
            sum += u;
            sum2 += u * u;
        }
        EXPECT_NEAR(sum / n, 0.5, 4 * std::sqrt(1.0 / 12 / n));
        EXPECT_NEAR(sum2 / n, 1.0 / 3, 4 * std::sqrt(4.0 / 45 / n));
    }
}

TEST(Sampler, HemisphereMapsStayOnTheUnitHemisphere) {
    for (float u0 : {0.0f, 1e-7f, 0.5f, 0.99999994f}) {
        for (float u1 : {0.0f, 0.25f, 0.99999994f}) {
            for (const glm::vec3 d : {cosine_hemisphere(u0, u1), uniform_hemisphere(u0, u1)}) {
                EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
                EXPECT_GE(d.z, 0.0f);
            }
        }
    }
}

TEST(Sampler, OrthonormalBasis) {
    for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(1, 0, 0),
                              glm::normalize(glm::vec3(0.3f, -0.5f, 1e-8f))}) {
        glm::vec3 t;
        glm::vec3 b;
        orthonormal_basis(n, t, b);
        EXPECT_NEAR(glm::dot(t, n), 0, 1e-6);
        EXPECT_NEAR(glm::dot(b, n), 0, 1e-6);
        EXPECT_NEAR(glm::dot(t, b), 0, 1e-6);
        EXPECT_NEAR(glm::length(t), 1, 1e-6);
        EXPECT_NEAR(glm::length(b), 1, 1e-6);
    }
}

} // namespace
} // namespace ssao::sampling

namespace ssao::sampling {
namespace {

TEST(Sampler, CosSinTurnMatchesLibm) {
    double worst = 0;
    for (std::uint32_t k = 0; k < (1u << 20); ++k) {
        const std::uint32_t turn = k * 4099u + (k << 12);
        float c;
        float s;
        cos_sin_turn(turn, c, s);
        // The angle it represents: 26 leading bits (2 for the quadrant).
        const double angle = 2 * M_PI * (static_cast<double>(turn >> 6) * 0x1p-26);
        worst = std::max({worst, std::abs(c - std::cos(angle)), std::abs(s - std::sin(angle))});
    }
    EXPECT_LT(worst, 3e-7); // float rounding plus the polynomials' truncation (6e-8)
}

TEST(Sampler, ReverseBits) {
    EXPECT_EQ(reverse_bits(1u), 0x80000000u);
    EXPECT_EQ(reverse_bits(0x12345678u), 0x1e6a2c48u);
    for (std::uint32_t x : {0u, 7u, 0xdeadbeefu, 0xffffffffu}) {
        EXPECT_EQ(reverse_bits(reverse_bits(x)), x);
    }
}

} // namespace
} // namespace ssao::sampling
