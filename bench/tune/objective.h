// The objective `ssaobench tune` minimizes: the RMSE of one method against
// the reference over a set of views, at N samples and fixed seeds (so that
// it is deterministic), after the calibration fitted in closed form on those
// views. Renders are cached by parameters (every fold's search starts from
// the same points) and each scene's G-buffer is kept between renders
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
    std::string objective = "rmse_ao"; // rmse_ao, rmse_ao_blurred or rmse_shaded
    int samples = 64;
    int width = 256;
    int height = 256;
    bool calibrate = true;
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
        double rmse = 0; // root of the mean over views of each view's MSE
        Calibration calibration;
    };
    // The calibration fitted on `views` (indices into the views; the identity
    // without calibration) and the RMSE there with it.
    Score fit(const Params& searched, const std::vector<int>& views);
    // The RMSE on `views` with a given calibration.
    double score(const Params& searched, const std::vector<int>& views,
                 const Calibration& calibration);
    int renders() const { return renders_; } // renders made so far (cache misses)

  private:
    // A render's covered pixels: its AO (raw, or blurred for rmse_ao_blurred)
    // and, for rmse_shaded, its shaded RGB.
    struct Pixels {
        std::vector<float> ao, shaded;
    };
    // What a view's renders are scored against, taken from its first render.
    struct ViewTruth {
        std::vector<std::size_t> covered;
        std::vector<float> ao, shaded;
    };
    const Pixels& pixels(const Params& searched, int view, const Calibration& calibration);
    double view_mse(const Params& searched, int view, const Calibration& calibration);

    const SsaoMethod& method_;
    Params fixed_;
    const std::vector<TuneView>& views_;
    ObjectiveSettings settings_;
    std::vector<ViewTruth> truth_;
    std::map<std::string, Pixels> cache_; // by parameters, calibration and view
    int renders_ = 0;
};

} // namespace ssao::tune
