// The scene as Embree sees it: one triangle geometry in a local frame centred
// on the scene's bounding box (subtracted in double, so that geometry far
// from the origin keeps float precision), robust (watertight) traversal, and
// an alpha-mask filter where any material has a mask.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "scenes/scene.h"

namespace ssao {

class EmbreeScene {
  public:
    // threads = 0 uses every core.
    EmbreeScene(const Scene& scene, int threads);
    // Only the triangles with keep[t] set, in the frame (origin and extent) of
    // `frame`, so that rays made for `frame` mean the same here: the
    // onscreen oracle's scene of the triangles a view sees.
    EmbreeScene(const Scene& scene, int threads, const std::vector<bool>& keep,
                const EmbreeScene& frame);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    RTCScene handle() const { return scene_; }
    const Scene& scene() const { return source_; }
    // World position of the local frame's origin.
    const glm::dvec3& frame_origin() const { return frame_origin_; }
    double max_extent() const { return max_extent_; } // of the scene's bounding box
    glm::vec3 to_local(const glm::dvec3& world) const { return glm::vec3(world - frame_origin_); }
    // The scene's triangle behind an Embree primID.
    std::uint32_t source_triangle(unsigned prim_id) const { return source_triangle_[prim_id]; }

  private:
    void build(int threads, const std::vector<bool>* keep);
    void release();

    const Scene& source_;
    std::vector<std::uint32_t> source_triangle_; // Embree primID -> scene triangle
    glm::dvec3 frame_origin_;
    double max_extent_;
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    std::string last_error_;
};

} // namespace ssao
