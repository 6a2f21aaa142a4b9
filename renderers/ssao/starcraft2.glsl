// starcraft2: Filion and McNaughton 2008 (ssao-variants.md section 2). A
// fixed kernel uniform in the unit ball (directions per seed, stratified
// radii ((i + u)/N)^(1/3)), reflected per pixel about a random unit vector
// and flipped into the normal's hemisphere; q = p + R o. Occlusion of a tap
// from its depth difference delta: 0 up to eps = 0.02 R, 1 up to 0.2 R, then
// linear to 0 at R (the range check); A = 1 - mean O (harness defaults:
// unsourced). Estimates a uniform obscurance with piecewise-linear falloff.
float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r4 = tile_random(pixel);
    float rz = 1.0 - 2.0 * r4.x;
    float rr = sqrt(max(0.0, 1.0 - rz * rz));
    vec3 mirror = vec3(rr * cos(2.0 * PI * r4.y), rr * sin(2.0 * PI * r4.y), rz);
    float eps = 0.02 * u_radius;
    float full = 0.2 * u_radius;
    float none = u_radius;
    float occlusion = 0.0;
    for (int i = 0; i < u_outer; ++i) {
        float z = 1.0 - 2.0 * kernel_random(i, 0);
        float s = sqrt(max(0.0, 1.0 - z * z));
        float phi = 2.0 * PI * kernel_random(i, 1);
        float len = pow((float(i) + kernel_random(i, 2)) / float(u_outer), 1.0 / 3.0);
        vec3 o = reflect(vec3(s * cos(phi), s * sin(phi), z), mirror) * len;
        if (dot(o, n) < 0.0) {
            o = -o;
        }
        vec3 q = p + u_radius * o;
        float delta = -q.z - depth_at(project(q));
        occlusion += delta <= eps ? 0.0 : delta <= full ? 1.0 : delta < none ? (none - delta) / (none - full) : 0.0;
    }
    return 1.0 - occlusion / float(u_outer);
}
