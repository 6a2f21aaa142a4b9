// two-layer: a deep G-buffer of two layers (Mara, McGuire, Nowrouzezahrai
// and Luebke 2016, "Deep G-Buffers for Stable Global Illumination
// Approximation"; Bavoil and Sainz 2009, multi-layer SSAO): the depth
// buffer, and per texel the first front-facing surface at least a minimum
// separation of kTwoLayerSeparation R behind its first hit, each layer a
// slab of T R (the thick oracle's model, twice). What it adds over thick:
// the surfaces hidden right behind the first, such as a box behind a wall.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reference/oracles/oracle.h"

namespace ssao {

std::unique_ptr<OracleView> prepare_two_layer(const OracleInput& in) {
    DepthLayers layers;
    layers.second.resize(in.hits.points.size());
    const double separation = kTwoLayerSeparation * in.settings.ao_radius_world;
    tbb::parallel_for(
        tbb::blocked_range<int>(0, in.hits.height), [&](const tbb::blocked_range<int>& rows) {
            for (int y = rows.begin(); y != rows.end(); ++y) {
                for (int x = 0; x < in.hits.width; ++x) {
                    const std::size_t i = static_cast<std::size_t>(y) * in.hits.width + x;
                    if (in.hits.covered[i]) {
                        layers.second[i] =
                            nearest_hit_behind(in.scene, in.camera, x, y,
                                               in.hits.points[i].depth + separation, Facing::front);
                    }
                }
            }
        });
    return prepare_layered_depth_march(in, std::move(layers));
}

} // namespace ssao
