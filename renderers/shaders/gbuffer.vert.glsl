#version 450 core
// Positions arrive relative to the eye (subtracted in double on the CPU), so
// geometry far from the origin keeps float precision.
layout(location = 0) in vec3 a_position_eye;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat3 u_view_rotation; // world to view
uniform mat4 u_projection;    // reversed Z, glClipControl(LOWER_LEFT, ZERO_TO_ONE)
out vec3 v_view_position;
out vec3 v_normal;
out vec2 v_uv;
void main() {
    v_view_position = u_view_rotation * a_position_eye;
    v_normal = u_view_rotation * a_normal;
    v_uv = a_uv;
    gl_Position = u_projection * vec4(v_view_position, 1.0);
}
