// The inner loop of the metrics' separable filters (FLIP's Gaussians and
// derivatives, VDP-style's pyramid): out[x] += weight * in[x] along a line.
#pragma once

namespace ssao::metrics {

// Cloned for AVX-512 and AVX2 (common/vector_clones.h): each lane does the
// scalar loop's multiply, then its add, so every clone gives the same bits.
void add_scaled(float* out, const float* in, float weight, int n);

} // namespace ssao::metrics
