// The ambient-occlusion reference: per pixel, the primary hit (view depth,
// geometric and shading normals, world position), then rays over the
// hemisphere of the geometric normal faced toward the viewer, bounded at the
// AO radius, fully visible = 1 (pbrt's convention).
//
// Channels written (all float):
//   AO, AO_se                 cosine-weighted AO (1/pi) int V_R cos dw, and
//                             its standard error (the default target)
//   AO_uniform, AO_uniform_se uniformly weighted AO (1/2pi) int V_R dw, the
//                             paper's Eq. 8
//   obscurance, obscurance_se, obscurance_uniform, obscurance_uniform_se
//                             with --obscurance only: 1 - mean W(t) over the
//                             cosine / uniform rays, W(t) = 1 - t^2/R^2 for a
//                             hit at t <= R (HBAO's falloff; closest hits)
//   depth                     view depth (0 where nothing is hit)
//   Ng.X/Y/Z, Ns.X/Y/Z        geometric and shading normal, world space,
//                             faced toward the viewer
//   P.X/Y/Z                   world position
//   mask                      1 where a surface is hit, 0 for background
// Background pixels have AO = 1 and standard error 0.
#pragma once

#include <cstdint>
#include <functional>

#include "common/image.h"
#include "reference/embree_scene.h"
#include "reference/reference_settings.h"

namespace ssao {

struct ReferenceStats {
    double seconds = 0;         // primary hits and AO rays, not the BVH build
    double primary_seconds = 0; // of which the primary hits
    double bvh_seconds = 0;     // the BVH build (recorded by whoever built it)
    std::uint64_t ao_rays = 0;  // hemisphere rays traced
    double rays_per_second() const { return seconds > 0 ? ao_rays / seconds : 0; }
};

// `progress` is called with the fraction done, from worker threads.
ImageChannels render_reference(const EmbreeScene& scene, const View& view,
                               const ReferenceSettings& settings, ReferenceStats& stats,
                               const std::function<void(double)>& progress = {});

} // namespace ssao
