// The fragment entry of every SSAO pass: background is unoccluded, every
// other pixel gets the method's estimate, clamped to [0, 1] (unless u_clamp
// is 0; see ssao_common.glsl), then calibrated, ao' = clamp(a ao + b): the
// common parameters ao_scale and ao_offset (registry.h), 1 and 0 (the
// estimate's own bits) unless set.
layout(location = 0) out float o_ao;
uniform float u_ao_scale;
uniform float u_ao_offset;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float z = texelFetch(u_depth, pixel, 0).r;
    if (z <= 0.0) {
        o_ao = 1.0;
        return;
    }
    vec3 p = view_position(gl_FragCoord.xy, z);
    vec3 n = normalize(texelFetch(u_normal, pixel, 0).xyz);
    float ao = ssao(pixel, p, n);
    o_ao = u_clamp == 1 ? clamp(u_ao_scale * clamp(ao, 0.0, 1.0) + u_ao_offset, 0.0, 1.0)
                        : u_ao_scale * ao + u_ao_offset;
}
