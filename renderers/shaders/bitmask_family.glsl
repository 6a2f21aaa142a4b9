// The visibility-bitmask family (vbao and its layered variants): gtao's
// slices and horizon search, each slice a bitmask of 32 sectors of equal
// angle over the half-circle about the projected normal (Therrien, Levesque
// and Gilet 2023, arXiv 2301.11376). A sample Q within R of p and above its
// tangent plane occludes the sectors between the angles (from the view
// vector) of Q and of Q pushed back along its view ray by its slab. The
// including method defines BITMASK_SLAB(window, q), the slab depth of the
// texel the sample read, and may define BITMASK_SECOND_LAYER: each step
// then also reads the second depth layer at that texel, a sample of slab
// T R (parameter thickness) of its own.
float slice_integral(float h, float gamma) { // int_0^h cos(t - gamma) |sin t| dt, signed by h
    float a = 0.25 * (-cos(2.0 * h - gamma) + cos(gamma) + 2.0 * h * sin(gamma));
    return h >= 0.0 ? a : -a;
}

// Bits of the sectors that [a, b] (in [0, 1] across the half-circle) touches.
uint sector_bits(float a, float b) {
    int first = int(clamp(floor(a * 32.0), 0.0, 32.0));
    int last = int(clamp(ceil(b * 32.0), 0.0, 32.0));
    int count = last - first;
    if (count <= 0) {
        return 0u;
    }
    return count >= 32 ? 0xffffffffu : ((1u << uint(count)) - 1u) << uint(first);
}

// The cosine-weighted integral over the free sectors, one run of adjacent
// free sectors at a time (two integrals a run, rather than two a sector:
// most slices hold one to three runs).
float free_runs_integral(uint free, float gamma) {
    float visible = 0.0;
    float start = gamma - 0.5 * PI;
    while (free != 0u) {
        int first = findLSB(free);
        uint run = free >> uint(first);
        int length = run == 0xffffffffu ? 32 : findLSB(~run);
        visible += slice_integral(start + PI * float(first + length) / 32.0, gamma) -
                   slice_integral(start + PI * float(first) / 32.0, gamma);
        free &= length == 32 ? 0u : ~(((1u << uint(length)) - 1u) << uint(first));
    }
    return visible;
}

// The sectors one sample q, solid for `slab` behind it along its view ray,
// occludes on the side sgn of the slice.
uint sample_sectors(vec3 p, vec3 n, vec3 v, float sgn, float gamma, vec3 q, float slab) {
    vec3 w = q - p;
    float len = length(w);
    // A sample on (or below) p's tangent plane occludes nothing, nor does
    // its slab, which runs on away from the camera below the plane. Taken
    // by its 3D angle, such a sample could still mark sectors: one off the
    // slice (snapped to a texel centre, or a clamped fetch at the image's
    // edge) lies at a smaller angle from v than the slice's horizon, and
    // an open floor read 0.956.
    if (len > u_radius || len < 1e-6 * u_radius || dot(w, n) <= 1e-4 * len) {
        return 0u;
    }
    vec3 back = q * ((-q.z + slab) / -q.z) - p;
    float front_angle = sgn * acos(clamp(dot(v, w) / len, -1.0, 1.0));
    float back_angle = sgn * acos(clamp(dot(v, normalize(back)), -1.0, 1.0));
    float a = (min(front_angle, back_angle) - gamma + 0.5 * PI) / PI;
    float b = (max(front_angle, back_angle) - gamma + 0.5 * PI) / PI;
    return sector_bits(clamp(a, 0.0, 1.0), clamp(b, 0.0, 1.0));
}

// The sectors that the K steps on one side of a slice (sgn 1 along the
// screen direction d, -1 against it) occlude; a call per side (a loop over
// the sides cost about a tenth of the pass on llvmpipe).
uint side_sectors(vec3 p, vec3 n, vec3 v, vec3 d, float sgn, float gamma, int k, float u,
                  float s_min, float radius_px) {
    int steps = u_inner;
    uint mask = 0u;
    for (int j = 0; j < steps; ++j) {
        float u_j = fract(u + float(k + j * steps) * 0.618034);
        float s = (float(j) + u_j) / float(steps) + s_min;
        vec2 window = floor(gl_FragCoord.xy + sgn * d.xy * s * radius_px) + 0.5;
        vec3 q = view_position(window, depth_at(window));
        mask |= sample_sectors(p, n, v, sgn, gamma, q, BITMASK_SLAB(window, q));
#ifdef BITMASK_SECOND_LAYER
        float second = layer_depth_at(u_second_depth, window);
        if (second > 0.0) {
            mask |= sample_sectors(p, n, v, sgn, gamma, view_position(window, second),
                                   P_thickness * u_radius);
        }
#endif
    }
    return mask;
}

float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r4 = tile_random(pixel);
    int slices = u_outer;
    vec3 v = -normalize(p);
    float radius_px = u_radius * u_proj_scale / -p.z;
    float s_min = 1.3 / radius_px;
    float sum = 0.0;
    for (int k = 0; k < slices; ++k) {
        float phi = PI * (float(k) + r4.x) / float(slices);
        vec3 d;
        float n_p_len;
        float gamma;
        slice_frame(v, n, phi, d, n_p_len, gamma);
        if (n_p_len < 1e-6) {
            continue;
        }
        uint mask = side_sectors(p, n, v, d, 1.0, gamma, k, r4.y, s_min, radius_px) |
                    side_sectors(p, n, v, d, -1.0, gamma, k, r4.y, s_min, radius_px);
#ifdef P_weight_cos
        sum += n_p_len * free_runs_integral(~mask, gamma);
#else
        sum += 1.0 - float(bitCount(mask)) / 32.0;
#endif
    }
    return sum / float(slices);
}
