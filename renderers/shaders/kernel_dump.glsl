// A compute entry that writes a method's tangent-space kernel directions
// (its `kernel_direction`, +z = n) for every sample of every tile cell, so
// that tests can check their distribution over many seeds. One invocation
// per (cell, sample); the seed is u_seed.
layout(local_size_x = 64) in;
layout(std430, binding = 4) writeonly buffer Directions { vec4 directions[]; };
uniform int u_count; // samples of the method's kernel (all techniques)

void main() {
    int id = int(gl_GlobalInvocationID.x);
    if (id >= 16 * u_count) {
        return;
    }
    int cell = id / u_count;
    int i = id % u_count;
    vec4 r = tile_random(ivec2(cell & 3, cell >> 2));
    directions[id] = vec4(kernel_direction(i, r), 0.0);
}
