#version 450 core
// Phong shading of an AO image (issue 3, pass 4), HDR:
// albedo (ambient AO + light max(0, n.l)) + 0.1 light max(0, r.v)^32, with
// l toward the light, r = reflect(-l, n), v toward the eye; background 0.
layout(binding = 0) uniform sampler2D u_ao;
layout(binding = 1) uniform sampler2D u_depth;
layout(binding = 2) uniform sampler2D u_shading_normal;
layout(binding = 3) uniform sampler2D u_base_color;
uniform ivec2 u_size;
uniform float u_tan_half_fov_y;
uniform float u_aspect;
uniform vec3 u_light_direction_view; // the direction light travels, view space
uniform vec3 u_light_color;
uniform float u_ambient;
uniform int u_uniform_ambient; // 1: AO = 1 (the paper's Fig. 6, left)
layout(location = 0) out vec4 o_color;
void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float z = texelFetch(u_depth, pixel, 0).r;
    if (z <= 0.0) {
        o_color = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    vec2 ndc = 2.0 * gl_FragCoord.xy / vec2(u_size) - 1.0;
    vec3 p = vec3(ndc.x * u_tan_half_fov_y * u_aspect * z, ndc.y * u_tan_half_fov_y * z, -z);
    vec3 n = normalize(texelFetch(u_shading_normal, pixel, 0).xyz);
    vec3 l = -normalize(u_light_direction_view);
    vec3 v = -normalize(p);
    vec3 r = reflect(-l, n);
    float ao = u_uniform_ambient == 1 ? 1.0 : texelFetch(u_ao, pixel, 0).r;
    vec3 albedo = texelFetch(u_base_color, pixel, 0).rgb;
    vec3 color = albedo * (u_ambient * ao + u_light_color * max(0.0, dot(n, l))) +
                 0.1 * u_light_color * pow(max(0.0, dot(r, v)), 32.0);
    o_color = vec4(color, 1.0);
}
