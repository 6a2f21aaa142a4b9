#include "bench/sweep/tuned.h"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "renderers/ssao/registry.h"

namespace ssao {

namespace {

using Params = std::map<std::string, std::string>;

// The tune's --param items (METHOD.KEY=VALUE), by method.
std::map<std::string, Params> fixed_params(const nlohmann::json& settings) {
    std::map<std::string, Params> out;
    for (const auto& item : settings.value("params", nlohmann::json::array())) {
        const MethodParamFlag f = parse_method_param_flag(item.get<std::string>());
        out[f.method][f.key] = f.value;
    }
    return out;
}

// One tuning's folds (and its fit on all) as parameters, checked.
std::map<std::string, Params> fold_params(const SsaoMethod& m, const nlohmann::json& tuning,
                                          const Params& fixed) {
    std::map<std::string, Params> out;
    for (const auto& [scene, fit] : tuning.at("folds").items()) {
        Params p = fixed;
        for (const auto& [k, v] : fit.at("params").items()) {
            p[k] = v.get<std::string>();
        }
        resolve_params(m, std::max(m.min_samples, 1), p); // names and values checked
        out[scene] = p;
    }
    return out;
}

void read_methods(const nlohmann::json& j, TunedParams& out) {
    const auto fixed = fixed_params(j.at("settings"));
    const std::string prefix = out.variant + "/";
    for (const auto& [name, tuning] : j.at("methods").items()) {
        const SsaoMethod& m = find_ssao_method(name);
        const Params own = fixed.count(name) ? fixed.at(name) : Params{};
        for (const auto& [key, variant] : tuning.at("variants").items()) {
            if (key.rfind(prefix, 0) == 0) {
                out.methods[name][variant.at("samples").get<int>()] = fold_params(m, variant, own);
            }
        }
        if (!out.methods.count(name)) {
            throw InputError("method '" + name + "' has no fit of variant " + out.variant +
                             " (--tuned-variant OBJECTIVE/CALIBRATION)");
        }
    }
}

} // namespace

TunedParams read_tuned(const std::filesystem::path& file, const std::string& variant) {
    std::ifstream in(file);
    if (!in) {
        throw InputError("--tuned " + file.string() + ": cannot be read");
    }
    TunedParams out{file, variant, {}};
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.value("format", "") != "ssaobench tuned 2") {
            throw InputError("not a tuned.json of this version of ssaobench tune (its format "
                             "field is '" +
                             j.value("format", "") + "', expected 'ssaobench tuned 2')");
        }
        read_methods(j, out);
    } catch (const nlohmann::json::exception& e) {
        throw InputError("--tuned " + file.string() + ": " + e.what());
    } catch (const InputError& e) {
        throw InputError("--tuned " + file.string() + ": " + e.what());
    }
    return out;
}

int tuned_samples_for(const TunedParams& tuned, const std::string& method, int samples) {
    const auto m = tuned.methods.find(method);
    if (m == tuned.methods.end()) {
        return 0;
    }
    int best = 0;
    double distance = 0;
    for (const auto& [n, folds] : m->second) { // ascending: a tie keeps the smaller
        const double d = std::fabs(std::log(static_cast<double>(n) / samples));
        if (best == 0 || d < distance - 1e-12) {
            best = n;
            distance = d;
        }
    }
    return best;
}

const Params* tuned_params_for(const TunedParams& tuned, const std::string& method,
                               const std::string& scene, int samples) {
    const int n = tuned_samples_for(tuned, method, samples);
    if (n == 0) {
        return nullptr;
    }
    const auto& folds = tuned.methods.at(method).at(n);
    const auto fold = folds.find(scene);
    if (fold != folds.end()) {
        return &fold->second;
    }
    const auto all = folds.find("*");
    return all == folds.end() ? nullptr : &all->second;
}

} // namespace ssao
