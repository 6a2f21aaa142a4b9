// The scene model: only what the measurements need. Triangle geometry with
// per-vertex normals, per-material base colour and optional alpha mask, the
// cameras, the AO radius in world units and one directional light.
//
// Positions are double so that geometry far from the origin keeps its
// precision until a consumer subtracts a local origin (the reference's scene
// centre, the rasterizer's eye) and only then rounds to float.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ssao {

// An alpha mask cuts holes where alpha < cutoff. Texels are looked up nearest,
// with repeat wrapping, in both the reference and the rasterizer; texel row 0
// is at v = 0 (glTF and OBJ images are flipped accordingly by the loaders).
struct AlphaMask {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> alpha; // width * height, row-major
    float cutoff = 0.5f;

    bool opaque_at(glm::vec2 uv) const;
};

struct Material {
    std::string name;
    glm::vec3 base_color{0.8f};
    std::optional<AlphaMask> alpha_mask;
};

struct View {
    std::string name;
    glm::dvec3 eye{0, 0, 5};
    glm::dvec3 target{0, 0, 0};
    glm::dvec3 up{0, 1, 0};
    double fov_y_deg = 60;
    double near = 0.05;
    double far = 100;
};

struct DirectionalLight {
    glm::vec3 direction{-0.3f, -1.0f, -0.2f}; // the direction light travels
    glm::vec3 color{3.0f};
};

struct GeometryStats {
    std::size_t dropped_degenerate = 0; // zero-area triangles removed on load
    std::size_t computed_normals = 0;   // vertices whose normal we computed
};

// One line on what loading dropped, naming the scene (empty when nothing was):
// "scene 'x': dropped 13 degenerate (zero-area) triangles on load".
std::string dropped_geometry_note(const std::string& scene_name, const GeometryStats& stats);

struct Bounds {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    glm::dvec3 center() const { return 0.5 * (min + max); }
    double max_extent() const;
};

struct Scene {
    std::string name;
    std::vector<glm::dvec3> positions;
    std::vector<glm::vec3> normals;    // one per position, unit length
    std::vector<glm::vec2> uvs;        // one per position, or empty
    std::vector<glm::uvec3> triangles; // counter-clockwise seen from the front
    std::vector<std::uint32_t> triangle_materials;
    std::vector<Material> materials;

    std::vector<View> views;
    double ao_radius_world = 1.0;
    glm::ivec2 resolution{512, 512};
    DirectionalLight light;
    GeometryStats stats;

    bool has_alpha_masks() const;
    Bounds bounds() const;
};

// Checks what loaders and generators produced and makes it usable: non-finite
// positions and out-of-range indices are InputErrors that name `source`;
// degenerate triangles are dropped and counted; missing or zero normals are
// computed (area-weighted). Every loader and generator ends with this call.
void finalize_geometry(Scene& scene, const std::string& source);

// Applies x' = scale * x + translate to positions (normals are unchanged for a
// uniform positive scale).
void transform_geometry(Scene& scene, double scale, const glm::dvec3& translate);

// Appends a square of side 2 * half_size at height y, centred on (cx, cz),
// facing +y, with its own material: a ground the model lacks.
void add_ground_plane(Scene& scene, double y, double half_size, glm::dvec2 centre_xz,
                      glm::vec3 color);

// A 64-bit hash of everything in the geometry that changes an AO image.
std::uint64_t geometry_hash(const Scene& scene);

} // namespace ssao
