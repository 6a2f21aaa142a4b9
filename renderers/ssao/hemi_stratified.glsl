// hemi-stratified: the hemisphere kernel with uniformly mapped directions on
// an n1 x n2 jittered grid in (xi1, xi2), n1 the largest divisor of N not
// above sqrt(N) (24 -> 4 x 6); each cell jittered independently per seed.
// The tile's toroidal shift keeps the set stratified. Estimates A_cos as
// (1/N) sum 2 cos(theta) V (target=cos) or A_uni as (1/N) sum V.
vec3 kernel_direction(int i, vec4 tile) {
    vec2 xi = grid_point(i, u_outer, 0);
    return uniform_direction(vec2(fract(xi.x + tile.y), fract(xi.y + tile.x)));
}

float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r = tile_random(pixel);
    vec3 t;
    vec3 b;
    tangent_frame(n, 0.0, t, b); // the per-pixel turn is in kernel_direction
    float sum = 0.0;
    for (int i = 0; i < u_outer; ++i) {
        vec3 d = kernel_direction(i, r);
        float v = hemi_visibility(p, d.x * t + d.y * b + d.z * n, sample_distance(i, u_outer));
#ifdef P_target_uniform
        sum += v;
#else
        sum += 2.0 * d.z * v;
#endif
    }
    return sum / float(u_outer);
}
