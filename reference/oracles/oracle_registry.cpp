// The oracles, one entry each, and the pass that renders one.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "error.h"
#include "oracles/oracle.h"

namespace ssao {

const std::vector<Oracle>& oracles() {
    static const std::vector<Oracle> registry = {
        {"onscreen",
         "the triangles seen by at least one pixel of the view, traced exactly (any visibility "
         "test a screen-space method could make, with perfect precision)",
         "geometry the camera never sees: hidden behind other surfaces or outside the image", false,
         prepare_onscreen},
        {"heightfield",
         "the view's depth buffer, each texel its primary hit's tangent plane, with everything "
         "behind the first surface solid (the horizon-based methods' model); rays marched through "
         "every texel they cross, up to R",
         "what lies behind the first surface (it is taken as solid), and outside the image "
         "(nothing occludes there)",
         false, prepare_depth_march},
        {"thick",
         "the view's depth buffer with each texel a slab of thickness T R along the view ray's "
         "depth (the thickness-aware methods' model); the same exact march",
         "everything deeper than T R behind a visible surface, and outside the image", true,
         prepare_depth_march},
    };
    return registry;
}

const Oracle& find_oracle(const std::string& name) {
    std::string valid;
    for (const Oracle& o : oracles()) {
        if (o.name == name) {
            return o;
        }
        valid += (valid.empty() ? "" : ", ") + o.name;
    }
    throw InputError("oracle '" + name + "': expected one of " + valid);
}

void validate_thickness(const Oracle& oracle, const std::vector<double>& thickness) {
    if (!oracle.takes_thickness) {
        if (!thickness.empty()) {
            throw InputError("--thickness: the " + oracle.name +
                             " oracle takes no thickness (only thick does)");
        }
        return;
    }
    if (thickness.empty() || thickness.size() > kMaxOracleVariants) {
        throw InputError("--thickness: the thick oracle needs 1 to " +
                         std::to_string(kMaxOracleVariants) + " thicknesses (in units of R)");
    }
    for (double t : thickness) {
        if (!std::isfinite(t) || t <= 0) {
            char text[40];
            std::snprintf(text, sizeof text, "%g", t);
            throw InputError("--thickness " + std::string(text) +
                             ": expected a finite thickness > 0, in units of the AO radius");
        }
    }
}

std::vector<ImageChannels> render_oracle(const Oracle& oracle, const EmbreeScene& scene,
                                         const View& view, const ReferenceSettings& settings,
                                         const std::vector<double>& thickness, int threads,
                                         ReferenceStats& stats,
                                         const std::function<void(double)>& progress) {
    validate(settings);
    validate_thickness(oracle, thickness);
    const auto start = std::chrono::steady_clock::now();
    const Camera cam(view, settings.width, settings.height);
    const PrimaryHits hits = trace_primary_hits(scene, cam);
    const std::unique_ptr<OracleView> prepared =
        oracle.prepare(OracleInput{scene, cam, hits, settings, thickness, threads});
    std::vector<ImageChannels> images = render_ao(
        scene, cam, hits, settings, prepared->variants(), [&] { return prepared->blocker(); },
        stats, progress);
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return images;
}

} // namespace ssao
