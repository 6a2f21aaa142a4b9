// Leave-one-scene-out tuning of one method (`ssaobench tune`): with S
// training scenes, S folds, each searched on the other S - 1 scenes and
// scored on the one left out; one fit on all S (for scenes outside the
// study, such as the built-ins), scored on each test scene, which no search
// sees; and, as the optimistic bound, one fit on each scene alone.
// Each fit is a BOBYQA search (search.h) of the objective (objective.h) over
// the method's tunable parameters, with the calibration fitted in closed
// form at every point.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/tune/objective.h"
#include "bench/tune/search.h"

namespace ssao::tune {

// --params METHOD.KEY=LO:HI, by method and key.
using BoundOverrides = std::map<std::string, std::map<std::string, std::pair<double, double>>>;

// Parses one --params item (InputError naming it when it is not
// METHOD.KEY=LO:HI with LO < HI).
void parse_bound_override(const std::string& item, BoundOverrides& into);

struct TuneOptions {
    ObjectiveSettings objective;
    SearchOptions search;
    BoundOverrides bounds;
    std::map<std::string, Params> fixed;                         // --param, by method
    std::map<std::string, std::map<std::string, double>> starts; // by method and key (tests)
    bool self_fits = true;
    // Scenes held out of every search: the fit on all is scored on them.
    std::vector<std::string> test_scenes;
    // Points of a scan of each searched parameter through the fit on all
    // scenes (the others at its values): the objective's landscape, and a
    // check that the search found its minimum. 0: none.
    int scan_points = 0;
};

// The method's search box: tunable_params with the overrides and starts
// (its --param value, else its default); InputError naming a parameter the
// method does not have, one that is not a number, or bounds out of its range.
std::vector<Dimension> search_box(const SsaoMethod& method, const TuneOptions& options);

// One search and how it scores.
// Every figure but `objective_*` is of the AO, whatever the objective, so
// that fits under different objectives compare.
struct Fit {
    std::string held_out; // the scene it is to be scored on; "*" for the fit on all
    std::vector<std::string> trained_on;
    Params params; // the searched parameters and the calibration (ao_scale, ao_offset)
    int evaluations = 0;
    int renders = 0; // evaluations x training views: the search's cost on its own
    std::string stop;
    double objective_train = 0; // the objective's value, minimized
    double rmse_train = 0;
    // On the held-out scene (NaN for the fit on all): the objective and the
    // RMSE tuned, the RMSE at the defaults and at the defaults with the
    // calibration fitted on the training scenes, and the contrast kept
    // (MethodObjective::Measures::std_ratio) tuned and at the defaults.
    double objective_held_out = 0;
    double rmse_held_out = 0;
    double rmse_default = 0;
    double rmse_default_calibrated = 0;
    double std_ratio_held_out = 0;
    double std_ratio_default = 0;
};

// One parameter's scan: the objective on all scenes at evenly spaced values
// of its range (on its scale), the other parameters at the fit's values.
struct Scan {
    std::string name;
    std::vector<double> values, rmse;
};

struct MethodTuning {
    std::string method;
    ObjectiveSettings objective; // its objective, calibration and samples
    std::vector<Dimension> box;
    std::vector<Fit> folds; // one per held-out scene, then "*"
    std::vector<Fit> test;  // the fit on all ("*"), scored on each test scene
    std::vector<Fit> self;  // trained and scored on one scene
    std::vector<Scan> scans;
    int renders = 0; // renders made (the cache shares them between fits)
    double seconds = 0;
};

// Tunes one method on `views` (grouped into scenes by TuneView::scene; those
// of options.test_scenes only scored); `progress` gets one line per fit.
MethodTuning tune_method(const SsaoMethod& method, const std::vector<TuneView>& views,
                         const TuneOptions& options,
                         const std::function<void(const std::string&)>& progress = {});

nlohmann::json to_json(const MethodTuning& tuning);

// The key of a tuning in tuned.json's "variants": OBJECTIVE/CALIBRATION/N.
std::string variant_key(const ObjectiveSettings& objective);

} // namespace ssao::tune
