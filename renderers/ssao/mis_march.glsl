// mis-march: mis (the seed paper's MIS as corrected: M cosine-distributed
// and M uniform directions, each technique a jittered grid of M cells, the
// balance heuristic with both densities per steradian at the sample's own
// direction) with each direction marched in K = steps steps up to R
// (march_visibility in hemi_family.glsl: blocked where a step lies between
// 0.05 R and T R behind the depth buffer). Estimates A_cos (target=cos) or
// A_uni (target=uniform) under the thickness model, unbiased for it: its
// limit approaches the thick oracle at the same T. N = 2M directions x K
// steps.
#include "hemi_family.glsl"

// Sample i of 2M: the first M cosine-distributed, the next M uniform.
vec3 kernel_direction(int i, vec4 tile) { return mis_direction(i / u_outer, i % u_outer, tile); }

float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r = tile_random(pixel);
    vec3 t;
    vec3 b;
    tangent_frame(n, 0.0, t, b); // the per-pixel turn is in mis_direction
    float sum = 0.0;
    for (int i = 0; i < 2 * u_outer; ++i) {
        vec3 d = kernel_direction(i, r);
        float v = march_visibility(p, d.x * t + d.y * b + d.z * n, u_inner, fract(kernel_random(i, 3) + r.z));
        sum += v * mis_weight(d);
    }
    return sum / float(2 * u_outer);
}
