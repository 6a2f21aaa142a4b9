#include "scenes/scene.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <xxhash.h>

#include "common/error.h"

namespace ssao {

bool AlphaMask::opaque_at(glm::vec2 uv) const {
    if (width <= 0 || height <= 0) {
        return true;
    }
    // Nearest texel with repeat wrapping; floor keeps negative uvs consistent.
    const float fu = uv.x - std::floor(uv.x);
    const float fv = uv.y - std::floor(uv.y);
    const int x = std::min(width - 1, static_cast<int>(fu * static_cast<float>(width)));
    const int y = std::min(height - 1, static_cast<int>(fv * static_cast<float>(height)));
    const float a = static_cast<float>(alpha[static_cast<std::size_t>(y) * width + x]) / 255.0f;
    return a >= cutoff;
}

double Bounds::max_extent() const {
    const glm::dvec3 d = max - min;
    return std::max({d.x, d.y, d.z});
}

bool Scene::has_alpha_masks() const {
    return std::any_of(materials.begin(), materials.end(),
                       [](const Material& m) { return m.alpha_mask.has_value(); });
}

Bounds Scene::bounds() const {
    Bounds b;
    if (positions.empty()) {
        return b;
    }
    b.min = b.max = positions.front();
    for (const glm::dvec3& p : positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

namespace {

bool is_finite(const glm::dvec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

void check_positions(const Scene& scene, const std::string& source) {
    for (std::size_t i = 0; i < scene.positions.size(); ++i) {
        if (!is_finite(scene.positions[i])) {
            const glm::dvec3& p = scene.positions[i];
            std::ostringstream msg;
            msg << source << ": vertex " << i << " has a non-finite position (" << p.x << ", "
                << p.y << ", " << p.z << ")";
            throw InputError(msg.str());
        }
    }
}

void check_indices(const Scene& scene, const std::string& source) {
    const std::size_t vertex_count = scene.positions.size();
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            if (scene.triangles[t][k] >= vertex_count) {
                throw InputError(source + ": triangle " + std::to_string(t) + " has index " +
                                 std::to_string(scene.triangles[t][k]) + ", but there are only " +
                                 std::to_string(vertex_count) + " vertices");
            }
        }
    }
    if (scene.triangle_materials.size() != scene.triangles.size()) {
        throw InputError(source + ": material list does not match the triangle count");
    }
    for (std::size_t t = 0; t < scene.triangle_materials.size(); ++t) {
        if (scene.triangle_materials[t] >= scene.materials.size()) {
            throw InputError(source + ": triangle " + std::to_string(t) + " uses material " +
                             std::to_string(scene.triangle_materials[t]) + ", but there are only " +
                             std::to_string(scene.materials.size()));
        }
    }
}

glm::dvec3 face_cross(const Scene& scene, const glm::uvec3& tri) {
    const glm::dvec3& p0 = scene.positions[tri.x];
    return glm::cross(scene.positions[tri.y] - p0, scene.positions[tri.z] - p0);
}

// A triangle is degenerate when its area vanishes relative to its edges, so
// the test does not depend on the scene's units.
bool is_degenerate(const Scene& scene, const glm::uvec3& tri) {
    if (tri.x == tri.y || tri.y == tri.z || tri.x == tri.z) {
        return true;
    }
    const glm::dvec3& p0 = scene.positions[tri.x];
    const double e1 = glm::length(scene.positions[tri.y] - p0);
    const double e2 = glm::length(scene.positions[tri.z] - p0);
    const double area2 = glm::length(face_cross(scene, tri));
    return !(area2 > 1e-12 * e1 * e2);
}

void drop_degenerate(Scene& scene) {
    std::size_t kept = 0;
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
        if (!is_degenerate(scene, scene.triangles[t])) {
            scene.triangles[kept] = scene.triangles[t];
            scene.triangle_materials[kept] = scene.triangle_materials[t];
            ++kept;
        }
    }
    scene.stats.dropped_degenerate += scene.triangles.size() - kept;
    scene.triangles.resize(kept);
    scene.triangle_materials.resize(kept);
}

bool usable_normal(const glm::vec3& n) {
    const float len2 = glm::dot(n, n);
    return std::isfinite(len2) && len2 > 1e-12f;
}

// Area-weighted vertex normals (the sum of unnormalised face normals), for
// the vertices that have no usable normal of their own. A vertex whose face
// normals cancel takes the normal of its largest triangle.
void compute_missing_normals(Scene& scene) {
    const std::size_t n = scene.positions.size();
    if (scene.normals.size() != n) {
        scene.normals.assign(n, glm::vec3(0.0f));
    }
    std::vector<char> needs(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        needs[i] = usable_normal(scene.normals[i]) ? 0 : 1;
    }
    std::vector<glm::dvec3> sum(n, glm::dvec3(0.0));
    std::vector<glm::dvec3> largest(n, glm::dvec3(0.0));
    for (const glm::uvec3& tri : scene.triangles) {
        const glm::dvec3 c = face_cross(scene, tri);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = tri[k];
            sum[v] += c;
            if (glm::dot(c, c) > glm::dot(largest[v], largest[v])) {
                largest[v] = c;
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!needs[i]) {
            scene.normals[i] = glm::normalize(scene.normals[i]);
            continue;
        }
        glm::dvec3 s = glm::length(sum[i]) > 1e-6 * glm::length(largest[i]) ? sum[i] : largest[i];
        scene.normals[i] = glm::dot(s, s) > 0 ? glm::vec3(glm::normalize(s)) : glm::vec3(0, 1, 0);
        ++scene.stats.computed_normals;
    }
}

} // namespace

void finalize_geometry(Scene& scene, const std::string& source) {
    if (scene.materials.empty()) {
        scene.materials.push_back(Material{"default", glm::vec3(0.8f), std::nullopt});
    }
    if (scene.triangle_materials.empty()) {
        scene.triangle_materials.assign(scene.triangles.size(), 0u);
    }
    check_positions(scene, source);
    check_indices(scene, source);
    if (!scene.uvs.empty() && scene.uvs.size() != scene.positions.size()) {
        throw InputError(source + ": texture coordinates do not match the vertex count");
    }
    for (std::size_t i = 0; i < scene.uvs.size(); ++i) {
        // an alpha-mask lookup would turn a non-finite one into a texel index
        if (!std::isfinite(scene.uvs[i].x) || !std::isfinite(scene.uvs[i].y)) {
            throw InputError(source + ": vertex " + std::to_string(i) +
                             " has a texture coordinate that is not a finite number");
        }
    }
    drop_degenerate(scene);
    if (scene.triangles.empty()) {
        throw InputError(source + ": no usable triangles");
    }
    compute_missing_normals(scene);
}

void transform_geometry(Scene& scene, double scale, const glm::dvec3& translate) {
    for (glm::dvec3& p : scene.positions) {
        p = scale * p + translate;
    }
}

void add_ground_plane(Scene& scene, double y, double half_size, glm::dvec2 centre_xz,
                      glm::vec3 color) {
    const auto first = static_cast<std::uint32_t>(scene.positions.size());
    const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
        scene.positions.push_back(
            {centre_xz.x + c[0] * half_size, y, centre_xz.y + c[1] * half_size});
        scene.normals.push_back({0, 1, 0});
        if (!scene.uvs.empty()) {
            scene.uvs.push_back({0, 0}); // the ground's material has no mask
        }
    }
    const auto material = static_cast<std::uint32_t>(scene.materials.size());
    scene.materials.push_back(Material{"ground", color, std::nullopt});
    // Counter-clockwise seen from above (+y): (-,-) (-,+) (+,+), then (+,+) (+,-) (-,-).
    scene.triangles.push_back({first, first + 3, first + 2});
    scene.triangles.push_back({first + 2, first + 1, first});
    scene.triangle_materials.insert(scene.triangle_materials.end(), 2, material);
}

std::uint64_t geometry_hash(const Scene& scene) {
    XXH3_state_t* state = XXH3_createState();
    XXH3_64bits_reset(state);
    auto add = [&](const auto& vec) {
        if (!vec.empty()) {
            XXH3_64bits_update(state, vec.data(), vec.size() * sizeof(vec[0]));
        }
    };
    add(scene.positions);
    add(scene.normals);
    add(scene.uvs);
    add(scene.triangles);
    add(scene.triangle_materials);
    for (const Material& m : scene.materials) {
        if (m.alpha_mask) {
            add(m.alpha_mask->alpha);
            XXH3_64bits_update(state, &m.alpha_mask->cutoff, sizeof(float));
        }
    }
    const std::uint64_t h = XXH3_64bits_digest(state);
    XXH3_freeState(state);
    return h;
}

} // namespace ssao

namespace ssao {

std::string dropped_geometry_note(const std::string& scene_name, const GeometryStats& stats) {
    if (stats.dropped_degenerate == 0) {
        return "";
    }
    return "scene '" + scene_name + "': dropped " + std::to_string(stats.dropped_degenerate) +
           " degenerate (zero-area) triangle" + (stats.dropped_degenerate == 1 ? "" : "s") +
           " on load (their area vanishes relative to their edges, so neither renderer draws "
           "them)";
}

} // namespace ssao
