// hemi-march's kernel and estimator, shared by hemi-march and its layered
// variants (which differ in hemi_family.glsl's march hooks only):
// cosine-distributed directions, each marched in u_inner steps.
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
