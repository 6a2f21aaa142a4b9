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

// Shifts, multiplications and masks, bits first: written so that GCC does
// not turn its last stages into a byte swap or a rotate, which SSE2 lacks, so
// that loops over it vectorize.
inline std::uint32_t reverse_bits(std::uint32_t x) {
    x = ((x & 0x55555555u) << 1) | ((x >> 1) & 0x55555555u);
    x = ((x & 0x33333333u) << 2) | ((x >> 2) & 0x33333333u);
    x = ((x & 0x0f0f0f0fu) << 4) | ((x >> 4) & 0x0f0f0f0fu);
    x = ((x & 0x00ff00ffu) * 256u) | ((x >> 8) & 0x00ff00ffu);
    return ((x & 0xffffu) * 65536u) | (x >> 16);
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

// Nested scramble of a 32-bit fixed-point coordinate, given bit-reversed
// (leading digit in bit 0). Additions and multiplications by even constants
// only carry information from lower to higher bits, i.e. from the
// coordinate's leading digits to its trailing ones. Returns the scrambled
// coordinate in the ordinary order.
inline std::uint32_t nested_scramble_reversed(std::uint32_t reversed, std::uint32_t seed) {
    std::uint32_t x = reversed + seed;
    x ^= x * 0xa3c59ac2u;
    x += seed >> 1 | 1u;
    x ^= x * 0x3e8b5d14u;
    x ^= x * 0x6f4f2a16u;
    return reverse_bits(x);
}

inline std::uint32_t nested_scramble(std::uint32_t value, std::uint32_t seed) {
    return nested_scramble_reversed(reverse_bits(value), seed);
}

// [0, 1) from the 24 leading bits, so that 1 is never reached in float.
inline float to_unit_float(std::uint32_t x) {
    return static_cast<float>(x >> 8) * 0x1p-24f;
}

// cos and sin of 2 pi u, u = turn / 2^32 in [0, 1): the quadrant from the
// two leading bits, then Taylor polynomials on [0, pi/2) (truncation below
// 6e-8). Integer and branch-free, so the direction loops vectorize; libm's
// sincosf does not, and costs as much as the rest of a ray's set-up.
inline void cos_sin_turn(std::uint32_t turn, float& c, float& s) {
    const std::uint32_t quadrant = turn >> 30;
    const float x = to_unit_float(turn << 2) * static_cast<float>(M_PI_2);
    const float x2 = x * x;
    const float sin_x =
        x *
        (1.0f + x2 * (-1.0f / 6 +
                      x2 * (1.0f / 120 +
                            x2 * (-1.0f / 5040 + x2 * (1.0f / 362880 + x2 * (-1.0f / 39916800))))));
    const float cos_x =
        1.0f +
        x2 * (-0.5f +
              x2 * (1.0f / 24 +
                    x2 * (-1.0f / 720 +
                          x2 * (1.0f / 40320 + x2 * (-1.0f / 3628800 + x2 * (1.0f / 479001600))))));
    // Quadrants 0..3 turn (cos, sin) to (c, s), (-s, c), (-c, -s), (s, -c).
    const bool swap = (quadrant & 1u) != 0;
    const float c_base = swap ? sin_x : cos_x;
    const float s_base = swap ? cos_x : sin_x;
    c = (quadrant == 1u || quadrant == 2u) ? -c_base : c_base;
    s = quadrant >= 2u ? -s_base : s_base;
}

// A direction in the local frame whose +z is the surface normal, from two
// 32-bit fixed-point coordinates (the second is the azimuth's turn):
// cosine-distributed or uniform over the hemisphere. Scalars out rather than
// a glm::vec3, which keeps the loops over it vectorizable.
template <bool Cosine>
inline void hemisphere_direction(std::uint32_t a, std::uint32_t turn, float& x, float& y,
                                 float& z) {
    const float u0 = to_unit_float(a); // in [0, 1)
    const float height = Cosine ? std::sqrt(1.0f - u0) : 1.0f - u0;
    // Uniform: 1 - height^2 = u0 (2 - u0), without cancellation near the pole.
    const float r = Cosine ? std::sqrt(u0) : std::sqrt(std::max(0.0f, u0 * (2.0f - u0)));
    float c;
    float s;
    cos_sin_turn(turn, c, s);
    x = r * c;
    y = r * s;
    z = height;
}

inline glm::vec3 cosine_hemisphere(std::uint32_t a, std::uint32_t turn) {
    glm::vec3 d;
    hemisphere_direction<true>(a, turn, d.x, d.y, d.z);
    return d;
}

inline glm::vec3 uniform_hemisphere(std::uint32_t a, std::uint32_t turn) {
    glm::vec3 d;
    hemisphere_direction<false>(a, turn, d.x, d.y, d.z);
    return d;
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
