#version 450 core
// The seed paper's separable bilateral blur (Section 3.2.3), one direction
// per pass (horizontal, then vertical): taps at -r..r pixels with weight
// exp(-d^2 / (2 sigma^2)) * exp(-(dz / (k z))^2), z the centre's linear
// depth; background taps (depth 0) are skipped, background pixels kept.
layout(binding = 0) uniform sampler2D u_ao;
layout(binding = 1) uniform sampler2D u_depth;
uniform ivec2 u_size;
uniform ivec2 u_direction;   // (1, 0) or (0, 1)
uniform int u_radius_px;     // taps per side
uniform float u_sigma_px;
uniform float u_depth_scale; // k
layout(location = 0) out float o_ao;
void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float z = texelFetch(u_depth, pixel, 0).r;
    float centre = texelFetch(u_ao, pixel, 0).r;
    if (z <= 0.0) {
        o_ao = centre;
        return;
    }
    float sum = 0.0;
    float weights = 0.0;
    for (int k = -u_radius_px; k <= u_radius_px; ++k) {
        ivec2 q = pixel + k * u_direction;
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, u_size))) {
            continue;
        }
        float zq = texelFetch(u_depth, q, 0).r;
        if (zq <= 0.0) {
            continue;
        }
        float dz = (zq - z) / (u_depth_scale * z);
        float w = exp(-float(k * k) / (2.0 * u_sigma_px * u_sigma_px)) * exp(-dz * dz);
        sum += w * texelFetch(u_ao, q, 0).r;
        weights += w;
    }
    o_ao = sum / weights; // the centre tap has weight 1
}
