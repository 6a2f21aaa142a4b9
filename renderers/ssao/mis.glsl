// mis: the seed paper's multiple importance sampling, corrected
// (reading-notes.md items 1-3): M = N/2 cosine-distributed and M uniform
// directions, each technique an independently jittered grid of M cells, and
// Veach's balance heuristic with both densities per steradian evaluated at
// the sample's own direction: F = sum f / (M p_c + M p_u). With
// p_c + p_u = (1 + 2 cos theta) / (2 pi) this gives, over all 2M samples,
// A_cos = (1/2M) sum V 4 cos(theta) / (1 + 2 cos theta) (target=cos) and
// A_uni = (1/2M) sum V 2 / (1 + 2 cos theta) (target=uniform). Unbiased:
// each stratum's sample has density M p_t on its image. 2M = N fetches.
// Sample i of 2M: the first M cosine-distributed, the next M uniform.
vec3 kernel_direction(int i, vec4 tile) {
    int strata = u_outer;
    int technique = i / strata;
    vec2 xi = grid_point(i % strata, strata, technique * strata);
    xi = fract(xi + tile.yx);
    return technique == 0 ? cosine_direction(xi) : uniform_direction(xi);
}

float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r = tile_random(pixel);
    vec3 t;
    vec3 b;
    tangent_frame(n, 0.0, t, b); // the per-pixel turn is in kernel_direction
    int strata = u_outer;
    float sum = 0.0;
    for (int technique = 0; technique < 2; ++technique) {
        for (int i = 0; i < strata; ++i) {
            vec3 d = kernel_direction(i + technique * strata, r);
            float v = hemi_visibility(p, d.x * t + d.y * b + d.z * n,
                                      sample_distance(i + technique * strata, 2 * strata));
#ifdef P_target_uniform
            sum += v * 2.0 / (1.0 + 2.0 * d.z);
#else
            sum += v * 4.0 * d.z / (1.0 + 2.0 * d.z);
#endif
        }
    }
    return sum / float(2 * strata);
}
