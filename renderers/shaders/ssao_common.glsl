// Common prelude of every SSAO pass (ssao-variants.md section 0).
// View space is right-handed, the camera looks down -z; z = -z_view > 0 is
// linear depth. Window coordinates are GL's (y up), pixel centres at +0.5.
// A method defines `float ssao(ivec2 pixel, vec3 p, vec3 n)`: p the view
// position at the pixel centre, n its unit view-space normal; it returns the
// accessibility (1 = unoccluded). The pass clamps it to [0, 1], the range of
// an AO image: estimators whose per-sample weights exceed 1 (2 cos theta of
// uniform directions for A_cos, mis's 4 cos / (1 + 2 cos)) can exceed 1 at
// finite N, and the clamp biases them slightly low where nearly unoccluded.
layout(binding = 0) uniform sampler2D u_depth;  // linear depth, 0 = background
layout(binding = 1) uniform sampler2D u_normal; // view-space unit normal
// The optional depth layers (a method's "layers"; drawn only when it names
// them): linear depth of the nearest back face behind the first hit, and of
// the first front face kTwoLayerSeparation R behind it; 0 = none.
layout(binding = 2) uniform sampler2D u_back_depth;
layout(binding = 3) uniform sampler2D u_second_depth;
uniform ivec2 u_size;
uniform float u_tan_half_fov_y;
uniform float u_aspect;
uniform float u_radius;     // AO radius R, view units (= world units)
uniform float u_proj_scale; // S = H / (2 tan(fovy / 2)), pixels per unit at unit depth
uniform int u_samples;      // N, depth fetches asked for
uniform int u_outer;        // the method's loop counts (registry layout)
uniform int u_inner;
uniform int u_grid_rows;    // the grid of u_outer cells, u_grid_rows x u_grid_cols
uniform int u_grid_cols;    // (set_layout_uniforms): no integer division per sample
uniform uint u_seed;
uniform int u_clamp;        // 1: clamp to [0, 1] (default); 0: the raw estimate, for tests
layout(std430, binding = 3) buffer Counters { uint zero_weight_samples; };

const float PI = 3.14159265358979;

vec3 view_position(vec2 window, float z) {
    vec2 ndc = 2.0 * window / vec2(u_size) - 1.0;
    return vec3(ndc.x * u_tan_half_fov_y * u_aspect * z, ndc.y * u_tan_half_fov_y * z, -z);
}

vec2 project(vec3 q) {
    float z = -q.z;
    vec2 ndc = vec2(q.x / (z * u_tan_half_fov_y * u_aspect), q.y / (z * u_tan_half_fov_y));
    return (ndc + 1.0) * 0.5 * vec2(u_size);
}

// One depth fetch: nearest texel, clamped to the image's edge; background
// (and anything behind the camera) is infinitely far, so it never occludes.
float depth_at(vec2 window) {
    ivec2 texel = clamp(ivec2(floor(window)), ivec2(0), u_size - 1);
    float z = texelFetch(u_depth, texel, 0).r;
    return z > 0.0 ? z : 1e30;
}

// One fetch of a depth layer at the texel depth_at reads; 0 (none) where the
// layer holds nothing there.
float layer_depth_at(sampler2D layer, vec2 window) {
    return texelFetch(layer, clamp(ivec2(floor(window)), ivec2(0), u_size - 1), 0).r;
}

// The slab of the texel at `window` whose first hit lies at depth z: down to
// the back-face layer's back face where it holds one behind, else
// `fallback` (a layered method's T R, for open geometry).
float backface_slab(vec2 window, float z, float fallback) {
    float back = layer_depth_at(u_back_depth, window);
    return back > 0.0 ? back - z : fallback;
}

// Integer hash (xorshift-multiply rounds) and uniform [0, 1) values.
uint mix_bits(uint x) {
    x ^= x >> 16;
    x *= 0x2c1b3c6du;
    x ^= x >> 12;
    x *= 0x297a2d39u;
    x ^= x >> 15;
    return x;
}
float unit_from_bits(uint x) { return float(x >> 8) * (1.0 / 16777216.0); }
float hash_unit(uint a, uint b, uint c) {
    return unit_from_bits(mix_bits(mix_bits(mix_bits(a ^ u_seed * 0x9e3779b9u) + b) + c * 0x85ebca6bu));
}

// The per-pixel random values of the 4x4 tile, re-drawn per seed.
vec4 tile_random(ivec2 pixel) {
    uint cell = uint((pixel.x & 3) | ((pixel.y & 3) << 2));
    return vec4(hash_unit(1u, cell, 0u), hash_unit(1u, cell, 1u), hash_unit(1u, cell, 2u),
                hash_unit(1u, cell, 3u));
}

// Per-sample kernel values, the same for every pixel, re-drawn per seed.
// The hemisphere family turns them per pixel by the tile: xi1 += tile.y and
// xi2 += tile.x (mod 1), the toroidal shift and the turn about n.
float kernel_random(int sample_index, int dimension) {
    return hash_unit(2u, uint(sample_index), uint(dimension));
}

// k's bits reversed within log2(count) bits: a low-discrepancy order of
// 0..count-1. Only for a power-of-two count (is_power_of_two).
bool is_power_of_two(int count) { return (count & (count - 1)) == 0; }
int bit_reversed(int k, int count) {
    int bits = findMSB(count);
    return bits == 0 ? 0 : int(bitfieldReverse(uint(k)) >> uint(32 - bits));
}

// An orthonormal basis (t, b) around n (Duff et al. 2017), turned by alpha.
void tangent_frame(vec3 n, float alpha, out vec3 t, out vec3 b) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float c = n.x * n.y * a;
    vec3 t0 = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
    vec3 b0 = vec3(c, s + n.y * n.y * a, -n.y);
    t = cos(alpha) * t0 + sin(alpha) * b0;
    b = cross(n, t);
}

// A slice of the horizon methods (gtao, vbao): screen direction d at angle
// phi, and the normal projected into the slice's plane (the plane of v and
// d): its length |n_p| and its signed angle gamma from v.
void slice_frame(vec3 v, vec3 n, float phi, out vec3 d, out float n_p_len, out float gamma) {
    d = vec3(cos(phi), sin(phi), 0.0);
    vec3 d_perp = d - dot(d, v) * v;
    vec3 axis = normalize(cross(d_perp, v));
    vec3 n_p = n - axis * dot(axis, n);
    n_p_len = length(n_p);
    gamma = n_p_len < 1e-6 ? 0.0
                           : sign(dot(d_perp, n_p)) * acos(clamp(dot(n_p, v) / n_p_len, 0.0, 1.0));
}

float ssao(ivec2 pixel, vec3 p, vec3 n);
