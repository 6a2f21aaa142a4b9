// A metric and an oracle added from outside the build, one unit and one
// registration each, reach every consumer with no other edit: `compare`'s
// scoring, JSON and table, sweep.csv's columns, the sweep's oracle rows, the
// error budget's chain and the catalogue it writes for the plots.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "bench/analysis/analyze.h"
#include "bench/folder/csv.h"
#include "bench/folder/layout.h"
#include "bench/metrics/compare.h"
#include "bench/metrics/metric_unit.h"
#include "bench/sweep/run.h"
#include "reference/oracles/oracle.h"
#include "tests/temp_dir.h"

namespace ssao {
namespace {

// A metric: the mean absolute difference, kept in CompareResult::other.
double mean_abs(const metrics::Pair& p) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t c = 0; c < p.reference.c.size(); ++c) {
        for (std::size_t i = 0; i < p.reference.c[c].size(); ++i) {
            if (p.is_covered(i)) {
                sum += std::abs(double(p.reference.c[c][i]) - p.test.c[c][i]);
                ++n;
            }
        }
    }
    return n ? sum / double(n) : 0.0;
}

const metrics::MetricUnit kDummyMetric{
    .name = "dummy",
    .profile_stage = "score: dummy",
    .score = [](const metrics::Pair& p, const metrics::CompareOptions&,
                metrics::CompareResult& r) { r.other["dummy"] = mean_abs(p); },
    .json_key = "dummy",
    .json =
        [](const metrics::LoadedPair&, const metrics::CompareResult& r,
           const metrics::CompareOptions&) {
            return r.other.count("dummy")
                       ? nlohmann::json(std::any_cast<double>(r.other.at("dummy")))
                       : nlohmann::json();
        },
    .table =
        [](const metrics::LoadedPair&, const metrics::CompareResult& r,
           const metrics::CompareOptions&, const metrics::TableRow& row) {
            if (r.other.count("dummy")) {
                row("dummy mean |error|",
                    std::to_string(std::any_cast<double>(r.other.at("dummy"))));
            }
        },
    .maps = nullptr,
    .sweep_columns = {"dummy_ao"},
    .sweep_values =
        [](const metrics::CompareResult& r) {
            return std::vector<std::optional<double>>{
                r.other.count("dummy") ? std::optional(std::any_cast<double>(r.other.at("dummy")))
                                       : std::nullopt};
        }};

// An oracle: the whole scene traced as the reference traces it, so that its
// image is the reference's bit for bit. Its budget step is taken from
// onscreen, and it models nothing of the depth buffer.
class WholeSceneView : public OracleView {
  public:
    explicit WholeSceneView(const EmbreeScene& scene) : scene_(scene) {}
    int variants() const override { return 1; }
    std::unique_ptr<RayBlocker> blocker() const override {
        return std::make_unique<EmbreeBlocker>(scene_);
    }

  private:
    const EmbreeScene& scene_;
};

const bool kRegistered = [] {
    metrics::register_metric_unit(kDummyMetric);
    const OracleInfo& info =
        register_oracle_info({"whole-scene",
                              "every triangle of the scene (the reference itself)",
                              "nothing",
                              false,
                              {"onscreen"},
                              false});
    register_oracle({info, [](const OracleInput& in) -> std::unique_ptr<OracleView> {
                         return std::make_unique<WholeSceneView>(in.scene);
                     }});
    return true;
}();

TEST(Registries, ARegisteredMetricIsSelectedByNameAndScored) {
    ASSERT_TRUE(kRegistered);
    EXPECT_EQ(metrics::all_metric_list(), "rmse,ssim,flip,vdp,dummy");
    EXPECT_EQ(metrics::parse_metric_list("dummy"), std::set<std::string>{"dummy"});
    EXPECT_EQ(metrics::canonical_metric_list("dummy,rmse"), "rmse,dummy");
    EXPECT_THROW(metrics::register_metric_unit(kDummyMetric), std::logic_error);

    ImageChannels ref(4, 1);
    ref.channels["AO"] = {1, 1, 0.5f, 0.5f};
    ImageChannels test(4, 1);
    test.channels["AO"] = {1, 0.5f, 0.5f, 0.25f};
    metrics::CompareOptions o;
    o.metrics = {"rmse", "dummy"};
    const metrics::LoadedPair p = metrics::pair_from_images(ref, test, o, "ref", "test");
    const metrics::CompareResult r = metrics::score(p.pair, o);
    ASSERT_TRUE(r.other.count("dummy"));
    EXPECT_DOUBLE_EQ(std::any_cast<double>(r.other.at("dummy")), 0.75 / 4);
    EXPECT_FALSE(r.ssim.has_value()); // not selected
    EXPECT_DOUBLE_EQ(metrics::to_json(p, r, o).at("dummy").get<double>(), 0.75 / 4);
    EXPECT_NE(metrics::to_table(p, r, o).find("dummy mean |error|"), std::string::npos);
    const auto& columns = sweep_columns();
    EXPECT_NE(std::find(columns.begin(), columns.end(), "dummy_ao"), columns.end());
}

TEST(Registries, ARegisteredOracleIsFoundByItsRowsName) {
    ASSERT_TRUE(kRegistered);
    EXPECT_EQ(find_oracle("whole-scene").info.name, "whole-scene");
    EXPECT_EQ(oracle_of_row_method("oracle-whole-scene")->name, "whole-scene");
    EXPECT_EQ(oracle_of_row_method("oracle-thick-0.25")->name, "thick");
    EXPECT_EQ(oracle_of_row_method("oracle-thick"), &find_oracle_info("thick"));
    EXPECT_EQ(oracle_of_row_method("hbao"), nullptr);
    EXPECT_THROW(register_oracle_info({"onscreen", "", "", false, {}, false}), std::logic_error);
}

std::map<std::string, std::string> row_of(const CsvTable& t, const std::vector<std::string>& row) {
    std::map<std::string, std::string> out;
    for (std::size_t c = 0; c < t.header.size(); ++c) {
        out[t.header[c]] = row[c];
    }
    return out;
}

// A sweep with both: its rows carry the metric's column and the oracle's
// rows, the oracle equals the reference, and the error budget places it
// after heightfield (the catalogue's order), stepped from onscreen.
TEST(Registries, ASweepAndItsErrorBudgetTakeUpBoth) {
    ASSERT_TRUE(kRegistered);
    test::TempDir dir;
    SweepOptions o;
    o.scenes = {"corner"};
    o.methods = {"hbao"};
    o.samples = {16};
    o.width = 32;
    o.height = 32;
    o.ref_rays = 16;
    o.limit_samples = 64;
    o.frames = 1;
    o.warmup_frames = 0;
    o.oracles = {"onscreen", "heightfield", "whole-scene"};
    o.thicknesses = {};
    o.keep_maps = "none";
    o.cache_dir = (dir / "cache").string();
    o.out = (dir / "sweep").string();
    run_sweep(o);
    const CsvTable sweep = read_csv(dir / "sweep" / "sweep.csv");
    ASSERT_EQ(sweep.rows.size(), 4u); // hbao and three oracle rows
    for (const auto& row : sweep.rows) {
        const auto r = row_of(sweep, row);
        if (r.at("method") == "hbao") {
            EXPECT_GT(std::stod(r.at("dummy_ao")), 0.0);
        }
        if (r.at("method") == "oracle-whole-scene") {
            EXPECT_EQ(std::stod(r.at("rmse_ao")), 0.0); // the reference's own rays
        }
    }
    analyze_sweep(dir / "sweep");
    const CsvTable budget = read_csv(dir / "sweep" / "analysis" / "error_budget.csv");
    std::vector<std::string> stages;
    for (const auto& row : budget.rows) {
        stages.push_back(budget.at(row, "stage"));
        if (stages.back() == "whole-scene") {
            EXPECT_EQ(budget.at(row, "step_from"), "onscreen");
            EXPECT_EQ(std::stod(budget.at(row, "stage_rmse")), 0.0);
        }
    }
    EXPECT_EQ(stages, (std::vector<std::string>{"onscreen", "heightfield", "whole-scene", "limit",
                                                "raw", "blurred"}));
    const CsvTable catalogue = read_csv(dir / "sweep" / "analysis" / "oracles.csv");
    ASSERT_EQ(catalogue.rows.size(), oracle_catalogue().size()); // the built-ins, then ours
    EXPECT_EQ(catalogue.at(catalogue.rows.back(), "oracle"), "whole-scene");
    EXPECT_EQ(catalogue.at(catalogue.rows.back(), "depth_model"), "0");
}

} // namespace
} // namespace ssao
