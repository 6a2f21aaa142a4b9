// hemi-uniform: the seed paper's hemisphere kernel (Section 3.2.2) with
// uniformly distributed directions, i.i.d. per seed: cos theta = 1 - xi1,
// phi = 2 pi xi2 (Alg. 3). Per pixel the 4x4 tile shifts xi1 toroidally and
// turns the frame about n (tbn=onb, ssao-variants.md section 7).
// Estimates A_uni as (1/N) sum V (target=uniform, default: the paper's
// Eq. 8, its "regular uniform sampling") or A_cos as (1/N) sum 2 cos(theta) V
// (target=cos). N directions, one depth fetch each.
#include "hemi_family.glsl"

vec3 kernel_direction(int i, vec4 tile) {
    return uniform_direction(vec2(fract(kernel_random(i, 0) + tile.y), fract(kernel_random(i, 1) + tile.x)));
}

float ssao(ivec2 pixel, vec3 p, vec3 n) {
#ifdef P_target_cos
    return hemi_estimate(pixel, p, n, u_outer, true);
#else
    return hemi_estimate(pixel, p, n, u_outer, false);
#endif
}
