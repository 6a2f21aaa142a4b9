#include "scenes/builtin/mesh_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace ssao {

std::uint32_t MeshBuilder::material(const std::string& name, glm::vec3 base_color) {
    scene_.materials.push_back(Material{name, base_color, std::nullopt});
    return static_cast<std::uint32_t>(scene_.materials.size() - 1);
}

std::uint32_t MeshBuilder::vertex(glm::dvec3 p, glm::dvec3 n) {
    scene_.positions.push_back(p);
    scene_.normals.push_back(glm::vec3(glm::normalize(n)));
    return static_cast<std::uint32_t>(scene_.positions.size() - 1);
}

void MeshBuilder::quad(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, glm::dvec3 p3,
                       std::uint32_t material) {
    const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
    const std::uint32_t a = vertex(p0, n);
    const std::uint32_t b = vertex(p1, n);
    const std::uint32_t c = vertex(p2, n);
    const std::uint32_t d = vertex(p3, n);
    scene_.triangles.emplace_back(a, b, c);
    scene_.triangles.emplace_back(a, c, d);
    scene_.triangle_materials.insert(scene_.triangle_materials.end(), 2, material);
}

void MeshBuilder::box(glm::dvec3 center, glm::dvec3 half_extent, double yaw_deg,
                      std::uint32_t material, bool inward) {
    const double yaw = yaw_deg * M_PI / 180.0;
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    auto corner = [&](int i) {
        const glm::dvec3 local((i & 1 ? 1 : -1) * half_extent.x, (i & 2 ? 1 : -1) * half_extent.y,
                               (i & 4 ? 1 : -1) * half_extent.z);
        return center + glm::dvec3(c * local.x + s * local.z, local.y, -s * local.x + c * local.z);
    };
    // Corner indices of each face, counter-clockwise seen from outside.
    constexpr std::array<std::array<int, 4>, 6> faces{
        {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3}, {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}}};
    for (const auto& f : faces) {
        if (inward) {
            quad(corner(f[3]), corner(f[2]), corner(f[1]), corner(f[0]), material);
        } else {
            quad(corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3]), material);
        }
    }
}

void MeshBuilder::icosphere(glm::dvec3 center, double radius, int subdivisions,
                            std::uint32_t material) {
    // Icosahedron with a vertex on -y, so the sphere rests on one vertex.
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                 {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                 {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<glm::uvec3> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    // Rotate vertex 2's direction onto -y.
    const glm::dvec3 from = glm::normalize(v[2]);
    const glm::dvec3 to(0, -1, 0);
    const glm::dvec3 axis = glm::normalize(glm::cross(from, to));
    const double angle = std::acos(glm::dot(from, to));
    for (glm::dvec3& p : v) {
        p = glm::normalize(p);
        p = p * std::cos(angle) + glm::cross(axis, p) * std::sin(angle) +
            axis * glm::dot(axis, p) * (1 - std::cos(angle));
    }
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto [it, inserted] = mid.try_emplace(key, static_cast<std::uint32_t>(v.size()));
            if (inserted) {
                v.push_back(glm::normalize(v[a] + v[b]));
            }
            return it->second;
        };
        std::vector<glm::uvec3> next;
        for (const glm::uvec3& tri : f) {
            const std::uint32_t ab = midpoint(tri.x, tri.y);
            const std::uint32_t bc = midpoint(tri.y, tri.z);
            const std::uint32_t ca = midpoint(tri.z, tri.x);
            next.insert(next.end(),
                        {{tri.x, ab, ca}, {tri.y, bc, ab}, {tri.z, ca, bc}, {ab, bc, ca}});
        }
        f.swap(next);
    }
    const auto base = static_cast<std::uint32_t>(scene_.positions.size());
    for (const glm::dvec3& d : v) {
        vertex(center + radius * d, d);
    }
    for (const glm::uvec3& tri : f) {
        scene_.triangles.push_back(tri + glm::uvec3(base));
        scene_.triangle_materials.push_back(material);
    }
}

void MeshBuilder::cylinder(glm::dvec3 base, double radius, double height, int segments,
                           std::uint32_t material) {
    const glm::dvec3 up(0, height, 0);
    const glm::dvec3 top = base + up;
    for (int i = 0; i < segments; ++i) {
        const double a0 = 2 * M_PI * i / segments;
        const double a1 = 2 * M_PI * (i + 1) / segments;
        const glm::dvec3 d0(std::cos(a0), 0, -std::sin(a0));
        const glm::dvec3 d1(std::cos(a1), 0, -std::sin(a1));
        // Side with smooth normals; caps flat.
        const std::uint32_t a = vertex(base + radius * d0, d0);
        const std::uint32_t b = vertex(base + radius * d1, d1);
        const std::uint32_t c = vertex(top + radius * d1, d1);
        const std::uint32_t d = vertex(top + radius * d0, d0);
        scene_.triangles.insert(scene_.triangles.end(), {{a, b, c}, {a, c, d}});
        const std::uint32_t t0 = vertex(top, {0, 1, 0});
        const std::uint32_t t1 = vertex(top + radius * d0, {0, 1, 0});
        const std::uint32_t t2 = vertex(top + radius * d1, {0, 1, 0});
        const std::uint32_t b0 = vertex(base, {0, -1, 0});
        const std::uint32_t b1 = vertex(base + radius * d1, {0, -1, 0});
        const std::uint32_t b2 = vertex(base + radius * d0, {0, -1, 0});
        scene_.triangles.insert(scene_.triangles.end(), {{t0, t1, t2}, {b0, b1, b2}});
        scene_.triangle_materials.insert(scene_.triangle_materials.end(), 4, material);
    }
}

} // namespace ssao
