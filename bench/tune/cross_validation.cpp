#include "bench/tune/cross_validation.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace ssao::tune {

namespace {

double parse_bound(const std::string& text, const std::string& item) {
    double x = 0;
    const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (text.empty() || error != std::errc() || stop != text.data() + text.size() ||
        !std::isfinite(x)) {
        throw InputError("--params " + item + ": expected METHOD.KEY=LO:HI with finite numbers");
    }
    return x;
}

// The parameter an override names, checked (InputError naming it).
const MethodParam& overridden_param(const SsaoMethod& method, const std::string& key,
                                    std::pair<double, double> range) {
    const std::string item = "--params " + method.name + "." + key;
    const MethodParam* p = find_param(method, key);
    if (!p) {
        throw InputError(item + ": method '" + method.name + "' has no parameter '" + key +
                         "' (it has: " + parameter_names(method) + ")");
    }
    if (!p->choices.empty()) {
        throw InputError(item + ": a choice, not a number; tune searches numbers only");
    }
    if (key == kAoScaleParam || key == kAoOffsetParam) {
        throw InputError(item + ": the calibration, fitted in closed form (see --calibration)");
    }
    if (range.first < p->lowest || range.second > p->highest) {
        throw InputError(item + ": bounds outside the parameter's range [" + value_text(p->lowest) +
                         ", " + value_text(p->highest) + "]");
    }
    return *p;
}

double start_value(const MethodParam& p, const Params& fixed) {
    const auto it = fixed.find(p.name);
    return std::strtod((it != fixed.end() ? it->second : p.default_value).c_str(), nullptr);
}

template <class Map> const typename Map::mapped_type* lookup(const Map& map, const std::string& k) {
    const auto it = map.find(k);
    return it == map.end() ? nullptr : &it->second;
}

} // namespace

void parse_bound_override(const std::string& item, BoundOverrides& into) {
    const MethodParamFlag f = parse_method_param_flag(item);
    const auto colon = f.value.find(':');
    if (colon == std::string::npos) {
        throw InputError("--params " + item + ": expected METHOD.KEY=LO:HI");
    }
    const double lo = parse_bound(f.value.substr(0, colon), item);
    const double hi = parse_bound(f.value.substr(colon + 1), item);
    if (!(lo < hi)) {
        throw InputError("--params " + item + ": expected LO < HI");
    }
    into[f.method][f.key] = {lo, hi};
}

std::vector<Dimension> search_box(const SsaoMethod& method, const TuneOptions& options) {
    static const std::map<std::string, std::pair<double, double>> none;
    static const Params no_params;
    const auto* overrides_found = lookup(options.bounds, method.name);
    const auto& overrides = overrides_found ? *overrides_found : none;
    const auto* fixed_found = lookup(options.fixed, method.name);
    const Params& fixed = fixed_found ? *fixed_found : no_params;
    std::vector<const MethodParam*> searched;
    for (const MethodParam* p : tunable_params(method)) {
        if (!fixed.count(p->name) || overrides.count(p->name)) { // --param alone fixes it
            searched.push_back(p);
        }
    }
    for (const auto& [key, range] : overrides) {
        const MethodParam& p = overridden_param(method, key, range);
        if (std::find(searched.begin(), searched.end(), &p) == searched.end()) {
            searched.push_back(&p);
        }
    }
    std::vector<Dimension> box;
    for (const MethodParam* p : searched) {
        const auto* range = lookup(overrides, p->name);
        Dimension d{p->name, range ? range->first : p->tune_lowest,
                    range ? range->second : p->tune_highest, p->tune_log, 0};
        d.log_scale = d.log_scale && d.lowest > 0;
        d.start = std::clamp(start_value(*p, fixed), d.lowest, d.highest);
        const auto* starts = lookup(options.starts, method.name);
        if (starts && starts->count(p->name)) {
            d.start = std::clamp(starts->at(p->name), d.lowest, d.highest);
        }
        box.push_back(d);
    }
    return box;
}

namespace {

Params to_params(const std::vector<Dimension>& box, const std::vector<double>& values) {
    Params p;
    for (std::size_t i = 0; i < box.size(); ++i) {
        p[box[i].name] = value_text(values[i]);
    }
    return p;
}

// What the fits of one method share.
struct FitContext {
    MethodObjective& objective;
    const std::vector<Dimension>& box;
    const TuneOptions& options;
    Params defaults; // the box's starts
};

// Scores the defaults and `best` (with `calibration`) on `test`.
void score_on(FitContext& c, Fit& fit, const Params& best, const Calibration& calibration,
              const std::vector<int>& train, const std::vector<int>& test) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (test.empty()) {
        fit.objective_held_out = fit.rmse_held_out = fit.rmse_default =
            fit.rmse_default_calibrated = fit.std_ratio_held_out = fit.std_ratio_default = nan;
        return;
    }
    const MethodObjective::Measures tuned = c.objective.measure(best, test, calibration);
    const MethodObjective::Measures defaults = c.objective.measure(c.defaults, test, {});
    fit.objective_held_out = tuned.objective;
    fit.rmse_held_out = tuned.rmse_ao;
    fit.std_ratio_held_out = tuned.std_ratio;
    fit.rmse_default = defaults.rmse_ao;
    fit.std_ratio_default = defaults.std_ratio;
    fit.rmse_default_calibrated =
        c.objective.measure(c.defaults, test, c.objective.fit(c.defaults, train).calibration)
            .rmse_ao;
}

Fit run_fit(FitContext& c, Fit fit, const std::vector<int>& train, const std::vector<int>& test) {
    const SearchResult r = minimize(
        c.box,
        [&](const std::vector<double>& values) {
            return c.objective.fit(to_params(c.box, values), train).value;
        },
        c.options.search);
    const Params best = to_params(c.box, r.best);
    const MethodObjective::Score score = c.objective.fit(best, train);
    fit.params = best;
    if (c.options.objective.calibration != "none") {
        fit.params[kAoScaleParam] = value_text(score.calibration.scale);
        fit.params[kAoOffsetParam] = value_text(score.calibration.offset);
    }
    fit.evaluations = r.evaluations;
    fit.renders = r.evaluations * static_cast<int>(train.size());
    fit.stop = r.stop;
    fit.objective_train = score.value;
    fit.rmse_train = c.objective.measure(best, train, score.calibration).rmse_ao;
    score_on(c, fit, best, score.calibration, train, test);
    return fit;
}

Fit new_fit(const std::string& held_out, std::vector<std::string> trained_on) {
    Fit f;
    f.held_out = held_out;
    f.trained_on = std::move(trained_on);
    return f;
}

std::string describe(const std::string& method, const Fit& f) {
    std::string params;
    for (const auto& [k, v] : f.params) {
        params += " " + k + "=" + v;
    }
    const bool self = f.trained_on == std::vector<std::string>{f.held_out};
    return method +
           (f.held_out == "*" ? " on all scenes"
            : self            ? " on " + f.held_out + " alone"
                              : " for " + f.held_out) +
           ": " + std::to_string(f.evaluations) + " evaluations, RMSE " + value_text(f.rmse_train) +
           " trained" +
           (std::isnan(f.rmse_held_out) ? "" : ", " + value_text(f.rmse_held_out) + " scored") +
           ";" + params;
}

// A fit's parameters without the calibration, and the calibration.
std::pair<Params, Calibration> split_calibration(const Params& params) {
    Params p = params;
    Calibration c;
    if (p.count(kAoScaleParam)) {
        c.scale = std::stod(p.at(kAoScaleParam));
        c.offset = std::stod(p.at(kAoOffsetParam));
    }
    p.erase(kAoScaleParam);
    p.erase(kAoOffsetParam);
    return {p, c};
}

// The scans of the fit on all scenes (`options.scan_points` points each).
std::vector<Scan> scan_fit(FitContext& c, const Fit& fit, const std::vector<int>& all) {
    std::vector<Scan> scans;
    const int n = c.options.scan_points;
    for (std::size_t d = 0; n > 1 && d < c.box.size(); ++d) {
        Scan scan{c.box[d].name, {}, {}};
        Params p = fit.params;
        p.erase(kAoScaleParam);
        p.erase(kAoOffsetParam);
        for (int i = 0; i < n; ++i) {
            std::vector<double> unit(c.box.size(), 0.0);
            unit[d] = i / static_cast<double>(n - 1);
            const double x = to_values(c.box, unit)[d];
            p[c.box[d].name] = value_text(x);
            scan.values.push_back(x);
            scan.rmse.push_back(c.objective.fit(p, all).value);
        }
        scans.push_back(std::move(scan));
    }
    return scans;
}

} // namespace

MethodTuning tune_method(const SsaoMethod& method, const std::vector<TuneView>& views,
                         const TuneOptions& options,
                         const std::function<void(const std::string&)>& progress) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> scenes, test_scenes;
    std::map<std::string, std::vector<int>> views_of;
    for (std::size_t i = 0; i < views.size(); ++i) {
        const std::string& scene = views[i].scene;
        const bool test = std::find(options.test_scenes.begin(), options.test_scenes.end(),
                                    scene) != options.test_scenes.end();
        std::vector<std::string>& list = test ? test_scenes : scenes;
        if (!views_of.count(scene)) {
            list.push_back(scene);
        }
        views_of[scene].push_back(static_cast<int>(i));
    }
    const auto* fixed = lookup(options.fixed, method.name);
    MethodObjective objective(method, fixed ? *fixed : Params{}, views, options.objective);
    MethodTuning out{
        method.name, options.objective, search_box(method, options), {}, {}, {}, {}, 0, 0};
    std::vector<double> starts;
    for (const Dimension& d : out.box) {
        starts.push_back(round_significant(d.start));
    }
    FitContext c{objective, out.box, options, to_params(out.box, starts)};
    auto report = [&](const Fit& f) {
        if (progress) {
            progress(describe(method.name, f));
        }
    };
    for (std::size_t s = 0; scenes.size() > 1 && s < scenes.size(); ++s) {
        std::vector<int> train;
        std::vector<std::string> names;
        for (const std::string& other : scenes) {
            if (other != scenes[s]) {
                train.insert(train.end(), views_of[other].begin(), views_of[other].end());
                names.push_back(other);
            }
        }
        out.folds.push_back(run_fit(c, new_fit(scenes[s], names), train, views_of[scenes[s]]));
        report(out.folds.back());
    }
    std::vector<int> all;
    for (const std::string& scene : scenes) {
        all.insert(all.end(), views_of[scene].begin(), views_of[scene].end());
    }
    out.folds.push_back(run_fit(c, new_fit("*", scenes), all, {}));
    report(out.folds.back());
    const auto [best, calibration] = split_calibration(out.folds.back().params);
    for (const std::string& scene : test_scenes) {
        Fit f = out.folds.back();
        f.held_out = scene;
        score_on(c, f, best, calibration, all, views_of[scene]);
        out.test.push_back(f);
        report(f);
    }
    for (std::size_t s = 0; options.self_fits && s < scenes.size(); ++s) {
        const std::vector<int>& own = views_of[scenes[s]];
        out.self.push_back(run_fit(c, new_fit(scenes[s], {scenes[s]}), own, own));
        report(out.self.back());
    }
    out.renders = objective.renders();
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.scans = scan_fit(c, out.folds.back(), all); // not in the renders or seconds
    return out;
}

namespace {

nlohmann::json number_or_null(double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json fits_json(const std::vector<Fit>& fits) {
    nlohmann::json out = nlohmann::json::object();
    for (const Fit& f : fits) {
        out[f.held_out] = {{"trained_on", f.trained_on},
                           {"params", f.params},
                           {"evaluations", f.evaluations},
                           {"renders", f.renders},
                           {"stop", f.stop},
                           {"objective_train", number_or_null(f.objective_train)},
                           {"rmse_train", number_or_null(f.rmse_train)},
                           {"objective_held_out", number_or_null(f.objective_held_out)},
                           {"rmse_held_out", number_or_null(f.rmse_held_out)},
                           {"rmse_default", number_or_null(f.rmse_default)},
                           {"rmse_default_calibrated", number_or_null(f.rmse_default_calibrated)},
                           {"std_ratio_held_out", number_or_null(f.std_ratio_held_out)},
                           {"std_ratio_default", number_or_null(f.std_ratio_default)}};
    }
    return out;
}

} // namespace

nlohmann::json to_json(const MethodTuning& t) {
    nlohmann::json box = nlohmann::json::array();
    for (const Dimension& d : t.box) {
        box.push_back({{"name", d.name},
                       {"lowest", d.lowest},
                       {"highest", d.highest},
                       {"log_scale", d.log_scale},
                       {"start", d.start}});
    }
    nlohmann::json scans = nlohmann::json::object();
    for (const Scan& scan : t.scans) {
        scans[scan.name] = {{"values", scan.values}, {"rmse", scan.rmse}};
    }
    return {{"objective", t.objective.objective},
            {"calibration", t.objective.calibration},
            {"samples", t.objective.samples},
            {"searched", box},
            {"folds", fits_json(t.folds)},
            {"test", fits_json(t.test)},
            {"scans", scans},
            {"self", fits_json(t.self)},
            {"renders", t.renders},
            {"seconds", t.seconds}};
}

std::string variant_key(const ObjectiveSettings& o) {
    return o.objective + "/" + o.calibration + "/" + std::to_string(o.samples);
}

} // namespace ssao::tune
