// What a rasterizer's extra depth layers hold, traced along a pixel's primary
// ray (t = depth): the nearest surface behind a depth, of one facing (a
// triangle is front-facing where its counter-clockwise side faces the eye).
// A back-face pass that keeps the nearest back face behind the first hit
// holds the first back face behind that hit; a deep G-buffer's second layer
// (Mara, McGuire, Nowrouzezahrai and Luebke 2016) the first front face at
// least a minimum separation behind it.
#pragma once

#include <optional>

#include "reference/ao_render.h"
#include "reference/embree_scene.h"

namespace ssao {

enum class Facing { front, back };

struct LayerHit {
    glm::dvec3 position;        // world
    glm::vec3 geometric_normal; // unit, toward the eye
    double depth = 0;
};

// The nearest hit of pixel (x, y)'s primary ray deeper than `min_depth`
// whose triangle has `facing` (alpha masks cut it as they cut the
// reference's rays); none within the camera's far plane, or after 256
// surfaces of the other facing.
std::optional<LayerHit> nearest_hit_behind(const EmbreeScene& es, const Camera& cam, int x, int y,
                                           double min_depth, Facing facing);

} // namespace ssao
