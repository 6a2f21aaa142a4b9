// Tests of `ssaobench tune`: the search against a dense scan of the same
// objective, determinism, bounds, the calibration's closed form, and the
// command's bad input.
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "bench/tune/cross_validation.h"
#include "common/error.h"
#include "reference/ao_reference.h"
#include "reference/embree_scene.h"
#include "renderers/gl/gl_context.h"
#include "scenes/scene_library.h"
#include "tests/gl_test_context.h"
#include "tests/run_ssaobench.h"

namespace ssao::tune {
namespace {

GLContext* context() {
    return test::gl_context();
}

constexpr int kSize = 64;

// A built-in scene's first view with its reference (kSize, 64 rays) and renderer.
struct StudyScene {
    explicit StudyScene(const std::string& name)
        : scene(load_scene(resolve_scene_card(name, "."))), renderer(*context(), scene) {
        ReferenceSettings s;
        s.width = s.height = kSize;
        s.rays = 64;
        s.ao_radius_world = scene.ao_radius_world;
        const EmbreeScene embree(scene, 0);
        ReferenceStats stats;
        reference = render_reference(embree, scene.views[0], s, stats);
    }
    TuneView view() { return {scene.name, &scene.views[0], &renderer, &reference}; }
    Scene scene;
    Renderer renderer;
    ImageChannels reference;
};

ObjectiveSettings small_objective() {
    ObjectiveSettings s;
    s.width = s.height = kSize;
    s.samples = 16;
    return s;
}

#define NEED_GL()                                                                                  \
    if (!context()) {                                                                              \
        GTEST_SKIP() << "no OpenGL 4.5 context (EGL or OSMesa) on this machine";                   \
    }

TEST(TuneCalibration, RecoversALineWithEachViewWeighingTheSame) {
    CalibrationFit fit;
    fit.add_view({0.0f, 0.5f, 1.0f}, {0.2f, 0.55f, 0.9f}); // y = 0.7 x + 0.2
    fit.add_view({0.25f, 0.75f}, {0.375f, 0.725f});
    const Calibration c = fit.solve();
    EXPECT_NEAR(c.scale, 0.7, 1e-6);
    EXPECT_NEAR(c.offset, 0.2, 1e-6);
    EXPECT_FLOAT_EQ(c.apply(2.0f), 1.0f); // clamped
    CalibrationFit flat;
    flat.add_view({0.5f, 0.5f}, {0.8f, 0.6f}); // no spread: a pure shift to the mean
    EXPECT_NEAR(flat.solve().scale, 1.0, 1e-12);
    EXPECT_NEAR(flat.solve().offset, 0.2, 1e-6);
}

// The contrast-keeping calibration: the slope stays 1 and the shift is the
// mean difference (each view weighing the same), where the affine fit of the
// same data flattens the image (slope 0.5).
TEST(TuneCalibration, OffsetKeepsTheSlopeAtOne) {
    CalibrationFit fit;
    fit.add_view({0.2f, 0.6f}, {0.5f, 0.7f}); // y = 0.5 x + 0.4
    fit.add_view({0.4f}, {0.6f});
    EXPECT_NEAR(fit.solve().scale, 0.5, 1e-6);
    const Calibration c = fit.solve_offset();
    EXPECT_DOUBLE_EQ(c.scale, 1.0);
    EXPECT_NEAR(c.offset, 0.5 * (0.2 + 0.2), 1e-6); // view means: 0.2 and 0.2
    EXPECT_DOUBLE_EQ(CalibrationFit().solve_offset().offset, 0.0);
}

TEST(TuneSearch, FindsABoxedQuadraticsMinimumAndClampsAtABound) {
    const std::vector<Dimension> box = {{"a", 0.1, 10, true, 1}, {"b", 0, 1, false, 0.5}};
    int calls = 0;
    const SearchResult r = minimize(box, [&](const std::vector<double>& x) {
        ++calls;
        return std::pow(std::log(x[0] / 2.5), 2) + std::pow(x[1] - 1.4, 2); // b's best is out
    });
    EXPECT_NEAR(r.best[0], 2.5, 2.5 * 0.05);
    EXPECT_DOUBLE_EQ(r.best[1], 1.0);
    EXPECT_EQ(r.evaluations, calls);
    const SearchResult again = minimize(box, [](const std::vector<double>& x) {
        return std::pow(std::log(x[0] / 2.5), 2) + std::pow(x[1] - 1.4, 2);
    });
    EXPECT_EQ(again.best, r.best);
    EXPECT_EQ(again.evaluations, r.evaluations);
}

// The check: one method's radius on corner, searched from 0.5 and
// from 2, reaches the minimum of a dense scan of the same objective (within
// what the objective changes over one step of the scan).
TEST(TuneSearch, ReachesTheDenseScansMinimumOfTheRadiusFromBothSides) {
    NEED_GL();
    StudyScene corner("corner");
    const std::vector<TuneView> views = {corner.view()};
    const SsaoMethod& method = find_ssao_method("hemi-cosine");
    MethodObjective objective(method, {}, views, small_objective());
    auto f = [&](double radius) {
        return objective.fit({{kRadiusParam, value_text(radius)}}, {0}).value;
    };
    const int steps = 48;
    const double lo = 0.25, hi = 4;
    std::vector<double> scan(steps + 1);
    int best = 0;
    for (int i = 0; i <= steps; ++i) {
        scan[i] = f(round_significant(lo * std::pow(hi / lo, i / double(steps))));
        best = scan[i] < scan[best] ? i : best;
    }
    double within = 0; // what the objective changes over one step at the scan's minimum
    for (int j : {best - 1, best + 1}) {
        if (j >= 0 && j <= steps) {
            within = std::max(within, std::fabs(scan[j] - scan[best]));
        }
    }
    for (double start : {0.5, 2.0}) {
        TuneOptions options;
        options.objective = small_objective();
        options.starts[method.name][kRadiusParam] = start;
        const std::vector<Dimension> box = search_box(method, options);
        ASSERT_EQ(box.size(), 1u);
        const SearchResult r = minimize(
            box, [&](const std::vector<double>& x) { return f(x[0]); }, options.search);
        EXPECT_LE(r.best_value, scan[best] + within)
            << "from " << start << ": radius " << r.best[0] << " (scan's best "
            << lo * std::pow(hi / lo, best / double(steps)) << ")";
        EXPECT_LT(r.evaluations, steps) << "from " << start;
    }
}

TEST(TuneCrossValidation, IsDeterministicAtAnyThreadCountAndStaysInsideTheBounds) {
    NEED_GL();
    std::vector<std::vector<Fit>> runs;
    for (int threads : {0, 1}) {
        std::unique_ptr<tbb::global_control> limit;
        if (threads > 0) {
            limit = std::make_unique<tbb::global_control>(
                tbb::global_control::max_allowed_parallelism, threads);
        }
        StudyScene corner("corner"), room("cornell-like");
        const std::vector<TuneView> views = {corner.view(), room.view()};
        TuneOptions options;
        options.objective = small_objective();
        options.search.max_evaluations = 12;
        const MethodTuning t = tune_method(find_ssao_method("gtao"), views, options);
        ASSERT_EQ(t.folds.size(), 3u); // two held out, then all
        ASSERT_EQ(t.self.size(), 2u);
        EXPECT_EQ(t.folds[0].held_out, "corner");
        EXPECT_EQ(t.folds[2].held_out, "*");
        for (const Fit& fit : t.folds) {
            for (const Dimension& d : t.box) {
                const double x = std::stod(fit.params.at(d.name));
                EXPECT_GE(x, d.lowest) << d.name;
                EXPECT_LE(x, d.highest) << d.name;
            }
            EXPECT_LE(fit.evaluations, 12);
        }
        runs.push_back(t.folds);
        runs.back().insert(runs.back().end(), t.self.begin(), t.self.end());
    }
    ASSERT_EQ(runs[0].size(), runs[1].size());
    for (std::size_t i = 0; i < runs[0].size(); ++i) {
        EXPECT_EQ(runs[0][i].params, runs[1][i].params) << runs[0][i].held_out;
        EXPECT_EQ(runs[0][i].rmse_train, runs[1][i].rmse_train);
    }
}

TEST(TuneCrossValidation, AMethodWithoutParametersGetsTheRadiusAndTheCalibration) {
    NEED_GL();
    const SsaoMethod& crytek = find_ssao_method("crytek");
    TuneOptions options;
    options.objective = small_objective();
    options.search.max_evaluations = 10;
    options.self_fits = false;
    const std::vector<Dimension> box = search_box(crytek, options);
    ASSERT_EQ(box.size(), 1u);
    EXPECT_EQ(box[0].name, kRadiusParam);
    StudyScene corner("corner");
    const MethodTuning t = tune_method(crytek, {corner.view()}, options);
    ASSERT_EQ(t.folds.size(), 1u);
    const Fit& fit = t.folds[0];
    EXPECT_EQ(fit.params.size(), 3u);
    EXPECT_TRUE(fit.params.count(kAoScaleParam) && fit.params.count(kAoOffsetParam));
    // crytek reads about 0.5 on open ground: the calibration must lift it.
    EXPECT_GT(std::stod(fit.params.at(kAoScaleParam)) + std::stod(fit.params.at(kAoOffsetParam)),
              1.2);
    EXPECT_LT(fit.rmse_train, fit.rmse_train == 0 ? 1 : 0.5);
}

// A test scene is never trained on: it has no fold, the fit on all names
// only the training scenes, and its figures are that fit's, scored there.
TEST(TuneCrossValidation, TestScenesAreScoredByTheFitOnAllAndNeverTrainedOn) {
    NEED_GL();
    StudyScene corner("corner"), room("cornell-like"), stairs("stairs");
    const std::vector<TuneView> views = {corner.view(), room.view(), stairs.view()};
    TuneOptions options;
    options.objective = small_objective();
    options.search.max_evaluations = 8;
    options.self_fits = false;
    options.test_scenes = {"stairs"};
    const MethodTuning t = tune_method(find_ssao_method("hbao"), views, options);
    ASSERT_EQ(t.folds.size(), 3u); // corner, cornell-like, then all
    for (const Fit& f : t.folds) {
        EXPECT_NE(f.held_out, "stairs");
        EXPECT_EQ(std::count(f.trained_on.begin(), f.trained_on.end(), "stairs"), 0);
    }
    ASSERT_EQ(t.test.size(), 1u);
    const Fit& test = t.test[0];
    EXPECT_EQ(test.held_out, "stairs");
    EXPECT_EQ(test.params, t.folds.back().params);
    // Its RMSE is the fit's on the stairs, measured again from scratch.
    MethodObjective again(find_ssao_method("hbao"), {}, views, options.objective);
    Params p = test.params;
    const Calibration c{std::stod(p.at(kAoScaleParam)), std::stod(p.at(kAoOffsetParam))};
    p.erase(kAoScaleParam);
    p.erase(kAoOffsetParam);
    EXPECT_NEAR(again.measure(p, {2}, c).rmse_ao, test.rmse_held_out, 1e-12);
    EXPECT_GT(test.std_ratio_held_out, 0.0);
}

// The contrast measure follows the calibration's slope where nothing clamps,
// and ssim_shaded scores a flattened image worse than the raw one.
TEST(TuneObjective, StdRatioFollowsTheSlopeAndSsimPunishesFlattening) {
    NEED_GL();
    StudyScene room("cornell-like");
    const std::vector<TuneView> views = {room.view()};
    MethodObjective rmse(find_ssao_method("hbao"), {}, views, small_objective());
    const double raw = rmse.measure({}, {0}, {}).std_ratio;
    EXPECT_GT(raw, 0.1);
    EXPECT_NEAR(rmse.measure({}, {0}, {0.5, 0.0}).std_ratio, 0.5 * raw, 1e-5);
    ObjectiveSettings s = small_objective();
    s.objective = "ssim_shaded";
    s.calibration = "offset";
    MethodObjective ssim(find_ssao_method("hbao"), {}, views, s);
    const double at_raw = ssim.score({}, {0}, {});
    const double flattened = ssim.score({}, {0}, {0.3, 0.6});
    EXPECT_GE(at_raw, 0.0);
    EXPECT_LT(at_raw, 1.0);
    EXPECT_GT(flattened, at_raw);
    EXPECT_DOUBLE_EQ(ssim.fit({}, {0}).calibration.scale, 1.0); // offset: slope 1
    s.objective = "rmse_psnr";
    EXPECT_THROW(MethodObjective(find_ssao_method("hbao"), {}, views, s), InputError);
}

TEST(TuneBounds, OverridesAreCheckedAndReplaceTheRegistrysRange) {
    TuneOptions options;
    parse_bound_override("gtao.radius_multiplier=0.5:3", options.bounds);
    const std::vector<Dimension> box = search_box(find_ssao_method("gtao"), options);
    ASSERT_EQ(box.size(), 4u); // radius, falloff, thin_occluder, then the override
    EXPECT_EQ(box[3].name, "radius_multiplier");
    EXPECT_DOUBLE_EQ(box[3].lowest, 0.5);
    EXPECT_DOUBLE_EQ(box[3].start, 1.457);
    options.fixed["gtao"]["falloff"] = "0.3"; // --param alone fixes it
    EXPECT_EQ(search_box(find_ssao_method("gtao"), options).size(), 3u);
    BoundOverrides bad;
    EXPECT_THROW(parse_bound_override("gtao.falloff=0.5:0.5", bad), InputError);
    EXPECT_THROW(parse_bound_override("gtao.falloff=0.5", bad), InputError);
    EXPECT_THROW(parse_bound_override("gtao.falloff=a:1", bad), InputError);
    for (const char* item :
         {"gtao.sigma=0.1:1", "gtao.falloff=0:2", "hemi-uniform.target=0:1", "gtao.ao_scale=0:2"}) {
        TuneOptions o;
        parse_bound_override(item, o.bounds);
        const std::string method = o.bounds.begin()->first;
        EXPECT_THROW(search_box(find_ssao_method(method), o), InputError) << item;
    }
}

TEST(TuneCommand, BadBoundsExitTwoNamingThem) {
    const struct {
        const char* params;
        const char* named;
    } cases[] = {{"hbao.radius=2:1", "LO < HI"},
                 {"hbao.sigma=0.5:2", "no parameter 'sigma'"},
                 {"hbao.radius=0:2", "outside the parameter's range"},
                 {"nosuch.radius=1:2", "unknown method 'nosuch'"}};
    for (const auto& [flags, named] : std::vector<std::pair<std::string, std::string>>{
             {"--objective rmse_psnr", "--objective rmse_psnr"},
             {"--calibration gamma", "--calibration gamma"},
             {"--samples 16,0", "--samples 0"},
             {"--test-scenes corner", "--test-scenes corner"}}) {
        const auto r = test::ssaobench("tune --methods hbao --scenes corner " + flags +
                                       " --out /nonexistent/t");
        EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.output;
        EXPECT_NE(r.output.find(named), std::string::npos) << r.output;
    }
    for (const auto& c : cases) {
        const auto r =
            test::ssaobench(std::string("tune --methods hbao --scenes corner --params ") +
                            c.params + " --out /nonexistent/tune");
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find(c.named), std::string::npos) << r.output;
    }
}

} // namespace
} // namespace ssao::tune
