// onscreen: AO traced with Embree against only the triangles that are the
// primary hit of at least one pixel of the view. What a screen-space method
// cannot have, even with perfect visibility tests: the geometry the camera
// never sees (behind other surfaces, outside the image, back faces). The
// subset lives in the whole scene's frame, so each ray is the reference's
// bit for bit, and a ray that meets only seen triangles gives the
// reference's answer exactly.
#include <vector>

#include "reference/oracles/oracle.h"

namespace ssao {

namespace {

class OnscreenView : public OracleView {
  public:
    OnscreenView(const OracleInput& in, const std::vector<bool>& seen)
        : subset_(in.scene.scene(), in.threads, seen, in.scene) {}
    int variants() const override { return 1; }
    std::unique_ptr<RayBlocker> blocker() const override {
        return std::make_unique<EmbreeBlocker>(subset_);
    }

  private:
    EmbreeScene subset_;
};

} // namespace

std::unique_ptr<OracleView> prepare_onscreen(const OracleInput& in) {
    std::vector<bool> seen(in.scene.scene().triangles.size(), false);
    for (std::size_t i = 0; i < in.hits.points.size(); ++i) {
        if (in.hits.covered[i]) {
            seen[in.hits.points[i].triangle] = true;
        }
    }
    return std::make_unique<OnscreenView>(in, seen);
}

} // namespace ssao
