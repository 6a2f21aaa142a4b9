#include "bench/tune/objective.h"

#include <algorithm>
#include <cmath>

#include "bench/metrics/ssim.h"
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

// The luminance of an HDR RGB frame, Reinhard-tone-mapped into [0, 1) (as
// the metrics' SSIM reads an HDR image).
std::vector<float> tone_mapped_luma(const ImageChannels& img, const std::string& name) {
    const std::vector<float>& r = img.channel(name + ".R");
    const std::vector<float>& g = img.channel(name + ".G");
    const std::vector<float>& b = img.channel(name + ".B");
    std::vector<float> out(r.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const float l = 0.2126f * r[i] + 0.7152f * g[i] + 0.0722f * b[i];
        out[i] = std::isfinite(l) && l > 0 ? l / (1.0f + l) : 0.0f;
    }
    return out;
}

double variance(const std::vector<float>& x) {
    double sum = 0, sq = 0;
    for (float v : x) {
        sum += v;
        sq += static_cast<double>(v) * v;
    }
    const double n = static_cast<double>(x.size());
    return x.empty() ? 0.0 : std::max(0.0, sq / n - (sum / n) * (sum / n));
}

} // namespace

const std::vector<std::string>& objective_names() {
    static const std::vector<std::string> names = {"rmse_ao", "rmse_ao_blurred", "rmse_shaded",
                                                   "ssim_shaded"};
    return names;
}

MethodObjective::MethodObjective(const SsaoMethod& method, Params fixed,
                                 const std::vector<TuneView>& views,
                                 const ObjectiveSettings& settings)
    : method_(method), fixed_(std::move(fixed)), views_(views), settings_(settings),
      truth_(views.size()) {
    const auto known = [](const std::vector<std::string>& names, const std::string& name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    if (!known(objective_names(), settings.objective)) {
        throw InputError("--objective " + settings.objective +
                         ": expected rmse_ao, rmse_ao_blurred, rmse_shaded or ssim_shaded");
    }
    if (!known(calibration_names(), settings.calibration)) {
        throw InputError("--calibration " + settings.calibration +
                         ": expected affine, offset or none");
    }
}

bool MethodObjective::shaded() const {
    return settings_.objective == "rmse_shaded" || settings_.objective == "ssim_shaded";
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
    s.ao_only = !shaded();
    s.blur = settings_.objective == "rmse_ao_blurred";
    const RenderOutput r =
        v.renderer->render(*v.view, s, shaded() ? &v.reference->channel("AO") : nullptr);
    ++renders_;
    ViewTruth& truth = truth_[static_cast<std::size_t>(view)];
    if (truth.ao.empty()) {
        first_truth(*v.reference, r.image, truth);
    }
    Pixels p;
    p.ao = gather(r.image.channel("AO"), truth.covered);
    if (settings_.objective == "rmse_shaded") {
        p.scored = gather_rgb(r.image, "shaded", truth.covered);
    } else if (s.blur) {
        p.scored = gather(r.image.channel("AO_blurred"), truth.covered);
    }
    if (settings_.objective == "ssim_shaded") {
        p.luma = tone_mapped_luma(r.image, "shaded");
    }
    return cache_.emplace(key, std::move(p)).first->second;
}

void MethodObjective::first_truth(const ImageChannels& reference, const ImageChannels& render,
                                  ViewTruth& truth) const {
    const std::vector<float>& mask = reference.channel("mask");
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (mask[i] > 0) {
            truth.covered.push_back(i);
        }
    }
    truth.ao = gather(reference.channel("AO"), truth.covered);
    if (settings_.objective == "rmse_shaded") {
        truth.shaded = gather_rgb(render, "shaded_reference", truth.covered);
    }
    if (settings_.objective == "ssim_shaded") {
        truth.luma = tone_mapped_luma(render, "shaded_reference");
    }
}

std::vector<float> MethodObjective::calibrated_ao(const Params& searched, int view,
                                                  const Calibration& calibration) {
    if (settings_.objective != "rmse_ao") {
        return pixels(searched, view, calibration).ao; // calibrated by the shader
    }
    std::vector<float> out = pixels(searched, view, {}).ao;
    for (float& a : out) {
        a = calibration.apply(a); // the shader's calibration, on the CPU
    }
    return out;
}

double MethodObjective::view_loss(const Params& searched, int view,
                                  const Calibration& calibration) {
    const ViewTruth& truth = truth_[static_cast<std::size_t>(view)];
    if (settings_.objective == "rmse_ao") {
        return mean_squared(calibrated_ao(searched, view, calibration), truth.ao);
    }
    const Pixels& p = pixels(searched, view, calibration);
    if (settings_.objective != "ssim_shaded") { // rmse_shaded or rmse_ao_blurred
        return mean_squared(p.scored,
                            settings_.objective == "rmse_shaded" ? truth.shaded : truth.ao);
    }
    std::vector<float> map;
    metrics::ssim_mean(p.luma, truth.luma, settings_.width, settings_.height, &map);
    double sum = 0;
    for (std::size_t i : truth.covered) {
        sum += map[i];
    }
    return truth.covered.empty() ? 0.0 : 1.0 - sum / static_cast<double>(truth.covered.size());
}

MethodObjective::Score MethodObjective::fit(const Params& searched, const std::vector<int>& views) {
    Calibration c;
    if (settings_.calibration != "none") {
        CalibrationFit f;
        for (int v : views) {
            const Pixels& p = pixels(searched, v, {});
            f.add_view(p.ao, truth_[static_cast<std::size_t>(v)].ao);
        }
        c = settings_.calibration == "offset" ? f.solve_offset() : f.solve();
        c.scale = round_significant(c.scale);
        c.offset = round_significant(c.offset);
    }
    return {score(searched, views, c), c};
}

double MethodObjective::score(const Params& searched, const std::vector<int>& views,
                              const Calibration& calibration) {
    double sum = 0;
    for (int v : views) {
        sum += view_loss(searched, v, calibration);
    }
    const double mean = views.empty() ? 0.0 : sum / static_cast<double>(views.size());
    return settings_.objective == "ssim_shaded" ? mean : std::sqrt(mean);
}

MethodObjective::Measures MethodObjective::measure(const Params& searched,
                                                   const std::vector<int>& views,
                                                   const Calibration& calibration) {
    Measures m;
    m.objective = score(searched, views, calibration);
    double mse = 0, var_out = 0, var_ref = 0;
    for (int v : views) {
        const std::vector<float> ao = calibrated_ao(searched, v, calibration);
        const std::vector<float>& truth = truth_[static_cast<std::size_t>(v)].ao;
        mse += mean_squared(ao, truth);
        var_out += variance(ao);
        var_ref += variance(truth);
    }
    m.rmse_ao = views.empty() ? 0.0 : std::sqrt(mse / static_cast<double>(views.size()));
    m.std_ratio = var_ref > 0 ? std::sqrt(var_out / var_ref) : 0.0;
    return m;
}

} // namespace ssao::tune
