// Shared by the hemisphere-kernel family (ssao-variants.md section 7), which
// includes it: a method defines kernel_direction (its tangent-space
// directions, turned per pixel by the tile) and calls hemi_estimate.

vec3 kernel_direction(int i, vec4 tile); // defined by the method


// The test point q = p + R s w is hidden when it lies more than beta = 0.05 R
// behind the depth buffer and that surface is within R of p in depth; the
// estimate of V_R is then 0, else 1 (everything behind the buffer is solid).
float hemi_visibility(vec3 p, vec3 w, float s) {
    vec3 q = p + u_radius * s * w;
    float z_b = depth_at(project(q));
    float delta = -q.z - z_b;
    return (delta > 0.05 * u_radius && abs(z_b + p.z) <= u_radius) ? 0.0 : 1.0;
}

// The marched test of hemi-march and mis-march: the direction w from p is
// blocked when one of `steps` points q_k = p + R (k + 1 - xi) / steps w
// (xi in [0, 1) per sample and pixel, so the last step reaches R at most)
// lies behind the surface of its texel by more than beta = 0.05 R (the
// end-point test's bias) and by less than the thickness T R (parameter
// thickness). As the thick oracle does, a texel's surface is the plane of
// its centre's position and normal, and "behind" is measured along q's view
// ray in depth: a plane seen at a grazing angle is then no staircase, which
// would read as occlusion. Each step reads its texel's depth and normal.
#ifdef P_thickness
// A step's camera arithmetic as products: the reciprocals of project's and
// view_position's divisors, taken once a direction (a step then divides
// once, for its perspective, where it divided six times: about 7% of the
// pass on llvmpipe). q's texel and its surface point move by float rounding
// only.
struct MarchCamera {
    vec2 ndc_per_view;  // 1 / (tan(fov_y / 2) aspect, tan(fov_y / 2))
    vec2 view_per_ndc;  // (tan(fov_y / 2) aspect, tan(fov_y / 2))
    vec2 ndc_per_texel; // 2 / size
};

MarchCamera march_camera() {
    MarchCamera c;
    c.view_per_ndc = vec2(u_tan_half_fov_y * u_aspect, u_tan_half_fov_y);
    c.ndc_per_view = 1.0 / c.view_per_ndc;
    c.ndc_per_texel = 2.0 / vec2(u_size);
    return c;
}

// Whether q lies behind its texel's plane by more than beta R and less than
// T R along its view ray: behind = -q.z (1 - m.s / m.q) for the texel's
// centre s and normal m, compared through the product by m.q < 0, so that
// the test needs no division. Never on background (nothing there) or where
// q's view ray misses the texel's plane in front of the eye.
// A method may define MARCH_SLAB(texel, z), its texel's slab depth (T R by
// default), and MARCH_SECOND_LAYER: a step then also reads the second depth
// layer at its texel and is blocked where it lies between beta R and T R
// behind that layer's depth (a depth layer holds no normal: its surface is
// taken as facing the camera).
#ifndef MARCH_SLAB
#define MARCH_SLAB(texel, z) (P_thickness * u_radius)
#endif
bool blocked_at(vec3 q, MarchCamera c) {
    vec2 window = (q.xy * c.ndc_per_view * (1.0 / -q.z) + 1.0) * 0.5 * vec2(u_size);
    ivec2 texel = clamp(ivec2(floor(window)), ivec2(0), u_size - 1);
    float z = texelFetch(u_depth, texel, 0).r;
    vec3 surface = vec3(((vec2(texel) + 0.5) * c.ndc_per_texel - 1.0) * c.view_per_ndc * z, -z);
    vec3 m = texelFetch(u_normal, texel, 0).xyz;
    float mq = dot(m, q);
    float behind_mq = -q.z * (mq - dot(m, surface));
    bool first = z > 0.0 && mq < 0.0 && behind_mq < 0.05 * u_radius * mq &&
                 behind_mq > MARCH_SLAB(texel, z) * mq;
#ifdef MARCH_SECOND_LAYER
    float z2 = texelFetch(u_second_depth, texel, 0).r;
    float behind2 = -q.z - z2;
    first = first || (z2 > 0.0 && behind2 > 0.05 * u_radius && behind2 < P_thickness * u_radius);
#endif
    return first;
}

// Every step is read, even after one blocks: leaving the loop early cost
// about 15% of hemi-march's pass on llvmpipe, more than the steps it saves.
float march_visibility(vec3 p, vec3 w, int steps, float xi) {
    MarchCamera c = march_camera();
    vec3 step = (u_radius / float(steps)) * w;
    bool blocked = false;
    for (int k = 0; k < steps; ++k) {
        bool here = blocked_at(p + (float(k) + 1.0 - xi) * step, c);
        blocked = blocked || here;
    }
    return blocked ? 0.0 : 1.0;
}
#endif

// Cell `cell` of the u_grid_rows x u_grid_cols grid of u_outer cells over the
// unit square, jittered by the per-seed values of `salt`.
vec2 grid_point(int cell, int salt) {
    int rows = u_grid_rows;
    int cols = u_grid_cols;
    vec2 jitter = vec2(kernel_random(cell + salt, 0), kernel_random(cell + salt, 1));
    // cell / rows and cell % rows in float (exact for these sizes): integer
    // division does not vectorise on llvmpipe.
    int col = int((float(cell) + 0.5) / float(rows));
    int row = cell - col * rows;
    return vec2((float(row) + jitter.x) / float(rows), (float(col) + jitter.y) / float(cols));
}

// Directions in the tangent frame (+z = n), from unit-square points.
vec3 uniform_direction(vec2 xi) {
    float c = 1.0 - xi.x;
    float s = sqrt(max(0.0, xi.x * (2.0 - xi.x))); // 1 - c^2, without cancellation near the pole
    return vec3(s * cos(2.0 * PI * xi.y), s * sin(2.0 * PI * xi.y), c);
}
vec3 cosine_direction(vec2 xi) {
    float s = sqrt(xi.x);
    return vec3(s * cos(2.0 * PI * xi.y), s * sin(2.0 * PI * xi.y), sqrt(max(0.0, 1.0 - xi.x)));
}

// mis's stratum j of technique 0 (cosine-distributed) or 1 (uniform), each
// technique a jittered grid of u_outer cells turned by the tile (mis and
// mis-march).
vec3 mis_direction(int technique, int j, vec4 tile) {
    vec2 xi = fract(grid_point(j, technique * u_outer) + tile.yx);
    return technique == 0 ? cosine_direction(xi) : uniform_direction(xi);
}

// mis's balance-heuristic weight of a sample in direction d (tangent frame):
// 4 cos / (1 + 2 cos) for A_cos, 2 / (1 + 2 cos) for A_uni (target=uniform).
float mis_weight(vec3 d) {
#ifdef P_target_uniform
    return 2.0 / (1.0 + 2.0 * d.z);
#else
    return 4.0 * d.z / (1.0 + 2.0 * d.z);
#endif
}

// The sample distance s of sample i of count: 1 (s=endpoint) or stratified
// in (0, 1] (s=uniform).
float sample_distance(int i, int count) {
#ifdef P_s_uniform
    return 1.0 - (float(i) + kernel_random(i, 2)) / float(count);
#else
    return 1.0;
#endif
}

// (1/count) sum w V over the method's kernel, with w = 2 cos(theta) when
// uniformly distributed directions estimate A_cos, else 1.
float hemi_estimate(ivec2 pixel, vec3 p, vec3 n, int count, bool two_cos_weight) {
    vec4 r = tile_random(pixel);
    vec3 t;
    vec3 b;
    tangent_frame(n, 0.0, t, b); // the per-pixel turn is in kernel_direction
    float sum = 0.0;
    for (int i = 0; i < count; ++i) {
        vec3 d = kernel_direction(i, r);
        float v = hemi_visibility(p, d.x * t + d.y * b + d.z * n, sample_distance(i, count));
        sum += two_cos_weight ? 2.0 * d.z * v : v;
    }
    return sum / float(count);
}
