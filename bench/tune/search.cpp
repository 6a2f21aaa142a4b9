#include "bench/tune/search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include <nlopt.h>

namespace ssao::tune {

namespace {

double to_unit(const Dimension& d, double x) {
    x = std::clamp(x, d.lowest, d.highest);
    return d.log_scale ? std::log(x / d.lowest) / std::log(d.highest / d.lowest)
                       : (x - d.lowest) / (d.highest - d.lowest);
}

double from_unit(const Dimension& d, double u) {
    u = std::clamp(u, 0.0, 1.0);
    const double x = d.log_scale ? d.lowest * std::pow(d.highest / d.lowest, u)
                                 : d.lowest + u * (d.highest - d.lowest);
    return std::clamp(round_significant(x), d.lowest, d.highest);
}

struct Call {
    const std::vector<Dimension>& box;
    const std::function<double(const std::vector<double>&)>& objective;
    nlopt_opt opt = nullptr;
    int evaluations = 0;
    std::exception_ptr failure; // an objective's exception, rethrown after NLopt returns
};

double call_objective(unsigned n, const double* unit, double*, void* data) {
    Call& call = *static_cast<Call*>(data);
    ++call.evaluations;
    try {
        return call.objective(to_values(call.box, std::vector<double>(unit, unit + n)));
    } catch (...) {
        call.failure = std::current_exception();
        nlopt_force_stop(call.opt);
        return HUGE_VAL;
    }
}

const char* stop_reason(nlopt_result r) {
    switch (r) {
    case NLOPT_FTOL_REACHED:
        return "the objective changed by less than its tolerance";
    case NLOPT_XTOL_REACHED:
        return "the parameters changed by less than their tolerance";
    case NLOPT_MAXEVAL_REACHED:
        return "the evaluation limit was reached";
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
        return "converged";
    default:
        return "stopped";
    }
}

} // namespace

double round_significant(double x, int digits) {
    if (x == 0 || !std::isfinite(x)) {
        return x;
    }
    const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(std::fabs(x))));
    return std::round(x * scale) / scale;
}

std::string value_text(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", x);
    return text;
}

std::vector<double> to_values(const std::vector<Dimension>& box, const std::vector<double>& unit) {
    std::vector<double> values(box.size());
    for (std::size_t i = 0; i < box.size(); ++i) {
        values[i] = from_unit(box[i], unit[i]);
    }
    return values;
}

SearchResult minimize(const std::vector<Dimension>& box,
                      const std::function<double(const std::vector<double>&)>& objective,
                      const SearchOptions& options) {
    const auto n = static_cast<unsigned>(box.size());
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, n);
    if (!opt) {
        throw std::runtime_error("NLopt could not create a BOBYQA search");
    }
    const std::vector<double> lower(n, 0.0), upper(n, 1.0), step(n, options.initial_step);
    std::vector<double> unit(n);
    for (unsigned i = 0; i < n; ++i) {
        unit[i] = to_unit(box[i], box[i].start);
    }
    Call call{box, objective, opt, 0, nullptr};
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_initial_step(opt, step.data());
    nlopt_set_xtol_abs1(opt, options.x_tolerance);
    nlopt_set_ftol_abs(opt, options.f_tolerance);
    nlopt_set_maxeval(opt, options.max_evaluations);
    nlopt_set_min_objective(opt, call_objective, &call);
    double best_value = 0;
    const nlopt_result r = nlopt_optimize(opt, unit.data(), &best_value);
    nlopt_destroy(opt);
    if (call.failure) {
        std::rethrow_exception(call.failure);
    }
    if (r < 0) {
        throw std::runtime_error("the BOBYQA search failed (NLopt code " + std::to_string(r) + ")");
    }
    return {to_values(box, unit), best_value, call.evaluations, stop_reason(r)};
}

} // namespace ssao::tune
