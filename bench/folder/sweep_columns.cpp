// sweep.csv's columns (folder/layout.h), in the full build only: they
// include every metric unit's, and the renderer-only build has no metrics.
#include "bench/folder/layout.h"
#include "bench/metrics/metric_unit.h"

namespace ssao {

namespace {

// row_kind: "method" (an SSAO method's render), "tuned" (one at its tuned
// parameters, sweep --tuned) or "oracle" (an oracle's image: a reference
// point with samples 0, not a contestant).
const std::vector<std::string> kLayout = {"scene",
                                          "view",
                                          "method",
                                          "row_kind",
                                          "params",
                                          "samples",
                                          "fetches",
                                          "seed",
                                          "accumulate",
                                          "radius_scale",
                                          "width",
                                          "height",
                                          "ao_radius",
                                          "ref_rays",
                                          "gbuffer_ms",
                                          "gbuffer_min_ms",
                                          "gbuffer_max_ms",
                                          "layers_ms",
                                          "layers_min_ms",
                                          "layers_max_ms",
                                          "ssao_ms",
                                          "ssao_min_ms",
                                          "ssao_max_ms",
                                          "blur_ms",
                                          "blur_min_ms",
                                          "blur_max_ms",
                                          "shading_ms",
                                          "shading_min_ms",
                                          "shading_max_ms",
                                          "frame_ms",
                                          "fps",
                                          "timing_mode",
                                          "gl_renderer",
                                          "gl_version",
                                          "rmse_ao",
                                          "rmse_ao_ci_low",
                                          "rmse_ao_ci_high",
                                          "rmse_ao_blurred",
                                          "rmse_ao_blurred_ci_low",
                                          "rmse_ao_blurred_ci_high",
                                          "rmse_shaded",
                                          "rmse_shaded_ci_low",
                                          "rmse_shaded_ci_high",
                                          "rmse_shaded_blurred",
                                          "rmse_shaded_blurred_ci_low",
                                          "rmse_shaded_blurred_ci_high",
                                          "noise_floor",
                                          "rmse_ao_corrected",
                                          "mae_ao",
                                          "mean_ao",
                                          "mean_ao_reference",
                                          "psnr_ao",
                                          "<metrics>", // each metric's columns (metric_unit.h)
                                          "own_channel",
                                          "rmse_own",
                                          "rmse_own_ci_low",
                                          "rmse_own_ci_high",
                                          "limit_samples",
                                          "bias_ao",
                                          "stddev_ao",
                                          "variance_share",
                                          "bias_ao_direct",
                                          "zero_weight_samples",
                                          "worst_error",
                                          "worst_x",
                                          "worst_y",
                                          "share_over_0_1",
                                          "nonfinite",
                                          "code_version",
                                          "cpu",
                                          "isa",
                                          "embree_version",
                                          "code_hash",
                                          "platform",
                                          "reference_hash",
                                          "score_hash",
                                          "row_dir",
                                          "reference"};

} // namespace

// kLayout with "<metrics>" replaced by every metric unit's sweep columns
// (built on first use: other files' statics may ask for it, and a metric
// registered before then is among them).
const std::vector<std::string>& sweep_columns() {
    static const std::vector<std::string> built = [] {
        std::vector<std::string> out;
        for (const std::string& c : kLayout) {
            if (c != "<metrics>") {
                out.push_back(c);
                continue;
            }
            for (const metrics::MetricUnit* m : metrics::metric_units()) {
                out.insert(out.end(), m->sweep_columns.begin(), m->sweep_columns.end());
            }
        }
        return out;
    }();
    return built;
}

} // namespace ssao
