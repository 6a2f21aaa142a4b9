// hemi-march: the hemisphere kernel of hemi-cosine (cosine-distributed
// directions, i.i.d. per seed; the tile shifts xi1 and turns the frame per
// pixel) with each direction marched in K = steps steps up to R instead of
// testing its end point alone (march_visibility in hemi_family.glsl: blocked
// where a step lies between 0.05 R and T R behind the depth buffer).
// Estimates A_cos = (1/pi) int V_R cos under the thickness model: its limit
// approaches the thick oracle at the same T. N = D directions x K steps.
#include "hemi_family.glsl"

vec3 kernel_direction(int i, vec4 tile) {
    return cosine_direction(vec2(fract(kernel_random(i, 0) + tile.y), fract(kernel_random(i, 1) + tile.x)));
}

float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r = tile_random(pixel);
    vec3 t;
    vec3 b;
    tangent_frame(n, 0.0, t, b); // the per-pixel turn is in kernel_direction
    float sum = 0.0;
    for (int i = 0; i < u_outer; ++i) {
        vec3 d = kernel_direction(i, r);
        sum += march_visibility(p, d.x * t + d.y * b + d.z * n, u_inner, fract(kernel_random(i, 3) + r.z));
    }
    return sum / float(u_outer);
}
