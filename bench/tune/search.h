// The bounded derivative-free search of `ssaobench tune`: NLopt's BOBYQA
// (Powell 2009, bound-constrained quadratic models) over a box of
// parameters, each mapped onto [0, 1] (a scale on a log scale), so that one
// step and one tolerance mean the same share of every parameter's range.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace ssao::tune {

struct Dimension {
    std::string name;
    double lowest = 0;
    double highest = 1;
    bool log_scale = false;
    double start = 0.5; // inside [lowest, highest]
};

struct SearchOptions {
    double initial_step = 0.15; // of the unit box
    double x_tolerance = 0.01;  // of the unit box: about a 1% change in a parameter
    double f_tolerance = 0;     // > 0: also stop when a step changes the RMSE by less
    int max_evaluations = 80;
};

struct SearchResult {
    std::vector<double> best;
    double best_value = 0;
    int evaluations = 0;
    std::string stop; // why NLopt stopped, in words
};

// x rounded to `digits` significant digits: every value tune reports, so
// that what it wrote reproduces what it scored.
double round_significant(double x, int digits = 4);
// A value as tune writes it (four significant digits, "%.4g").
std::string value_text(double x);

// The point of the unit box as parameter values, each rounded to four
// significant digits (the values a search evaluates and reports).
std::vector<double> to_values(const std::vector<Dimension>& box, const std::vector<double>& unit);

// Minimizes `objective` (parameter values -> value) from each dimension's
// start. Deterministic: the same objective gives the same evaluations.
SearchResult minimize(const std::vector<Dimension>& box,
                      const std::function<double(const std::vector<double>&)>& objective,
                      const SearchOptions& options = {});

} // namespace ssao::tune
