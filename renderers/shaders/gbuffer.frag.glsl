#version 450 core
// Linear view depth, geometric and shading normals (view space, faced toward
// the viewer as in the reference) and base colour. Alpha-masked materials
// discard where the mask is below its cutoff: nearest texel, repeat
// wrapping, row 0 at v = 0, exactly as the reference's AlphaMask.
// u_layer 1 and 2 draw a depth layer behind the G-buffer's (u_front_depth),
// the nearest fragment kept by the depth test (reversed Z): 1, back faces
// deeper than the first hit by more than u_layer_gap (a back-face pass that
// keeps the nearest back face behind the first hit); 2, front faces at least
// u_layer_gap behind it (a deep G-buffer's second layer, Mara et al. 2016's
// two-pass construction with a minimum separation).
in vec3 v_view_position;
in vec3 v_normal;
in vec2 v_uv;
uniform mat3 u_view_rotation;
uniform int u_layer;          // 0: the G-buffer
uniform float u_layer_gap;    // view units
layout(binding = 4) uniform sampler2D u_front_depth;
layout(std430, binding = 0) readonly buffer Triangles { vec4 triangle_normal[]; }; // w: material
struct Material { vec4 base_color; vec4 mask; }; // mask: offset, width, height, 255 cutoff (< 0: none)
layout(std430, binding = 1) readonly buffer Materials { Material materials[]; };
layout(std430, binding = 2) readonly buffer Masks { uint mask_bytes[]; };
layout(location = 0) out float o_depth;
layout(location = 1) out vec4 o_geometric_normal;
layout(location = 2) out vec4 o_shading_normal;
layout(location = 3) out vec4 o_base_color;

float mask_alpha(vec4 mask, vec2 uv) {
    int width = int(mask.y);
    int height = int(mask.z);
    vec2 f = uv - floor(uv);
    int x = min(width - 1, int(f.x * float(width)));
    int y = min(height - 1, int(f.y * float(height)));
    int index = int(mask.x) + y * width + x;
    return float((mask_bytes[index >> 2] >> (8 * (index & 3))) & 255u);
}

void main() {
    vec4 tri = triangle_normal[gl_PrimitiveID];
    Material material = materials[int(tri.w)];
    if (material.mask.w >= 0.0 && mask_alpha(material.mask, v_uv) < material.mask.w) {
        discard;
    }
    vec3 ng = normalize(u_view_rotation * tri.xyz);
    bool back_facing = dot(ng, v_view_position) > 0.0;
    if (u_layer != 0) {
        float front = texelFetch(u_front_depth, ivec2(gl_FragCoord.xy), 0).r;
        if (front <= 0.0 || back_facing != (u_layer == 1) ||
            -v_view_position.z <= front + u_layer_gap) {
            discard;
        }
    }
    vec3 ns = dot(v_normal, v_normal) > 1e-12 ? normalize(v_normal) : ng;
    if (back_facing) { // seen from behind
        ng = -ng;
        ns = -ns;
    }
    o_depth = -v_view_position.z;
    o_geometric_normal = vec4(ng, 0.0);
    o_shading_normal = vec4(ns, 0.0);
    o_base_color = vec4(material.base_color.rgb, 1.0);
}
