// The scene as Embree sees it: one triangle geometry in a local frame centred
// on the scene's bounding box (subtracted in double, so that geometry far
// from the origin keeps float precision), robust (watertight) traversal, and
// an alpha-mask filter where any material has a mask.
#pragma once

#include <string>

#include <embree3/rtcore.h>

#include "scene.h"

namespace ssao {

class EmbreeScene {
  public:
    // threads = 0 uses every core.
    EmbreeScene(const Scene& scene, int threads);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    RTCScene handle() const { return scene_; }
    const Scene& scene() const { return source_; }
    // World position of the local frame's origin.
    const glm::dvec3& frame_origin() const { return frame_origin_; }
    double max_extent() const { return max_extent_; } // of the scene's bounding box
    glm::vec3 to_local(const glm::dvec3& world) const { return glm::vec3(world - frame_origin_); }

  private:
    void release();

    const Scene& source_;
    glm::dvec3 frame_origin_;
    double max_extent_;
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    std::string last_error_;
};

} // namespace ssao
