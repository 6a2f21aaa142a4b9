// The objective `ssaobench tune` minimizes, of one method against the
// reference over a set of views, at N samples and fixed seeds (so that it is
// deterministic), after the calibration fitted in closed form on those
// views: an RMSE (of the raw or blurred AO, or of the shaded frame; the root
// of the mean over views of each view's MSE) or ssim_shaded, 1 - SSIM of the
// shaded frame's tone-mapped luminance, pooled over covered pixels and
// averaged over views (a perceptual objective, which a flattened image does
// not please as it pleases an RMSE). Renders are cached by parameters (every fold's search starts
// from the same points) and each scene's G-buffer is kept between renders
// (RenderSettings::ao_only).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "bench/tune/calibration.h"
#include "common/image.h"
#include "renderers/renderer.h"
#include "renderers/ssao/registry.h"

namespace ssao::tune {

// One view that tune trains on or scores: the folds are made of scenes.
struct TuneView {
    std::string scene;
    const View* view = nullptr;
    Renderer* renderer = nullptr;
    const ImageChannels* reference = nullptr; // AO and mask at the tune's size
};

struct ObjectiveSettings {
    std::string objective = "rmse_ao"; // one of objective_names()
    int samples = 64;
    int width = 256;
    int height = 256;
    std::string calibration = "affine"; // one of calibration_names()
    std::uint32_t seed = 0;
    bool shading_normal = false;
};

// The objectives tune knows, as the sweep.csv columns they equal.
const std::vector<std::string>& objective_names();

using Params = std::map<std::string, std::string>;

class MethodObjective {
  public:
    // `fixed`: the method's parameters that are not searched (--param).
    MethodObjective(const SsaoMethod& method, Params fixed, const std::vector<TuneView>& views,
                    const ObjectiveSettings& settings);

    struct Score {
        double value = 0; // the objective's
        Calibration calibration;
    };
    // The calibration fitted on `views` (indices into the views; the identity
    // without calibration) and the objective there with it.
    Score fit(const Params& searched, const std::vector<int>& views);
    // The objective on `views` with a given calibration.
    double score(const Params& searched, const std::vector<int>& views,
                 const Calibration& calibration);
    // What every objective's fits are compared by: the objective, the RMSE of
    // the (calibrated) AO, and the contrast kept, sqrt(sum over views of the
    // output's variance over covered pixels / the same of the reference).
    struct Measures {
        double objective = 0, rmse_ao = 0, std_ratio = 0;
    };
    Measures measure(const Params& searched, const std::vector<int>& views,
                     const Calibration& calibration);
    int renders() const { return renders_; } // renders made so far (cache misses)

  private:
    // A render's covered pixels: its AO; for rmse_shaded its shaded RGB and
    // for rmse_ao_blurred its blurred AO (what the objective compares where
    // it is not the AO); for ssim_shaded the whole frame's tone-mapped
    // luminance.
    struct Pixels {
        std::vector<float> ao, scored, luma;
    };
    // What a view's renders are scored against, taken from its first render.
    struct ViewTruth {
        std::vector<std::size_t> covered;
        std::vector<float> ao, shaded, luma;
    };
    void first_truth(const ImageChannels& reference, const ImageChannels& render,
                     ViewTruth& truth) const;
    bool shaded() const;
    const Pixels& pixels(const Params& searched, int view, const Calibration& calibration);
    // The view's calibrated AO (on the CPU for rmse_ao, else the shader's).
    std::vector<float> calibrated_ao(const Params& searched, int view,
                                     const Calibration& calibration);
    // Its MSE, or for ssim_shaded 1 - SSIM.
    double view_loss(const Params& searched, int view, const Calibration& calibration);

    const SsaoMethod& method_;
    Params fixed_;
    const std::vector<TuneView>& views_;
    ObjectiveSettings settings_;
    std::vector<ViewTruth> truth_;
    std::map<std::string, Pixels> cache_; // by parameters, calibration and view
    int renders_ = 0;
};

} // namespace ssao::tune
