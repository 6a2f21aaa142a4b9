// hbao: Bavoil, Sainz and Dimitrov 2008, in the structure of NVIDIA's DX10
// SDK sample (ssao-variants.md section 5). N_d directions 2 pi k / N_d +
// alpha_pix times N_s ray-marching steps of r' / (N_s + 1) pixels, r' =
// R S / z, start jittered per pixel, offsets snapped to texel centres. The
// tangent elevation comes analytically from n (no fetch); the horizon starts
// at t + b (angle bias b = 0.3 rad) and each higher sample within R adds
// W(r) (sin e - sin h), W = 1 - r^2/R^2. A = 1 - (1/N_d) sum ao / (1 - sin b).
// Estimates a uniform (solid-angle) obscurance with falloff 1 - r^2/R^2.
float elevation(float rise, float run) { return atan(rise, max(run, 1e-20)); }

float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r4 = tile_random(pixel);
    int directions = u_outer;
    int steps = u_inner;
    float bias = 0.3;
    float radius_px = u_radius * u_proj_scale / -p.z;
    float step_px = radius_px / float(steps + 1);
    float total = 0.0;
    for (int k = 0; k < directions; ++k) {
        float theta = 2.0 * PI * (float(k) + r4.x) / float(directions);
        vec2 dir = vec2(cos(theta), sin(theta));
        // Elevation of the tangent plane along dir (view z rises toward the eye).
        float tangent = atan(-dot(n.xy, dir), max(abs(n.z), 1e-6)) * (n.z >= 0.0 ? 1.0 : -1.0);
        float horizon = tangent + bias;
        float sin_h = sin(horizon);
        float ao = 0.0;
        for (int j = 0; j < steps; ++j) {
            vec2 offset = dir * (step_px * (float(j) + r4.y) + 1.0);
            vec2 window = floor(gl_FragCoord.xy + offset) + 0.5;
            vec3 s = view_position(window, depth_at(window));
            vec3 d = s - p;
            float d2 = dot(d, d);
            if (d2 >= u_radius * u_radius) {
                continue;
            }
            float e = elevation(d.z, length(d.xy));
            if (e > horizon) {
                float sin_e = sin(e);
                ao += (1.0 - d2 / (u_radius * u_radius)) * (sin_e - sin_h);
                horizon = e;
                sin_h = sin_e;
            }
        }
        total += ao;
    }
    return 1.0 - total / float(directions) / (1.0 - sin(bias));
}
