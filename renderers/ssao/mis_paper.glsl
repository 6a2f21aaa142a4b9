// mis-paper: the seed paper's Algorithms 2-6 as printed, under the literal
// reading of reading-notes.md item 6 (ssao-variants.md section 7): M = N/2
// strata; stratum j takes (xi1, xi2) and (xi4, xi5) from the same jittered
// grids as `mis`, and xi3, xi6 as independent uniforms used only in the
// densities. Densities are per d(theta) d(phi), as Eqs. (6) and (7) print.
//   Alg. 5: theta_a = asin xi1 (Alg. 2's sampler), phi_a = 2 pi xi2,
//           theta_b = acos(1 - xi3) (no fetch); pdf1 = cos sin / pi at a,
//           pdf2 = sin / (2 pi) at b; w1 = pdf1 / (pdf1 + pdf2);
//           c1 = w1 V(a) (f / pdf1 with f = V cos sin / pi).
//   Alg. 6: theta_c = acos(1 - xi4), phi_c = 2 pi xi5, theta_d = asin xi6;
//           pdf3 = sin / (2 pi) at c, pdf4 = cos sin / pi at d;
//           w2 = pdf3 / (pdf3 + pdf4) (Eq. 5's reading); c2 = w2 2 cos V(c).
// A = (1/M) sum (c1 + c2). Its expectation when unoccluded is 0.9585, not 1:
// the bias is left in, as printed. Where a weight is 0/0 (xi1 = xi3 = 0, or
// xi4 = xi6 = 0) the sample contributes 0 and the pass counts it.
float balance(float a, float b) {
    if (a + b <= 0.0) {
        atomicAdd(zero_weight_samples, 1u);
        return 0.0;
    }
    return a / (a + b);
}

float ssao(ivec2 pixel, vec3 p, vec3 n) {
    vec4 r = tile_random(pixel);
    vec3 t;
    vec3 b;
    tangent_frame(n, 2.0 * PI * r.x, t, b);
    int strata = u_outer;
    float sum = 0.0;
    for (int j = 0; j < strata; ++j) {
        vec2 xi12 = grid_point(j, strata, 0);
        xi12.x = fract(xi12.x + r.y);
        vec2 xi45 = grid_point(j, strata, strata);
        xi45.x = fract(xi45.x + r.y);
        float xi3 = kernel_random(j, 3);
        float xi6 = kernel_random(j, 4);

        // theta = asin(xi) and acos(1 - xi) without inverse trigonometry.
        float sin_a = xi12.x;
        float cos_a = sqrt(max(0.0, 1.0 - sin_a * sin_a));
        float cos_b = 1.0 - xi3;
        float sin_b = sqrt(max(0.0, 1.0 - cos_b * cos_b));
        float pdf1 = cos_a * sin_a / PI;
        float pdf2 = sin_b / (2.0 * PI);
        vec3 da = vec3(sin_a * cos(2.0 * PI * xi12.y), sin_a * sin(2.0 * PI * xi12.y), cos_a);
        float va = hemi_visibility(p, da.x * t + da.y * b + da.z * n, sample_distance(2 * j, 2 * strata));
        sum += balance(pdf1, pdf2) * va;

        float cos_c = 1.0 - xi45.x;
        float sin_c = sqrt(max(0.0, 1.0 - cos_c * cos_c));
        float sin_d = xi6;
        float cos_d = sqrt(max(0.0, 1.0 - sin_d * sin_d));
        float pdf3 = sin_c / (2.0 * PI);
        float pdf4 = cos_d * sin_d / PI;
        vec3 dc = vec3(sin_c * cos(2.0 * PI * xi45.y), sin_c * sin(2.0 * PI * xi45.y), cos_c);
        float vc = hemi_visibility(p, dc.x * t + dc.y * b + dc.z * n,
                                   sample_distance(2 * j + 1, 2 * strata));
        sum += balance(pdf3, pdf4) * 2.0 * cos_c * vc;
    }
    return sum / float(strata);
}
