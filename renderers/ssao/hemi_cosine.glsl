// hemi-cosine: the hemisphere kernel with cosine-distributed directions
// (Malley: sin theta = sqrt(xi1), phi = 2 pi xi2), i.i.d. per seed; the tile
// shifts xi1 and turns the frame per pixel. Estimates A_cos as (1/N) sum V.
// (A_uni is not offered: its weight 1/(2 cos theta) has infinite variance.)
// N directions, one depth fetch each.
#include "hemi_family.glsl"

vec3 kernel_direction(int i, vec4 tile) {
    return cosine_direction(vec2(fract(kernel_random(i, 0) + tile.y), fract(kernel_random(i, 1) + tile.x)));
}

float ssao(ivec2 pixel, vec3 p, vec3 n) { return hemi_estimate(pixel, p, n, u_outer, false); }
