// hemi-stratified: the hemisphere kernel with uniformly mapped directions on
// an n1 x n2 jittered grid in (xi1, xi2), n1 the largest divisor of N not
// above sqrt(N) (24 -> 4 x 6); each cell jittered independently per seed.
// The tile's toroidal shift keeps the set stratified. Estimates A_cos as
// (1/N) sum 2 cos(theta) V (target=cos) or A_uni as (1/N) sum V.
#include "hemi_family.glsl"

vec3 kernel_direction(int i, vec4 tile) {
    vec2 xi = grid_point(i, 0);
    return uniform_direction(vec2(fract(xi.x + tile.y), fract(xi.y + tile.x)));
}

float ssao(ivec2 pixel, vec3 p, vec3 n) {
#ifdef P_target_uniform
    return hemi_estimate(pixel, p, n, u_outer, false);
#else
    return hemi_estimate(pixel, p, n, u_outer, true);
#endif
}
