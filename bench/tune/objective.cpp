#include "bench/tune/objective.h"

#include <cmath>

#include "bench/tune/search.h"
#include "common/error.h"

namespace ssao::tune {

namespace {

std::string params_key(const Params& p) {
    std::string key;
    for (const auto& [k, v] : p) {
        key += k + "=" + v + ";";
    }
    return key;
}

// The covered pixels of channel `name` (a non-finite value scores as 0).
std::vector<float> gather(const std::vector<float>& values, const std::vector<std::size_t>& at) {
    std::vector<float> out(at.size());
    for (std::size_t i = 0; i < at.size(); ++i) {
        const float v = values[at[i]];
        out[i] = std::isfinite(v) ? v : 0.0f;
    }
    return out;
}

std::vector<float> gather_rgb(const ImageChannels& img, const std::string& name,
                              const std::vector<std::size_t>& at) {
    std::vector<float> out;
    out.reserve(3 * at.size());
    for (const char* axis : {".R", ".G", ".B"}) {
        const std::vector<float> plane = gather(img.channel(name + axis), at);
        out.insert(out.end(), plane.begin(), plane.end());
    }
    return out;
}

double mean_squared(const std::vector<float>& a, const std::vector<float>& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = static_cast<double>(a[i]) - b[i];
        sum += d * d;
    }
    return a.empty() ? 0.0 : sum / static_cast<double>(a.size());
}

} // namespace

const std::vector<std::string>& objective_names() {
    static const std::vector<std::string> names = {"rmse_ao", "rmse_ao_blurred", "rmse_shaded"};
    return names;
}

MethodObjective::MethodObjective(const SsaoMethod& method, Params fixed,
                                 const std::vector<TuneView>& views,
                                 const ObjectiveSettings& settings)
    : method_(method), fixed_(std::move(fixed)), views_(views), settings_(settings),
      truth_(views.size()) {
    bool known = false;
    for (const std::string& name : objective_names()) {
        known = known || name == settings.objective;
    }
    if (!known) {
        throw InputError("--objective " + settings.objective +
                         ": expected rmse_ao, rmse_ao_blurred or rmse_shaded");
    }
}

const MethodObjective::Pixels& MethodObjective::pixels(const Params& searched, int view,
                                                       const Calibration& calibration) {
    Params params = fixed_;
    params.insert_or_assign(kAoScaleParam, value_text(calibration.scale));
    params.insert_or_assign(kAoOffsetParam, value_text(calibration.offset));
    for (const auto& [k, v] : searched) {
        params.insert_or_assign(k, v);
    }
    const std::string key = params_key(params) + "|" + std::to_string(view);
    const auto hit = cache_.find(key);
    if (hit != cache_.end()) {
        return hit->second;
    }
    const TuneView& v = views_[static_cast<std::size_t>(view)];
    const bool shaded = settings_.objective == "rmse_shaded";
    RenderSettings s;
    s.width = settings_.width;
    s.height = settings_.height;
    s.method = method_.name;
    s.samples = settings_.samples;
    s.params = params;
    s.seed = settings_.seed;
    s.ssao_shading_normal = settings_.shading_normal;
    s.warmup_frames = 0;
    s.timed_frames = 1;
    s.ao_only = !shaded;
    s.blur = settings_.objective == "rmse_ao_blurred";
    const RenderOutput r =
        v.renderer->render(*v.view, s, shaded ? &v.reference->channel("AO") : nullptr);
    ++renders_;
    ViewTruth& truth = truth_[static_cast<std::size_t>(view)];
    if (truth.ao.empty()) {
        const std::vector<float>& mask = v.reference->channel("mask");
        for (std::size_t i = 0; i < mask.size(); ++i) {
            if (mask[i] > 0) {
                truth.covered.push_back(i);
            }
        }
        truth.ao = gather(v.reference->channel("AO"), truth.covered);
        if (shaded) {
            truth.shaded = gather_rgb(r.image, "shaded_reference", truth.covered);
        }
    }
    Pixels p;
    p.ao = gather(r.image.channel(s.blur ? "AO_blurred" : "AO"), truth.covered);
    if (shaded) {
        p.shaded = gather_rgb(r.image, "shaded", truth.covered);
    }
    return cache_.emplace(key, std::move(p)).first->second;
}

double MethodObjective::view_mse(const Params& searched, int view, const Calibration& calibration) {
    const ViewTruth& truth = truth_[static_cast<std::size_t>(view)];
    if (settings_.objective == "rmse_ao") { // the shader's calibration, on the CPU
        const Pixels& p = pixels(searched, view, {});
        double sum = 0;
        for (std::size_t i = 0; i < p.ao.size(); ++i) {
            const double d = static_cast<double>(calibration.apply(p.ao[i])) - truth.ao[i];
            sum += d * d;
        }
        return p.ao.empty() ? 0.0 : sum / static_cast<double>(p.ao.size());
    }
    const Pixels& p = pixels(searched, view, calibration);
    return settings_.objective == "rmse_shaded" ? mean_squared(p.shaded, truth.shaded)
                                                : mean_squared(p.ao, truth.ao);
}

MethodObjective::Score MethodObjective::fit(const Params& searched, const std::vector<int>& views) {
    Calibration c;
    if (settings_.calibrate) {
        CalibrationFit f;
        for (int v : views) {
            const Pixels& p = pixels(searched, v, {});
            f.add_view(p.ao, truth_[static_cast<std::size_t>(v)].ao);
        }
        c = f.solve();
        c.scale = round_significant(c.scale);
        c.offset = round_significant(c.offset);
    }
    return {score(searched, views, c), c};
}

double MethodObjective::score(const Params& searched, const std::vector<int>& views,
                              const Calibration& calibration) {
    double sum = 0;
    for (int v : views) {
        sum += view_mse(searched, v, calibration);
    }
    return views.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(views.size()));
}

} // namespace ssao::tune
