// backface: the depth buffer and a back-face depth pass that keeps, per
// texel, the nearest back face behind its first hit. Each texel is solid
// from its front down to that back face: the true thickness of closed
// geometry along the view ray. Where no back face lies behind (open
// geometry: a single-sided wall, a floor), the texel is a slab of T R as in
// the thick oracle, so the oracle takes thicknesses as thick does.
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reference/oracles/oracle.h"

namespace ssao {

namespace {

// Per texel, the depth from its first hit down to the nearest back face
// behind it (NaN: none). The hit itself, seen from behind, is not behind it:
// a back-face pass tests depth > the first hit's + kBackFaceGap R.
std::vector<double> back_face_thickness(const OracleInput& in) {
    std::vector<double> out(in.hits.points.size(), std::nan(""));
    tbb::parallel_for(
        tbb::blocked_range<int>(0, in.hits.height), [&](const tbb::blocked_range<int>& rows) {
            for (int y = rows.begin(); y != rows.end(); ++y) {
                for (int x = 0; x < in.hits.width; ++x) {
                    const std::size_t i = static_cast<std::size_t>(y) * in.hits.width + x;
                    if (!in.hits.covered[i]) {
                        continue;
                    }
                    const double depth = in.hits.points[i].depth;
                    const auto back = nearest_hit_behind(in.scene, in.camera, x, y,
                                                         depth + kBackFaceGap * in.settings.ao_radius_world,
                                                         Facing::back);
                    if (back && back->depth > depth) {
                        out[i] = back->depth - depth;
                    }
                }
            }
        });
    return out;
}

} // namespace

std::unique_ptr<OracleView> prepare_backface(const OracleInput& in) {
    DepthLayers layers;
    layers.front_thickness = back_face_thickness(in);
    return prepare_layered_depth_march(in, std::move(layers));
}

} // namespace ssao
