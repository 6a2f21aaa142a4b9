// Not an SSAO method: the benchmarks' bare loop, which makes the same number
// of depth fetches (u_outer * u_inner) at per-sample random offsets within
// the projected AO radius, and nothing else; with P_normals_on (a marched
// method's twin) it also reads the normal of every texel it fetches, as a
// march step does. The result only keeps the fetches from being optimised
// away.
float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r4 = tile_random(pixel);
    float radius_px = u_radius * u_proj_scale / -p.z;
    float sum = 0.0;
    int fetches = u_outer * u_inner;
    for (int i = 0; i < fetches; ++i) {
        float rho = radius_px * sqrt(fract(kernel_random(i, 0) + r4.x));
        float angle = 2.0 * PI * fract(kernel_random(i, 1) + r4.y);
        vec2 window = gl_FragCoord.xy + rho * vec2(cos(angle), sin(angle));
        sum += depth_at(window);
#ifdef P_normals_on
        sum += texelFetch(u_normal, clamp(ivec2(floor(window)), ivec2(0), u_size - 1), 0).z;
#endif
    }
    return sum > 0.0 ? 1.0 : 0.0;
}
