// What a reference is rendered with: resolution, AO radius, rays and their
// batches, seed, and whether obscurance is traced too. Kept apart from the
// Embree tracer so that the renderer-only build can find references (by
// their cache key) without linking Embree.
#pragma once

#include <cstdint>

namespace ssao {

struct ReferenceSettings {
    int width = 512;
    int height = 512;
    double ao_radius_world = 1.0;
    int rays = 256;   // per pixel and per definition (cosine, uniform)
    int batches = 16; // independently scrambled batches for the standard error
    std::uint64_t seed = 0;
    bool obscurance = false;
    // The AO rays' hemisphere: the geometric normal's (false, default) or the
    // shading normal's; rays of the shading hemisphere below the geometric
    // surface count as blocked.
    bool shading_normal = false;
    // Only the cosine-weighted definitions (AO, and obscurance with it): half
    // the rays. The oracles of a sweep, which score AO only (oracle_settings).
    bool cosine_only = false;
    bool operator==(const ReferenceSettings&) const = default;
};

// What the oracles are rendered with, given the reference's settings: the
// same rays, cosine-weighted only (every oracle row is scored on AO).
inline ReferenceSettings oracle_settings(ReferenceSettings reference) {
    reference.cosine_only = true;
    return reference;
}

// Throws InputError when the settings are out of range (names the setting).
void validate(const ReferenceSettings& settings);

} // namespace ssao
