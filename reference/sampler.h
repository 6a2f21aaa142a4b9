// Low-discrepancy hemisphere directions for the reference.
//
// Each pixel's rays are split into B batches; batch b uses the first n_b
// points of the 2-D Sobol (0,2)-sequence, randomised by a nested scramble
// seeded per (pixel, batch, definition, dimension). The scramble is a
// bijection in which every output bit depends only on the input bits above
// it (a nested, Owen-type permutation, so nets stay nets), and it starts by
// adding a uniform seed, so every scrambled point is exactly uniform. The
// batches are therefore independent unbiased estimates, and the spread of
// their means gives the standard error; the plain variance of the rays
// would not, because low-discrepancy points are not independent.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace ssao::sampling {

inline std::uint32_t reverse_bits(std::uint32_t x) {
    x = __builtin_bswap32(x);
    x = ((x & 0x0f0f0f0fu) << 4) | ((x >> 4) & 0x0f0f0f0fu);
    x = ((x & 0x33333333u) << 2) | ((x >> 2) & 0x33333333u);
    x = ((x & 0x55555555u) << 1) | ((x >> 1) & 0x55555555u);
    return x;
}

// Sobol dimension 0 is the base-2 radical inverse of the index.
inline std::uint32_t sobol_dim0(std::uint32_t index) {
    return reverse_bits(index);
}

// Sobol dimension 1: its generator matrix is Pascal's triangle mod 2.
inline std::uint32_t sobol_dim1(std::uint32_t index) {
    std::uint32_t result = 0;
    for (std::uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1) {
        if (index & 1u) {
            result ^= v;
        }
    }
    return result;
}

// Nested scramble of a 32-bit fixed-point coordinate. Working on the
// bit-reversed value, additions and multiplications by even constants only
// carry information from lower to higher bits, i.e. from the coordinate's
// leading digits to its trailing ones.
inline std::uint32_t nested_scramble(std::uint32_t value, std::uint32_t seed) {
    std::uint32_t x = reverse_bits(value);
    x += seed;
    x ^= x * 0xa3c59ac2u;
    x += seed >> 1 | 1u;
    x ^= x * 0x3e8b5d14u;
    x ^= x * 0x6f4f2a16u;
    return reverse_bits(x);
}

// [0, 1) from the 24 leading bits, so that 1 is never reached in float.
inline float to_unit_float(std::uint32_t x) {
    return static_cast<float>(x >> 8) * 0x1p-24f;
}

// Directions in the local frame whose +z is the surface normal.
inline glm::vec3 cosine_hemisphere(float u0, float u1) {
    const float r = std::sqrt(u0);
    const float phi = 2.0f * static_cast<float>(M_PI) * u1;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u0))};
}

inline glm::vec3 uniform_hemisphere(float u0, float u1) {
    const float z = 1.0f - u0; // in (0, 1]
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.0f * static_cast<float>(M_PI) * u1;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// An orthonormal basis (t, b, n) around the unit vector n, continuous except
// where n.z changes sign (Duff et al. 2017, "Building an orthonormal basis,
// revisited").
inline void orthonormal_basis(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
}

} // namespace ssao::sampling
