// Small helpers that append primitives to a Scene, for the built-in
// procedural scenes and for tests. Faces wind counter-clockwise seen from the
// side their normal points to.
#pragma once

#include <string>

#include "scenes/scene.h"

namespace ssao {

class MeshBuilder {
  public:
    explicit MeshBuilder(Scene& scene) : scene_(scene) {}

    std::uint32_t material(const std::string& name, glm::vec3 base_color);
    // A planar quad p0 p1 p2 p3, counter-clockwise around its normal.
    void quad(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, glm::dvec3 p3, std::uint32_t material);
    // An axis-aligned box turned by yaw_deg about +y through its centre;
    // faces point out, or in (a room seen from inside) when `inward`.
    void box(glm::dvec3 center, glm::dvec3 half_extent, double yaw_deg, std::uint32_t material,
             bool inward = false);
    // A sphere subdivided from an icosahedron: 20 * 4^subdivisions triangles,
    // vertices exactly on the sphere, smooth normals, one vertex at the bottom.
    void icosphere(glm::dvec3 center, double radius, int subdivisions, std::uint32_t material);
    // A capped cylinder standing on `base` along +y.
    void cylinder(glm::dvec3 base, double radius, double height, int segments,
                  std::uint32_t material);

  private:
    std::uint32_t vertex(glm::dvec3 p, glm::dvec3 n);
    Scene& scene_;
};

} // namespace ssao
