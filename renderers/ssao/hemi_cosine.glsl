// hemi-cosine: the hemisphere kernel with cosine-distributed directions
// (Malley: sin theta = sqrt(xi1), phi = 2 pi xi2), i.i.d. per seed; the tile
// shifts xi1 and turns the frame per pixel. Estimates A_cos as (1/N) sum V.
// (A_uni is not offered: its weight 1/(2 cos theta) has infinite variance.)
// N directions, one depth fetch each.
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
        sum += hemi_visibility(p, d.x * t + d.y * b + d.z * n, sample_distance(i, u_outer));
    }
    return sum / float(u_outer);
}
