// The reference's machinery, shared with the oracles (reference/oracles/):
// the primary hits of every pixel, then per pixel the AO rays, generated,
// batched and accumulated exactly as the reference's, with what blocks them
// supplied by a RayBlocker. The reference's blocker is the whole scene in
// Embree; an oracle's is one model of what a screen-space method knows.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "reference/ao_reference.h"
#include "scenes/camera.h"

namespace ssao {

// The bounded, faced primary hit of one pixel.
struct SurfacePoint {
    glm::dvec3 position; // world
    glm::vec3 geometric_normal;
    glm::vec3 shading_normal;
    glm::vec3 to_eye; // unit vector
    double depth = 0;
    std::uint32_t triangle = 0; // the scene's triangle
};

struct PrimaryHits {
    int width = 0;
    int height = 0;
    std::vector<SurfacePoint> points; // row-major, row 0 at the top
    std::vector<std::uint8_t> covered;
};

PrimaryHits trace_primary_hits(const EmbreeScene& es, const Camera& cam);

// What blocks AO rays. The rays are Embree's streams, in the local frame of
// the scene they were made for, bounded at tfar = R. For each ray r and
// variant v (an oracle may answer several models in one pass, such as
// several thicknesses) it writes first_hit[r * variants() + v]: the
// distance of the first blocking point, or +inf when none lies within R.
// occluded() is asked only whether (any finite value means blocked);
// closest() is asked the distance (obscurance).
class RayBlocker {
  public:
    virtual ~RayBlocker() = default;
    virtual int variants() const { return 1; }
    virtual void occluded(RTCRay* rays, std::size_t count, float* first_hit) = 0;
    virtual void closest(RTCRayHit* hits, std::size_t count, float* first_hit) = 0;
};

// The whole scene (or any Embree scene in the rays' frame): the reference.
class EmbreeBlocker : public RayBlocker {
  public:
    explicit EmbreeBlocker(const EmbreeScene& es);
    void occluded(RTCRay* rays, std::size_t count, float* first_hit) override;
    void closest(RTCRayHit* hits, std::size_t count, float* first_hit) override;

  private:
    const EmbreeScene& es_;
    RTCIntersectContext ctx_;
};

// One blocker per worker thread.
using BlockerFactory = std::function<std::unique_ptr<RayBlocker>()>;

// One image per variant, each in the reference's layout; `es` is the scene
// the rays are made for (their frame and offsets). Stats count the AO rays
// and the time of the AO pass.
std::vector<ImageChannels> render_ao(const EmbreeScene& es, const Camera& cam,
                                     const PrimaryHits& hits, const ReferenceSettings& settings,
                                     int variants, const BlockerFactory& make_blocker,
                                     ReferenceStats& stats,
                                     const std::function<void(double)>& progress = {});

} // namespace ssao
