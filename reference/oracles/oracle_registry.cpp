// The oracles, one entry each, and the pass that renders one.
#include <chrono>
#include <limits>
#include <stdexcept>

#include "common/error.h"
#include "reference/oracles/oracle.h"

namespace ssao {

namespace {

std::deque<Oracle>& registry() {
    static std::deque<Oracle> entries = {
        {find_oracle_info("onscreen"), prepare_onscreen},
        {find_oracle_info("two-layer"), prepare_two_layer},
        {find_oracle_info("backface"), prepare_backface},
        {find_oracle_info("heightfield"), prepare_depth_march},
        {find_oracle_info("thick"), prepare_depth_march},
    };
    return entries;
}

} // namespace

const std::deque<Oracle>& oracles() {
    return registry();
}

void register_oracle(const Oracle& oracle) {
    for (const Oracle& o : registry()) {
        if (&o.info == &oracle.info) {
            throw std::logic_error("oracle '" + oracle.info.name + "' registered twice");
        }
    }
    registry().push_back(oracle);
}

const Oracle& find_oracle(const std::string& name) {
    const OracleInfo& info = find_oracle_info(name); // names the valid ones
    for (const Oracle& o : oracles()) {
        if (&o.info == &info) {
            return o;
        }
    }
    throw InputError("oracle '" + name + "' has no implementation in this build");
}

namespace {

// One pass of `oracle` with its variants (thickness unchecked).
std::vector<ImageChannels> render_variants(const Oracle& oracle, const EmbreeScene& scene,
                                           const View& view, const ReferenceSettings& settings,
                                           const std::vector<double>& thickness, int threads,
                                           ReferenceStats& stats,
                                           const std::function<void(double)>& progress) {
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

} // namespace

std::vector<ImageChannels> render_oracle(const Oracle& oracle, const EmbreeScene& scene,
                                         const View& view, const ReferenceSettings& settings,
                                         const std::vector<double>& thickness, int threads,
                                         ReferenceStats& stats,
                                         const std::function<void(double)>& progress) {
    validate(settings);
    validate_thickness(oracle.info, thickness);
    return render_variants(oracle, scene, view, settings, thickness, threads, stats, progress);
}

std::vector<ImageChannels> render_depth_marches(const EmbreeScene& scene, const View& view,
                                                const ReferenceSettings& settings,
                                                const std::vector<double>& thickness, int threads,
                                                ReferenceStats& stats,
                                                const std::function<void(double)>& progress) {
    validate(settings);
    const Oracle& thick = find_oracle("thick");
    validate_thickness(thick.info, thickness);
    std::vector<double> variants = {std::numeric_limits<double>::infinity()}; // the heightfield
    variants.insert(variants.end(), thickness.begin(), thickness.end());
    return render_variants(thick, scene, view, settings, variants, threads, stats, progress);
}

} // namespace ssao
