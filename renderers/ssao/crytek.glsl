// crytek: Mittring 2007 (CryEngine 2), in the form of the shipped Crysis
// shader (ssao-variants.md section 1). N taps in a sphere around p, no
// normals: directions a spherical-Fibonacci set, lengths R (i+1)/N, each
// reflected about the pixel's random unit vector from the 4x4 tile. Soft
// test a = sat(-delta / w), w = R/32; range term x = 0.85 delta / R,
// invalid = (sat|x| + sat x) / 2, a' = lerp(a, 0.55, invalid).
// Estimates no named integral: the visible fraction of the sphere of taps,
// about 0.5 on flat ground (the "grey" look); raw output, no remap.
float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r4 = tile_random(pixel);
    float rz = 1.0 - 2.0 * r4.x;
    float rr = sqrt(max(0.0, 1.0 - rz * rz));
    vec3 mirror = vec3(rr * cos(2.0 * PI * r4.y), rr * sin(2.0 * PI * r4.y), rz);
    float sum = 0.0;
    for (int i = 0; i < u_outer; ++i) {
        float z = 1.0 - (2.0 * float(i) + 1.0) / float(u_outer);
        float s = sqrt(max(0.0, 1.0 - z * z));
        float phi = 2.39996323 * float(i); // the golden angle
        vec3 d = vec3(s * cos(phi), s * sin(phi), z);
        vec3 k = reflect(d, mirror) * (u_radius * float(i + 1) / float(u_outer));
        vec3 q = p + k;
        float delta = -q.z - depth_at(project(q));
        float a = clamp(-delta / (u_radius / 32.0), 0.0, 1.0);
        float x = 0.85 * delta / u_radius;
        float invalid = (clamp(abs(x), 0.0, 1.0) + clamp(x, 0.0, 1.0)) * 0.5;
        sum += mix(a, 0.55, invalid);
    }
    return sum / float(u_outer);
}
