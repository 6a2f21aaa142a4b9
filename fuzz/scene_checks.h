// The invariants every loaded Scene keeps (finalize_geometry's promise), which
// the model and card harnesses check on each input that loads.
#pragma once

#include <string>

#include "fuzz/fuzz_input.h"
#include "scenes/scene.h"

namespace ssao::fuzz {

inline void check_scene(const Scene& s) {
    const std::size_t n = s.positions.size();
    require(s.normals.size() == n, "normals do not match positions");
    require(s.uvs.empty() || s.uvs.size() == n, "uvs do not match positions");
    require(s.triangle_materials.size() == s.triangles.size(),
            "triangle_materials do not match triangles");
    for (const auto& p : s.positions) {
        require(finite(p.x) && finite(p.y) && finite(p.z), "a non-finite position");
    }
    for (const auto& uv : s.uvs) {
        require(finite(uv.x) && finite(uv.y), "a non-finite texture coordinate");
    }
    for (const auto& v : s.normals) {
        const double len = std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z);
        require(std::abs(len - 1.0) < 1e-3, "a normal of length " + std::to_string(len));
    }
    for (const auto& t : s.triangles) {
        require(t.x < n && t.y < n && t.z < n, "a triangle index beyond the positions");
    }
    for (const auto m : s.triangle_materials) {
        require(m < s.materials.size(), "a material index beyond the materials");
    }
    for (const auto& m : s.materials) {
        if (m.alpha_mask) {
            const auto& a = *m.alpha_mask;
            require(a.width > 0 && a.height > 0 &&
                        a.alpha.size() == static_cast<std::size_t>(a.width) * a.height,
                    "an alpha mask whose size does not match its texels");
        }
    }
}

} // namespace ssao::fuzz
