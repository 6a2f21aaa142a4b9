#include "renderers/ssao/registry.h"

#include <deque>
#include <map>
#include <stdexcept>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "common/error.h"
#include "renderers/ssao/method_file.h"

namespace ssao {

const std::map<std::string, std::string>& embedded_shaders(); // generated

namespace {

SampleLayout taps(int n, const MethodParams&) {
    return {n, 1, n};
}

// Two halves of N (pairs, or two techniques of N/2 each).
SampleLayout halves(int n, const MethodParams&) {
    return {n / 2, 2, 2 * (n / 2)};
}

// HBAO: N_d = 2^ceil(log2 sqrt N) directions x N_s = N / N_d steps.
SampleLayout hbao_layout(int n, const MethodParams&) {
    const int directions = 1 << static_cast<int>(std::ceil(std::log2(std::sqrt(n)) - 1e-9));
    const int steps = std::max(1, n / directions);
    return {directions, steps, directions * steps};
}

// GTAO: K = 2^floor(log2 sqrt(N/2)) steps per side, S = N / (2K) slices.
SampleLayout gtao_layout(int n, const MethodParams&) {
    const int steps = 1 << static_cast<int>(std::floor(std::log2(std::sqrt(n / 2.0)) + 1e-9));
    const int slices = std::max(1, n / (2 * steps));
    return {slices, steps, 2 * slices * steps};
}

// The marched methods: K = min(steps, N) steps per direction (min(steps,
// N/2) for mis-march's two techniques), as many directions as N allows.
int march_steps(int n, const MethodParams& params, int techniques) {
    const std::string& text = params.at("steps");
    const int steps = std::atoi(text.c_str());
    if (steps < 1 || text.find_first_not_of("0123456789") != std::string::npos) {
        throw InputError("--param steps=" + text + ": expected a whole number of steps >= 1");
    }
    return std::max(1, std::min(steps, n / techniques));
}

SampleLayout hemi_march_layout(int n, const MethodParams& params) {
    const int steps = march_steps(n, params, 1);
    const int directions = std::max(1, n / steps);
    return {directions, steps, directions * steps, directions, directions * steps};
}

SampleLayout mis_march_layout(int n, const MethodParams& params) {
    const int steps = march_steps(n, params, 2);
    const int per_technique = std::max(1, n / (2 * steps));
    return {per_technique, steps, 2 * per_technique * steps, 2 * per_technique,
            2 * per_technique * steps};
}

// gtao's loops at N / 2, each step reading its depth texel and one extra
// layer's at the same texel: two fetches a step (a layered method pays for
// its layer in N).
SampleLayout gtao_two_reads_layout(int n, const MethodParams& params) {
    SampleLayout l = gtao_layout(std::max(2, n / 2), params);
    l.directions = l.fetches;
    l.fetches *= 2;
    return l;
}

// hemi-march's loops at N / 2, each step reading its depth texel and one
// extra layer's (its normal read counted apart, as hemi-march's).
SampleLayout hemi_march_two_reads_layout(int n, const MethodParams& params) {
    SampleLayout l = hemi_march_layout(std::max(1, n / 2), params);
    l.fetches *= 2;
    return l;
}

struct LayoutEntry {
    const char* name;
    LayoutFunction function;
};

const std::vector<LayoutEntry>& layout_menu() {
    static const std::vector<LayoutEntry> menu = {
        {"taps", taps},
        {"halves", halves},
        {"hbao", hbao_layout},
        {"gtao", gtao_layout},
        {"gtao-two-reads", gtao_two_reads_layout},
        {"hemi-march", hemi_march_layout},
        {"hemi-march-two-reads", hemi_march_two_reads_layout},
        {"mis-march", mis_march_layout}};
    return menu;
}

// A parameter with the range `ssaobench tune` searches.
MethodParam searched(MethodParam p, double lowest, double highest, bool log_scale) {
    p.tune_lowest = lowest;
    p.tune_highest = highest;
    p.tune_log = log_scale;
    return p;
}

// The built-in methods: every embedded file with a method header
// (renderers/ssao/*.glsl; method_file.h), in the order their headers give.
std::vector<SsaoMethod> make_registry() {
    std::vector<SsaoMethod> all;
    for (const auto& [file, text] : embedded_shaders()) {
        if (is_method_file(text)) {
            all.push_back(parse_method_file(text, "renderers/ssao/" + file, file));
        }
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const SsaoMethod& a, const SsaoMethod& b) { return a.order < b.order; });
    return all;
}

std::string format_number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
}

// InputError unless `value` is one of the choices, or a number in range.
void check_value(const MethodParam& param, const std::string& value) {
    const std::string flag = "--param " + param.name + "=" + value + ": expected ";
    if (!param.choices.empty()) {
        if (std::find(param.choices.begin(), param.choices.end(), value) == param.choices.end()) {
            std::string choices;
            for (const std::string& c : param.choices) {
                choices += (choices.empty() ? "" : ", ") + c;
            }
            throw InputError(flag + "one of " + choices);
        }
        return;
    }
    // std::from_chars: the whole text, whatever the C locale's decimal point;
    // the character check keeps out what it would also take (inf, nan).
    double number = 0;
    const char* first =
        value.data() + (value.size() > 1 && value[0] == '+' && value[1] != '-' ? 1 : 0);
    const char* last = value.data() + value.size();
    const auto [stop, error] = std::from_chars(first, last, number);
    if (value.empty() || error != std::errc() || stop != last || !std::isfinite(number) ||
        value.find_first_not_of("0123456789.eE+-") != std::string::npos) {
        throw InputError(flag + "a finite number");
    }
    if (number < param.lowest || number > param.highest) {
        throw InputError(flag + "a number in [" + format_number(param.lowest) + ", " +
                         format_number(param.highest) + "]");
    }
}

} // namespace

namespace {

std::deque<SsaoMethod>& registry() {
    static std::deque<SsaoMethod> methods = [] {
        const std::vector<SsaoMethod> built_in = make_registry();
        return std::deque<SsaoMethod>(built_in.begin(), built_in.end());
    }();
    return methods;
}

} // namespace

bool SsaoMethod::has_tag(const std::string& tag) const {
    return std::find(tags.begin(), tags.end(), tag) != tags.end();
}

LayoutFunction find_layout(const std::string& name) {
    for (const LayoutEntry& e : layout_menu()) {
        if (name == e.name) {
            return e.function;
        }
    }
    return nullptr;
}

const std::vector<std::string>& layout_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const LayoutEntry& e : layout_menu()) {
            out.emplace_back(e.name);
        }
        return out;
    }();
    return names;
}

const std::deque<SsaoMethod>& ssao_methods() {
    return registry();
}

const SsaoMethod& register_ssao_method(SsaoMethod method) {
    for (const SsaoMethod& m : registry()) {
        if (m.name == method.name) {
            throw std::logic_error("method '" + method.name + "' registered twice");
        }
    }
    registry().push_back(std::move(method));
    return registry().back();
}

const SsaoMethod& find_ssao_method(const std::string& name) {
    std::string valid;
    for (const SsaoMethod& m : ssao_methods()) {
        if (m.name == name) {
            return m;
        }
        valid += (valid.empty() ? "" : ", ") + m.name;
    }
    throw InputError("unknown method '" + name + "' (valid: " + valid + ")");
}

MethodParamFlag parse_method_param_flag(const std::string& flag) {
    const auto dot = flag.find('.');
    const auto eq = flag.find('=');
    if (dot == std::string::npos || eq == std::string::npos || eq < dot) {
        throw InputError("--param " + flag + ": expected METHOD.KEY=VALUE");
    }
    return {flag.substr(0, dot), flag.substr(dot + 1, eq - dot - 1), flag.substr(eq + 1)};
}

const std::vector<MethodParam>& common_params() {
    static const std::vector<MethodParam> params = {
        searched({kRadiusParam,
                  "1",
                  {},
                  "the method's AO radius in units of the scene's R (the reference keeps R)",
                  1e-3,
                  1e3},
                 0.25, 4.0, true),
        {kAoScaleParam,
         "1",
         {},
         "calibration a of ao' = clamp(a ao + b), applied to the clamped estimate (tune fits it "
         "in closed form)",
         -1e3,
         1e3},
        {kAoOffsetParam, "0", {}, "calibration b of ao' = clamp(a ao + b)", -1e3, 1e3}};
    return params;
}

std::string parameter_names(const SsaoMethod& method) {
    std::string names;
    for (const auto* list : {&method.params, &common_params()}) {
        for (const MethodParam& p : *list) {
            names += (names.empty() ? "" : ", ") + p.name;
        }
    }
    return names;
}

const MethodParam* find_param(const SsaoMethod& method, const std::string& name) {
    for (const auto* list : {&method.params, &common_params()}) {
        for (const MethodParam& p : *list) {
            if (p.name == name) {
                return &p;
            }
        }
    }
    return nullptr;
}

std::vector<const MethodParam*> tunable_params(const SsaoMethod& method) {
    std::vector<const MethodParam*> out = {find_param(method, kRadiusParam)};
    for (const MethodParam& p : method.params) {
        if (p.tunable()) {
            out.push_back(&p);
        }
    }
    return out;
}

double common_param_value(const std::map<std::string, std::string>& params,
                          const std::string& name) {
    const auto it = params.find(name);
    if (it != params.end()) {
        return std::strtod(it->second.c_str(), nullptr); // checked by resolve_params
    }
    for (const MethodParam& p : common_params()) {
        if (p.name == name) {
            return std::strtod(p.default_value.c_str(), nullptr);
        }
    }
    throw std::logic_error("no common parameter '" + name + "'");
}

std::map<std::string, std::string> resolve_params(const SsaoMethod& method, int samples,
                                                  const std::map<std::string, std::string>& given) {
    if (samples < method.min_samples || samples > kMaxSamples) {
        throw InputError("--samples " + std::to_string(samples) + ": method '" + method.name +
                         "' takes " + std::to_string(method.min_samples) + " to " +
                         std::to_string(kMaxSamples) + " depth fetches per pixel");
    }
    std::map<std::string, std::string> out;
    for (const MethodParam& p : method.params) {
        out[p.name] = p.default_value;
    }
    for (const auto& [key, value] : given) {
        const MethodParam* param = find_param(method, key);
        if (!param) {
            throw InputError("--param " + key + "=" + value + ": method '" + method.name +
                             "' has no parameter '" + key +
                             "' (it has: " + parameter_names(method) + ")");
        }
        check_value(*param, value);
        out[key] = value;
    }
    return out;
}

std::string estimated_channel(const SsaoMethod& method,
                              const std::map<std::string, std::string>& params) {
    const auto distance = params.find("s");
    if (distance != params.end() && distance->second != "endpoint") {
        return ""; // obscurance with linear falloff: no reference channel holds it
    }
    if (!method.reference_channel.empty()) {
        return method.reference_channel;
    }
    const auto weight = params.find("weight"); // vbao: cosine-weighted sectors estimate AO
    if (weight != params.end()) {
        return weight->second == "cos" ? "AO" : "";
    }
    const auto it = params.find("target");
    if (it != params.end()) {
        return it->second == "uniform" ? "AO_uniform" : "AO";
    }
    return "";
}

} // namespace ssao
