// The sweep driver: resuming loses nothing and changes nothing; `check`
// catches a planted regression, passes an identical run, and the committed
// quick baseline still holds.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <map>
#include <sstream>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/image.h"
#include "reference/reference_cache.h"
#include "scenes/scene_library.h"
#include "tests/run_ssaobench.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

using Result = test::CommandResult;
using test::ssaobench;
using test::TempDir;

// The quick sweep whose figures are committed in results/baselines/quick.csv.
std::string quick_sweep(const std::filesystem::path& out, const std::filesystem::path& cache) {
    return "sweep --scenes sphere-on-plane,cornell-like --methods all --samples 8,16 --width 32 "
           "--height 32 --ref-rays 64 --frames 1 --cache " +
           cache.string() + " --out " + out.string();
}

std::vector<std::string> lines(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) {
        out.push_back(line);
    }
    return out;
}

// The lines of a sweep's CSV but its oracle rows'.
std::vector<std::string> lines_without_oracles(const std::filesystem::path& path) {
    std::vector<std::string> out;
    for (const std::string& line : lines(path)) {
        if (line.find(",oracle-") == std::string::npos) {
            out.push_back(line);
        }
    }
    return out;
}

// The fields of a CSV line (quoted fields may hold commas).
std::vector<std::string> csv_fields(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"') {
            quoted = !quoted;
            out.back() += c;
        } else if (c == ',' && !quoted) {
            out.emplace_back();
        } else {
            out.back() += c;
        }
    }
    return out;
}

std::string csv_line(const std::vector<std::string>& fields) {
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        out += (i ? "," : "") + fields[i];
    }
    return out;
}

// A CSV with its timing columns (*_ms, fps: they differ between runs) blanked.
std::vector<std::string> without_timings(const std::filesystem::path& csv) {
    std::vector<std::string> rows = lines(csv);
    std::vector<bool> timing;
    std::vector<std::string> out;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        std::vector<std::string> fields = csv_fields(rows[r]);
        if (r == 0) {
            for (const std::string& f : fields) {
                timing.push_back(f == "fps" || (f.size() > 3 && f.substr(f.size() - 3) == "_ms"));
            }
        }
        std::string kept;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            kept += (i < timing.size() && timing[i] ? "" : fields[i]) + ",";
        }
        out.push_back(kept);
    }
    return out;
}

TEST(Sweep, InterruptedAndResumedGivesTheSameCsv) {
    TempDir dir;
    const std::string small = "sweep --scenes plane,corner --methods mis,hbao --samples 8,16 "
                              "--width 24 --height 24 --ref-rays 16 --frames 1 --cache " +
                              (dir / "cache").string();
    const Result whole = ssaobench(small + " --out " + (dir / "a").string());
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    const Result part = ssaobench(small + " --max-rows 3 --out " + (dir / "b").string());
    ASSERT_EQ(part.exit_code, 0) << part.output;
    EXPECT_EQ(lines(dir / "b" / "sweep.csv").size(), 4u); // header and 3 rows
    // A row cut off mid-write (no newline) is dropped and done again.
    std::ofstream(dir / "b" / "sweep.csv", std::ios::app) << "corner,0,hb";
    // Interrupted after a reference's EXR: its picture and Table 1 line follow.
    std::filesystem::remove(dir / "b" / "references" / "plane-0-r1.png");
    std::filesystem::remove(dir / "b" / "references.csv");
    const Result rest = ssaobench(small + " --out " + (dir / "b").string());
    ASSERT_EQ(rest.exit_code, 0) << rest.output;
    // 2 views x (2 methods x 2 counts + 7 oracle rows) = 22 rows, 3 done.
    EXPECT_NE(rest.output.find("19 new rows"), std::string::npos) << rest.output;
    EXPECT_EQ(without_timings(dir / "a" / "sweep.csv"), without_timings(dir / "b" / "sweep.csv"));
    EXPECT_TRUE(
        std::filesystem::exists(dir / "b" / "rows" / "corner-0-hbao-N16-s0-r1" / "render.exr"));
    EXPECT_TRUE(std::filesystem::exists(dir / "b" / "references" / "plane-0-r1.png"));
    // Header, and per view its reference and 7 oracle images.
    EXPECT_EQ(lines(dir / "b" / "references.csv").size(), 17u);
}

// A CSV as header and rows, read through the tests' own parser.
struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    const std::string& at(const std::vector<std::string>& row, const std::string& name) const {
        const auto c = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                                header.begin());
        return row.at(c);
    }
};

Table table(const std::filesystem::path& csv) {
    const std::vector<std::string> text = lines(csv);
    Table t;
    for (std::size_t r = 0; r < text.size(); ++r) {
        (r == 0 ? t.header : t.rows.emplace_back()) = csv_fields(text[r]);
    }
    return t;
}

// The oracle rows and the error budget: every method row gets its chain of
// stages, the raw stage is the row's own RMSE, the limit steps from one of
// the depth-buffer models, and each interval holds its RMSE.
TEST(Sweep, ErrorBudgetHoldsEveryStageAndAgreesWithTheSweep) {
    TempDir dir;
    const std::filesystem::path out = dir / "eb";
    const Result sweep = ssaobench(
        "sweep --scenes corner,hard-thin-slab --methods mis,gtao --samples 16 --width 48 "
        "--height 48 --ref-rays 64 --frames 1 --limit-samples 128 --thickness 0.05,0.5 --cache " +
        (dir / "cache").string() + " --out " + out.string());
    ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
    const Result analyze = ssaobench("analyze " + out.string());
    ASSERT_EQ(analyze.exit_code, 0) << analyze.output;
    const Table rows = table(out / "sweep.csv");
    const Table budget = table(out / "analysis" / "error_budget.csv");
    // Per view: 2 methods; per method 6 stages.
    EXPECT_EQ(budget.rows.size(), 2u * 2u * 6u);
    std::map<std::string, double> oracle_rmse;
    for (const auto& r : rows.rows) {
        if (rows.at(r, "row_kind") == "oracle") {
            EXPECT_EQ(rows.at(r, "samples"), "0");
            oracle_rmse[rows.at(r, "scene") + "|" + rows.at(r, "method")] =
                std::stod(rows.at(r, "rmse_ao"));
        }
    }
    EXPECT_EQ(oracle_rmse.size(), 2u * 4u); // onscreen, heightfield, thick at 2 T
    for (const auto& b : budget.rows) {
        const std::string stage = budget.at(b, "stage");
        if (stage == "raw") {
            for (const auto& r : rows.rows) {
                if (rows.at(r, "scene") == budget.at(b, "scene") &&
                    rows.at(r, "method") == budget.at(b, "method")) {
                    EXPECT_NEAR(std::stod(budget.at(b, "stage_rmse")),
                                std::stod(rows.at(r, "rmse_ao")), 1e-6);
                }
            }
        }
        if (stage == "limit") {
            const std::string from = budget.at(b, "step_from");
            EXPECT_TRUE(from == "heightfield" || from.rfind("thick-", 0) == 0) << from;
        }
        const double lo = std::stod(budget.at(b, "stage_ci_low"));
        const double hi = std::stod(budget.at(b, "stage_ci_high"));
        EXPECT_LE(lo, std::stod(budget.at(b, "stage_rmse")) + 1e-9) << stage;
        EXPECT_GE(hi, std::stod(budget.at(b, "stage_rmse")) - 1e-9) << stage;
    }
    EXPECT_EQ(oracle_rmse["corner|oracle-onscreen"], 0.0); // every triangle is seen
    // analyze takes the method rows' block errors from the budget: without
    // the oracle rows (so without a budget), it computes the same ones.
    const std::filesystem::path bare = dir / "no-oracles";
    std::filesystem::copy(out, bare, std::filesystem::copy_options::recursive);
    std::string kept;
    for (const std::string& line : lines_without_oracles(out / "sweep.csv")) {
        kept += line + "\n";
    }
    write_text_atomically(bare / "sweep.csv", kept);
    std::filesystem::remove_all(bare / "analysis");
    const Result bare_analyze = ssaobench("analyze " + bare.string());
    ASSERT_EQ(bare_analyze.exit_code, 0) << bare_analyze.output;
    EXPECT_FALSE(std::filesystem::exists(bare / "analysis" / "error_budget.csv"));
    for (const char* file : {"scene_rmse.csv", "significance.csv"}) {
        EXPECT_EQ(lines_without_oracles(out / "analysis" / file), lines(bare / "analysis" / file))
            << file;
    }
}

// Every frame's times are kept in render.json, and warmup_frames.py pairs,
// within each row, what fewer warm-up frames would have timed.
TEST(Sweep, WarmupFramesAreKeptAndCompared) {
    TempDir dir;
    const std::string small = "sweep --scenes corner --methods mis,crytek --samples 8,16 --width "
                              "24 --height 24 --ref-rays 16 --frames 3 --limit-samples 0 "
                              "--oracles none --cache " +
                              (dir / "cache").string();
    const Result two = ssaobench(small + " --warmup-frames 2 --out " + (dir / "two").string());
    ASSERT_EQ(two.exit_code, 0) << two.output;
    const Table rows = table(dir / "two" / "sweep.csv");
    ASSERT_EQ(rows.rows.size(), 4u);
    std::ifstream in(dir / "two" / rows.at(rows.rows[0], "row_dir") / "render.json");
    const nlohmann::json info = nlohmann::json::parse(in);
    EXPECT_EQ(info.at("warmup_frames"), 2);
    EXPECT_EQ(info.at("each_frame_ms").at("frame").size(), 5u);
    EXPECT_EQ(info.at("each_frame_ms").at("ssao").size(), 5u);
    const std::string script =
        "/usr/bin/python3 " SSAOBENCH_SOURCE_DIR "/bench/perf/warmup_frames.py ";
    const Result compared = test::run_command(script + (dir / "two").string());
    ASSERT_EQ(compared.exit_code, 0) << compared.output;
    EXPECT_NE(compared.output.find("4 rows of"), std::string::npos) << compared.output;
    EXPECT_NE(compared.output.find("frame         1      4"), std::string::npos) << compared.output;
    // Split by what came before each row in render order: mis at 8, then
    // mis at 16 after it, then the same for crytek.
    const std::size_t after = compared.output.find("# rows after a row of the same method");
    ASSERT_NE(after, std::string::npos) << compared.output;
    EXPECT_NE(compared.output.find("frame         1      2", after), std::string::npos)
        << compared.output;
    // No warm-up frame: nothing to compare, said as such.
    const Result none = ssaobench(small + " --warmup-frames 0 --out " + (dir / "none").string());
    ASSERT_EQ(none.exit_code, 0) << none.output;
    const Result refused = test::run_command(script + (dir / "none").string());
    EXPECT_NE(refused.exit_code, 0);
    EXPECT_NE(refused.output.find("no warm-up frame"), std::string::npos) << refused.output;
}

// limit_samples.py compares the bias/variance split of two sweeps that
// differ only in --limit-samples, and refuses two that are not the same rows.
TEST(Sweep, LimitSamplesAreCompared) {
    TempDir dir;
    const std::string small = "sweep --scenes corner --methods crytek,hemi-uniform --samples 8,16 "
                              "--width 24 --height 24 --ref-rays 16 --frames 1 --oracles none "
                              "--cache " +
                              (dir / "cache").string();
    for (const char* limit : {"64", "32"}) {
        const Result r =
            ssaobench(small + " --limit-samples " + limit + " --out " + (dir / limit).string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const std::string script =
        "/usr/bin/python3 " SSAOBENCH_SOURCE_DIR "/bench/perf/limit_samples.py ";
    const Result compared =
        test::run_command(script + (dir / "64").string() + " " + (dir / "32").string());
    ASSERT_EQ(compared.exit_code, 0) << compared.output;
    EXPECT_NE(compared.output.find("4 method rows, limit samples 64 (A) against 32 (B)"),
              std::string::npos)
        << compared.output;
    EXPECT_NE(compared.output.find("bias_ao "), std::string::npos) << compared.output;
    // Against another reference (32 rays, not 16) the same rows have other
    // RMSEs: not the same renders, said as such.
    std::string other_sweep = small;
    other_sweep.replace(other_sweep.find("--ref-rays 16"), 13, "--ref-rays 32");
    const Result other =
        ssaobench(other_sweep + " --limit-samples 32 --out " + (dir / "other").string());
    ASSERT_EQ(other.exit_code, 0) << other.output;
    const Result refused =
        test::run_command(script + (dir / "64").string() + " " + (dir / "other").string());
    EXPECT_NE(refused.exit_code, 0);
    EXPECT_NE(refused.output.find("differ in rmse_ao"), std::string::npos) << refused.output;
}

// Rows with other parameters go to folders of their own.
TEST(Sweep, ParametersNameTheRowFolder) {
    TempDir dir;
    const std::string small =
        "sweep --scenes corner --methods alchemy --samples 8 --width 16 "
        "--height 16 --ref-rays 16 --frames 1 --limit-samples 0 --oracles none "
        "--cache " +
        (dir / "cache").string() + " --out " + (dir / "p").string();
    ASSERT_EQ(ssaobench(small).exit_code, 0);
    ASSERT_EQ(ssaobench(small + " --param alchemy.sigma=0.5").exit_code, 0);
    EXPECT_EQ(lines(dir / "p" / "sweep.csv").size(), 3u);
    EXPECT_TRUE(std::filesystem::exists(dir / "p" / "rows" / "corner-0-alchemy-N8-s0-r1"));
    EXPECT_TRUE(
        std::filesystem::exists(dir / "p" / "rows" / "corner-0-alchemy-sigma_0.5-N8-s0-r1"));
}

// The GPU workflow: references first, render and time only (what the
// renderer-only build runs), then score elsewhere; the same CSV as one
// sweep. A sweep resumed after rows were rendered but not scored scores them.
TEST(Sweep, RenderThenScoreGivesTheSameCsv) {
    TempDir dir;
    const std::string options = "sweep --scenes corner,sphere-on-plane --methods mis,mittring "
                                "--samples 8,16 --width 24 --height 24 --ref-rays 16 --frames 1 "
                                "--limit-samples 64";
    const std::string small = options + " --cache " + (dir / "cache").string();
    ASSERT_EQ(ssaobench(small + " --out " + (dir / "one").string()).exit_code, 0);
    const Result refs = ssaobench(small + " --references-only --out " + (dir / "split").string());
    ASSERT_EQ(refs.exit_code, 0) << refs.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "split" / "references" / "corner-0-r1.exr"));
    EXPECT_FALSE(std::filesystem::exists(dir / "split" / "sweep.csv"));
    // With an empty cache the references come from DIR/references only.
    const Result render = ssaobench(options + " --render-only --cache " + (dir / "empty").string() +
                                    " --out " + (dir / "split").string());
    ASSERT_EQ(render.exit_code, 0) << render.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "split" / "sweep.csv"));
    const Result score = ssaobench("score " + (dir / "split").string());
    ASSERT_EQ(score.exit_code, 0) << score.output;
    EXPECT_EQ(without_timings(dir / "one" / "sweep.csv"),
              without_timings(dir / "split" / "sweep.csv"));
    // Rendered, then interrupted before scoring: the next sweep scores them.
    ASSERT_EQ(
        ssaobench(small + " --render-only --max-rows 3 --out " + (dir / "late").string()).exit_code,
        0);
    const Result resumed = ssaobench(small + " --out " + (dir / "late").string());
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(without_timings(dir / "one" / "sweep.csv"),
              without_timings(dir / "late" / "sweep.csv"));
    // Scoring a folder that was never rendered into is bad input.
    EXPECT_EQ(ssaobench("score " + (dir / "nothing").string()).exit_code, 2);
}

// Rows are scored several at a time in parallel and appended in their
// order; a row that cannot be scored (its render.json, or its limit) stops
// the run with the file named, after the rows before it, and a rerun scores
// the rest.
TEST(Sweep, ScoringInParallelKeepsTheOrderAndStopsAtABadRow) {
    TempDir dir;
    const std::string sweep = "sweep --scenes corner,sphere-on-plane --methods mis,mittring "
                              "--samples 8,16 --width 24 --height 24 --ref-rays 16 --frames 1 "
                              "--limit-samples 64 --oracles none --cache " +
                              (dir / "cache").string() + " --out " + (dir / "out").string();
    const Result references = ssaobench(sweep + " --references-only");
    ASSERT_EQ(references.exit_code, 0) << references.output;
    const Result rendered = ssaobench(sweep + " --render-only");
    ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
    const std::vector<std::string> renders = lines(dir / "out" / "renders.csv");
    ASSERT_EQ(renders.size(), 9u); // the header and 8 rows: one batch
    const std::filesystem::path bad =
        dir / "out" / csv_fields(renders[5]).at(8) / "render.json"; // the fifth row's
    const std::string kept = read_file_text(bad);
    write_text_atomically(bad, "{");
    const Result stopped = ssaobench("score " + (dir / "out").string());
    EXPECT_EQ(stopped.exit_code, 2) << stopped.output;
    EXPECT_NE(stopped.output.find(bad.string()), std::string::npos) << stopped.output;
    Table scored = table(dir / "out" / "sweep.csv");
    ASSERT_EQ(scored.rows.size(), 4u) << stopped.output;
    for (std::size_t i = 0; i < scored.rows.size(); ++i) {
        const std::vector<std::string>& row = scored.rows[i];
        EXPECT_EQ(csv_fields(renders[i + 1]).at(0), scored.at(row, "scene"));
        EXPECT_EQ(csv_fields(renders[i + 1]).at(2), scored.at(row, "method"));
        EXPECT_EQ(csv_fields(renders[i + 1]).at(4), scored.at(row, "samples"));
    }
    write_text_atomically(bad, kept);
    // A limit that cannot be read fails the rows that need it, not those
    // before it in the same batch (sweep.csv scored again from the start).
    const std::filesystem::path limit = dir / "out" / csv_fields(renders[5]).at(10);
    ASSERT_NE(csv_fields(renders[4]).at(10), csv_fields(renders[5]).at(10));
    std::filesystem::remove(dir / "out" / "sweep.csv");
    std::filesystem::rename(limit, dir / "limit.exr");
    const Result no_limit = ssaobench("score " + (dir / "out").string());
    EXPECT_EQ(no_limit.exit_code, 2) << no_limit.output;
    EXPECT_NE(no_limit.output.find(limit.string()), std::string::npos) << no_limit.output;
    EXPECT_EQ(lines(dir / "out" / "sweep.csv").size(), 5u);
    std::filesystem::rename(dir / "limit.exr", limit);
    const Result rest = ssaobench("score " + (dir / "out").string());
    ASSERT_EQ(rest.exit_code, 0) << rest.output;
    scored = table(dir / "out" / "sweep.csv");
    ASSERT_EQ(scored.rows.size(), 8u);
    for (std::size_t i = 0; i < scored.rows.size(); ++i) {
        EXPECT_EQ(csv_fields(renders[i + 1]).at(8), scored.at(scored.rows[i], "row_dir"));
    }
}

// --keep-maps decides which pictures a row keeps, not what it scores; and
// --profile writes the time of each stage of the run.
TEST(Sweep, KeptPicturesFollowKeepMapsAndTheProfileNamesEachStage) {
    TempDir dir;
    const std::string options = "sweep --scenes corner --methods mis --samples 8 --width 24 "
                                "--height 24 --ref-rays 16 --frames 1 --limit-samples 32 "
                                "--oracles none --cache " +
                                (dir / "cache").string();
    const std::filesystem::path profile = dir / "profile.txt";
    for (const char* keep : {"all", "report", "none"}) {
        const Result r = ssaobench(options + " --keep-maps " + keep + " --profile " +
                                   profile.string() + " --out " + (dir / keep).string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const auto row = [&](const char* keep) {
        return dir / keep / "rows" / "corner-0-mis-N8-s0-r1";
    };
    const auto view = [&](const char* keep) { return dir / keep / "views" / "corner-0-r1"; };
    for (const char* f :
         {"ao.png", "ao_blurred.png", "shaded_blurred.png", "shaded.png", "maps/flip.png"}) {
        EXPECT_TRUE(std::filesystem::exists(row("all") / f)) << f;
    }
    for (const char* f : {"shaded_uniform.png", "shaded_reference.png"}) {
        EXPECT_TRUE(std::filesystem::exists(view("all") / f)) << f;
    }
    for (const char* f : {"ao.png", "ao_blurred.png", "shaded_blurred.png"}) {
        EXPECT_TRUE(std::filesystem::exists(row("report") / f)) << f;
        EXPECT_FALSE(std::filesystem::exists(row("none") / f)) << f;
    }
    EXPECT_TRUE(std::filesystem::exists(view("report") / "shaded_uniform.png"));
    EXPECT_FALSE(std::filesystem::exists(view("report") / "shaded_reference.png"));
    EXPECT_FALSE(std::filesystem::exists(view("none") / "shaded_uniform.png"));
    // A row's EXR holds what varies between the rows of a view; the view's
    // G-buffer (depth, normals) is left to its reference and to `render`,
    // and its shading with uniform ambient and with the reference's AO to
    // the view's own image.
    const ImageChannels image = read_exr(row("all") / "render.exr");
    for (const char* c : {"AO", "AO_blurred", "mask", "shaded.R", "shaded_blurred.G"}) {
        EXPECT_EQ(image.channels.count(c), 1u) << c;
    }
    for (const char* c : {"depth", "Ng.X", "Ns.Z", "shaded_uniform.B", "shaded_reference.R"}) {
        EXPECT_EQ(image.channels.count(c), 0u) << c;
    }
    const ImageChannels shared = read_exr(view("none") / "view.exr");
    for (const char* c : {"mask", "shaded_uniform.B", "shaded_reference.R"}) {
        EXPECT_EQ(shared.channels.count(c), 1u) << c;
    }
    for (const char* keep : {"report", "none"}) {
        EXPECT_FALSE(std::filesystem::exists(row(keep) / "shaded.png"));
        EXPECT_FALSE(std::filesystem::exists(row(keep) / "maps"));
        EXPECT_TRUE(std::filesystem::exists(row(keep) / "render.exr"));
        EXPECT_EQ(without_timings(dir / "all" / "sweep.csv"),
                  without_timings(dir / keep / "sweep.csv"));
    }
    std::ifstream in(profile);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* stage : {"render: frames (warm-up and timed)", "score: FLIP",
                              "references: trace or read the cache", "whole run (wall clock)"}) {
        EXPECT_NE(text.find(stage), std::string::npos) << stage << " in\n" << text;
    }
    const Result bad = ssaobench(options + " --keep-maps some --out " + (dir / "bad").string());
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.output.find("--keep-maps some: expected all, report or none"), std::string::npos)
        << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

// The mean of independent estimates and its standard error.
std::pair<double, double> mean_and_standard_error(const std::vector<double>& xs) {
    const double n = static_cast<double>(xs.size());
    double mean = 0, var = 0;
    for (double x : xs) {
        mean += x / n;
    }
    for (double x : xs) {
        var += (x - mean) * (x - mean) / (n - 1);
    }
    return {mean, std::sqrt(var / n)};
}

// The bias/variance split: a hemisphere estimator's variance falls as 1/N,
// so its noise at 8 samples is sqrt(8) times that at 64. One image's
// estimate is noisy (every pixel shares the seed's kernel, so the errors are
// correlated across the frame), so the ratio is taken over 8 seeds and
// checked within 4 of its standard errors, estimated from the seeds; the
// standard error must be small enough that the check can tell 1/N from no
// fall (ratio 1) or a 1/N^2 fall (ratio 8).
TEST(Sweep, NoiseFallsAsOneOverRootNAndBiasStays) {
    TempDir dir;
    const Result r = ssaobench(
        "sweep --scenes sphere-on-plane --methods hemi-uniform --samples 8,64 --width 64 "
        "--height 64 --ref-rays 64 --frames 1 --metrics rmse --seeds 8 --oracles none --cache " +
        (dir / "cache").string() + " --out " + (dir / "bv").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<std::string> rows = lines(dir / "bv" / "sweep.csv");
    ASSERT_EQ(rows.size(), 17u);
    const std::vector<std::string> header = csv_fields(rows[0]);
    const auto value = [&](std::size_t row, const char* name) {
        const auto c = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                                header.begin());
        return std::stod(csv_fields(rows[row]).at(c));
    };
    // Rows come per count, then per seed: 1..8 at N = 8, 9..16 at N = 64.
    std::vector<double> ratios;
    double bias8 = 0, bias64 = 0;
    for (std::size_t seed = 0; seed < 8; ++seed) {
        ratios.push_back(value(1 + seed, "stddev_ao") / value(9 + seed, "stddev_ao"));
        bias8 += value(1 + seed, "bias_ao") / 8;
        bias64 += value(9 + seed, "bias_ao") / 8;
    }
    const auto [mean, se] = mean_and_standard_error(ratios);
    EXPECT_LT(se, 0.45); // 4 SE < 1.8: the band cannot reach 1 or 8
    EXPECT_NEAR(mean, std::sqrt(8.0), 4 * se);
    // bias^2 + sd^2 is the noise-corrected MSE.
    for (std::size_t row = 1; row < rows.size(); ++row) {
        const double b = value(row, "bias_ao");
        const double sd = value(row, "stddev_ao");
        EXPECT_NEAR(b * b + sd * sd, std::pow(value(row, "rmse_ao_corrected"), 2), 1e-6);
    }
    // Bias is what more samples do not remove: over the seeds it stays put.
    EXPECT_NEAR(bias8, bias64, 0.1 * bias64);
}

// --accumulate: a key column and a row folder of its own; K frames of
// independent noise divide a hemisphere estimator's noise by sqrt(K)
// (checked over 4 seeds within 4 standard errors of the seeds' mean, as the
// 1/sqrt(N) test above), while its bias stays.
TEST(Sweep, AccumulatedFramesDivideTheNoiseByRootK) {
    TempDir dir;
    const Result r = ssaobench(
        "sweep --scenes sphere-on-plane --methods hemi-uniform --samples 8 --accumulate 1,4 "
        "--width 64 --height 64 --ref-rays 64 --frames 1 --metrics rmse --seeds 4 --oracles none "
        "--cache " +
        (dir / "cache").string() + " --out " + (dir / "acc").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Table t = table(dir / "acc" / "sweep.csv");
    ASSERT_EQ(t.rows.size(), 8u);
    EXPECT_TRUE(std::filesystem::exists(
        dir / "acc" / "rows" / "sphere-on-plane-0-hemi-uniform-N8-s0-a4-r1" / "render.exr"));
    std::map<std::string, std::map<std::string, double>> sd, bias; // seed -> accumulate -> value
    for (const auto& row : t.rows) {
        sd[t.at(row, "seed")][t.at(row, "accumulate")] = std::stod(t.at(row, "stddev_ao"));
        bias[t.at(row, "seed")][t.at(row, "accumulate")] = std::stod(t.at(row, "bias_ao"));
    }
    std::vector<double> ratios;
    for (const auto& [seed, by_k] : sd) {
        ASSERT_EQ(by_k.size(), 2u) << seed;
        ratios.push_back(by_k.at("1") / by_k.at("4"));
        EXPECT_NEAR(bias[seed].at("4"), bias[seed].at("1"), 0.1 * bias[seed].at("1") + 1e-3);
    }
    const auto [mean, se] = mean_and_standard_error(ratios);
    EXPECT_LT(se, 0.25); // 4 SE < 1: the band cannot reach 1 (no fall)
    EXPECT_NEAR(mean, 2.0, 4 * se);
    EXPECT_EQ(
        ssaobench("sweep --scenes plane --accumulate 0 --out " + (dir / "bad").string()).exit_code,
        2);
}

TEST(Sweep, CheckCatchesARegressionAndPassesAnIdenticalRun) {
    TempDir dir;
    const std::string small = "sweep --scenes corner --methods mis,hemi-uniform --samples 8 "
                              "--width 24 --height 24 --ref-rays 16 --frames 1 --oracles none "
                              "--cache " +
                              (dir / "cache").string() + " --out " + (dir / "run").string();
    ASSERT_EQ(ssaobench(small).exit_code, 0);
    const std::filesystem::path csv = dir / "run" / "sweep.csv";
    EXPECT_EQ(
        ssaobench("check --baseline " + csv.string() + " " + (dir / "run").string()).exit_code, 0);
    // Plant a regression: a baseline whose first row's RMSE was 10% better.
    std::vector<std::string> rows = lines(csv);
    const std::vector<std::string> header = csv_fields(rows[0]);
    const auto column = static_cast<std::size_t>(
        std::find(header.begin(), header.end(), "rmse_ao") - header.begin());
    std::vector<std::string> fields = csv_fields(rows[1]);
    fields[column] = std::to_string(0.9 * std::stod(fields[column]));
    const std::string planted = csv_line(fields);
    std::ofstream base(dir / "base.csv");
    base << rows[0] << "\n" << planted << "\n";
    for (std::size_t r = 2; r < rows.size(); ++r) {
        base << rows[r] << "\n";
    }
    base.close();
    const Result worse =
        ssaobench("check --baseline " + (dir / "base.csv").string() + " " + (dir / "run").string());
    EXPECT_EQ(worse.exit_code, 1) << worse.output;
    EXPECT_NE(worse.output.find("rmse_ao"), std::string::npos) << worse.output;
    // A row missing from the baseline fails, unless allowed.
    std::ofstream short_base(dir / "short.csv");
    short_base << rows[0] << "\n" << rows[1] << "\n";
    short_base.close();
    EXPECT_EQ(
        ssaobench("check --baseline " + (dir / "short.csv").string() + " " + (dir / "run").string())
            .exit_code,
        1);
    EXPECT_EQ(ssaobench("check --allow-missing --baseline " + (dir / "short.csv").string() + " " +
                        (dir / "run").string())
                  .exit_code,
              0);
    // --update rewrites the baseline only when asked.
    EXPECT_EQ(ssaobench("check --update --baseline " + (dir / "base.csv").string() + " " +
                        (dir / "run").string())
                  .exit_code,
              0);
    EXPECT_EQ(lines(dir / "base.csv"), lines(csv));
}

TEST(Sweep, QuickSweepHoldsItsCommittedBaseline) {
    const std::filesystem::path baseline =
        std::filesystem::path(SSAOBENCH_SOURCE_DIR) / "results" / "baselines" / "quick.csv";
    ASSERT_TRUE(std::filesystem::exists(baseline)) << baseline;
    TempDir dir;
    const Result sweep = ssaobench(quick_sweep(dir / "quick", dir / "cache"));
    ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
    const Result check =
        ssaobench("check --baseline " + baseline.string() + " " + (dir / "quick").string());
    EXPECT_EQ(check.exit_code, 0) << check.output;
}

// reproduce: the report holds every figure and table of the paper that the
// issue lists, and every image it links (in the Markdown and the HTML) exists.
TEST(Sweep, ReproduceWritesAReportWhoseImagesExist) {
    TempDir dir;
    const Result r =
        ssaobench("reproduce --quick --scenes corner,hard-foliage --samples 16,24 --size 32 "
                  "--cache " +
                  (dir / "cache").string() + " --out " + (dir / "rep").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir / "rep" / "report.md");
    const std::string md((std::istreambuf_iterator<char>(in)), {});
    for (const char* section :
         {"Table 1", "Fig. 5 columns", "Fig. 6", "Fig. 7 columns", "Fig. 8", "speed against error",
          "bias and variance", "RMSE, bias and speed", "Table 2", "Fig. 9", "paired bootstrap",
          "Hard cases at 24 samples", "hard-foliage", "Where the error comes from",
          "The largest step on its own path", "onscreen oracle s"}) {
        EXPECT_NE(md.find(section), std::string::npos) << section;
    }
    EXPECT_EQ(md.find("not rendered in this sweep"), std::string::npos) << md;
    EXPECT_EQ(md.find("not in this sweep"), std::string::npos) << md;
    // Every link resolves (the contents' #anchors aside); images are those after '!'.
    std::size_t links = 0;
    for (std::size_t at = md.find("]("); at != std::string::npos; at = md.find("](", at + 2)) {
        const std::string path = md.substr(at + 2, md.find(')', at) - at - 2);
        if (path.front() == '#') {
            continue;
        }
        EXPECT_TRUE(std::filesystem::exists(dir / "rep" / path)) << path;
        const std::size_t open = md.rfind('[', at);
        links += open != std::string::npos && open > 0 && md[open - 1] == '!';
    }
    for (const char* table : {"verdicts", "leaderboard", "table1", "table2", "significance"}) {
        EXPECT_NE(md.find(std::string("(tables/") + table + ".csv)"), std::string::npos) << table;
    }
    // The teaser, then for two scenes: Fig. 5 (4), 6 (3), 7 (4), the three
    // plots, Fig. 9 (5) and the error budget's chart.
    EXPECT_NE(md.find("](plots/teaser.png)"), std::string::npos);
    EXPECT_EQ(links, 1 + 2u * (4 + 3 + 4 + 3 + 5 + 1));
    std::ifstream html_in(dir / "rep" / "report.html");
    const std::string html((std::istreambuf_iterator<char>(html_in)), {});
    std::size_t images = 0;
    for (std::size_t at = html.find("src='"); at != std::string::npos;
         at = html.find("src='", at + 5)) {
        const std::string path = html.substr(at + 5, html.find('\'', at + 5) - at - 5);
        EXPECT_TRUE(std::filesystem::exists(dir / "rep" / path)) << path;
        ++images;
    }
    EXPECT_EQ(images, links);
    // A rerun with nothing new keeps the report and says so; one whose sweep
    // gained rows writes it again.
    const std::string again = "reproduce --quick --scenes corner,hard-foliage --size 32 --cache " +
                              (dir / "cache").string() + " --out " + (dir / "rep").string();
    const auto made = std::filesystem::last_write_time(dir / "rep" / "report.md");
    const Result warm = ssaobench(again + " --samples 16,24");
    ASSERT_EQ(warm.exit_code, 0) << warm.output;
    EXPECT_NE(warm.output.find("nothing new since the last report"), std::string::npos)
        << warm.output;
    EXPECT_EQ(std::filesystem::last_write_time(dir / "rep" / "report.md"), made);
    const Result more = ssaobench(again + " --samples 16,24,32");
    ASSERT_EQ(more.exit_code, 0) << more.output;
    EXPECT_EQ(more.output.find("nothing new since the last report"), std::string::npos);
    std::ifstream md_again(dir / "rep" / "report.md");
    const std::string md2((std::istreambuf_iterator<char>(md_again)), {});
    EXPECT_NE(md2, md); // the 32-sample rows are in it now
}

// The report as a reader opens it, in headless Chromium: no script error and
// no broken image in report.html; the viewer flips, maps and splits
// (scripts/browser_check.sh, which also writes the first screen).
TEST(Sweep, TheReportAndItsViewerWorkInABrowser) {
    if (test::run_command("command -v chromium").exit_code != 0) {
        GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";
    }
    TempDir dir;
    const Result r = ssaobench("reproduce --quick --scenes corner --samples 16 --size 32 --cache " +
                               (dir / "cache").string() + " --out " + (dir / "rep").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Result check = test::run_command(SSAOBENCH_SOURCE_DIR "/scripts/browser_check.sh " +
                                           (dir / "rep").string());
    EXPECT_EQ(check.exit_code, 0) << check.output;
    EXPECT_NE(check.output.find("0 broken"), std::string::npos) << check.output;
    EXPECT_NE(check.output.find("slider: changed"), std::string::npos) << check.output;
    EXPECT_GT(std::filesystem::file_size(dir / "rep" / "first-screen.png"), 1000u);
    // A broken link is caught: the check is not vacuous.
    std::filesystem::remove(dir / "rep" / "plots" / "speed_error_corner_0.png");
    const Result broken = test::run_command(SSAOBENCH_SOURCE_DIR "/scripts/browser_check.sh " +
                                            (dir / "rep").string());
    EXPECT_EQ(broken.exit_code, 1) << broken.output;
    EXPECT_NE(broken.output.find("1 broken plots/speed_error_corner_0.png"), std::string::npos)
        << broken.output;
}

// A sweep over seeds and radius scales, analysed and reported: the report
// shows the spread over seeds and the sensitivity to the radius, and the
// pictures it links exist.
TEST(Sweep, ReportShowsSeedSpreadAndRadiusSensitivity) {
    TempDir dir;
    const std::filesystem::path out = dir / "sw";
    const Result sweep = ssaobench(
        "sweep --scenes corner --methods mis,mittring --samples 16,24 --seeds 2 --radius-scale "
        "0.5,1 --width 24 --height 24 --ref-rays 16 --frames 1 --limit-samples 64 --cache " +
        (dir / "cache").string() + " --out " + out.string());
    ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
    // 2 methods x 2 counts x 2 seeds x 2 radius scales, and 7 oracle rows per radius scale.
    ASSERT_EQ(lines(out / "sweep.csv").size(), 1u + 2 * 2 * 2 * 2 + 2 * 7);
    const Result analyze = ssaobench("analyze " + out.string());
    ASSERT_EQ(analyze.exit_code, 0) << analyze.output;
    const Result report = test::run_command("MPLBACKEND=Agg /usr/bin/python3 " SSAOBENCH_SOURCE_DIR
                                            "/scripts/report.py " +
                                            out.string());
    ASSERT_EQ(report.exit_code, 0) << report.output;
    std::ifstream in(out / "report.md");
    const std::string md((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(md.find("Spread over seeds at 24 samples"), std::string::npos) << md;
    EXPECT_NE(md.find("| corner | 0 | mis | 24 | 2 |"), std::string::npos) << md;
    EXPECT_NE(md.find("sensitivity to the AO radius"), std::string::npos) << md;
    EXPECT_TRUE(std::filesystem::exists(out / "plots" / "radius_corner_0_N24.png"));
    // Table 2 needs mittring at 128, which this sweep lacks: the report says so.
    EXPECT_NE(md.find("not in this sweep"), std::string::npos) << md;
}

// The layered oracles and methods through a sweep, analyze and the report:
// their rows, the layers' pass time in sweep.csv, the error budget's
// stages, and the report's section on them.
TEST(Sweep, LayeredOraclesAndMethodsReachTheReport) {
    TempDir dir;
    const std::filesystem::path out = dir / "s";
    const Result sweep =
        ssaobench("sweep --scenes hard-box-under-table --methods vbao,vbao-backface,vbao-two-layer "
                  "--samples 16 --width 32 --height 32 --ref-rays 16 --frames 1 --limit-samples 0 "
                  "--oracles onscreen,two-layer,backface,thick --thickness 0.25 --cache " +
                  (dir / "cache").string() + " --out " + out.string());
    ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
    const std::string csv = test::read_text(out / "sweep.csv");
    for (const char* method : {",oracle-two-layer-0.25,", ",oracle-backface-0.25,",
                               ",vbao-backface,", ",vbao-two-layer,"}) {
        EXPECT_NE(csv.find(method), std::string::npos) << method;
    }
    ASSERT_EQ(ssaobench("analyze " + out.string()).exit_code, 0);
    const std::string budget = test::read_text(out / "analysis" / "error_budget.csv");
    EXPECT_NE(budget.find(",two-layer-0.25,"), std::string::npos) << budget;
    EXPECT_NE(budget.find(",backface-0.25,"), std::string::npos) << budget;
    const Result report = test::run_command("MPLBACKEND=Agg /usr/bin/python3 " SSAOBENCH_SOURCE_DIR
                                            "/scripts/report.py --samples 16 " +
                                            out.string());
    ASSERT_EQ(report.exit_code, 0) << report.output;
    const std::string md = test::read_text(out / "report.md");
    EXPECT_NE(md.find("Beyond one depth layer"), std::string::npos);
    EXPECT_NE(md.find("| hard-box-under-table |"), std::string::npos);
    EXPECT_NE(md.find("Frame time of the best layered row against vbao's"), std::string::npos);
}

// The paper's own numbers stand beside the paper's scenes only.
TEST(Sweep, ReportPutsThePapersNumbersBesideItsScenesOnly) {
    const std::filesystem::path dragon =
        std::filesystem::path(SSAOBENCH_SHARED_DIR) / "scenes" / "dragon";
    if (!std::filesystem::exists(dragon)) {
        GTEST_SKIP() << "shared scene not present: " << dragon;
    }
    TempDir dir;
    const Result r = ssaobench("reproduce --quick --scenes corner,dragon --samples 16 --size 32 "
                               "--cache " +
                               (dir / "cache").string() + " --out " + (dir / "rep").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir / "rep" / "report.md");
    const std::string md((std::istreambuf_iterator<char>(in)), {});
    // Table 1 row of the dragon: the paper's 100,002 triangles and 44 s.
    EXPECT_NE(md.find("| Dragon | 100002 | 44 |"), std::string::npos) << md;
    // Table 2 row of the dragon: the paper's 181 and 210 FPS and RMSE 0.014294.
    EXPECT_NE(md.find("| Dragon | 181 | 210 | 0.014294 |"), std::string::npos) << md;
    // The built-in corner's rows of both tables end in empty paper columns.
    const auto row_after = [&](const std::string& heading) {
        const std::size_t at = md.find("\n| corner | 0 |", md.find(heading));
        return at == std::string::npos ? std::string()
                                       : md.substr(at + 1, md.find('\n', at + 1) - at - 1);
    };
    const auto ends_with = [](const std::string& line, const std::string& tail) {
        return line.size() >= tail.size() && line.substr(line.size() - tail.size()) == tail;
    };
    EXPECT_TRUE(ends_with(row_after("## Table 1"), "|  |  |  |")) << row_after("## Table 1");
    EXPECT_TRUE(ends_with(row_after("## Table 2"), "|  |  |  |  |")) << row_after("## Table 2");
}

// One process per folder: while another holds DIR/sweep.lock a sweep exits
// 2 at once naming the holder; once it is released the sweep runs.
TEST(Sweep, AFolderInUseIsRefusedNamingItsHolder) {
    TempDir dir;
    const std::string small = "sweep --scenes corner --methods hbao --samples 8 --width 16 "
                              "--height 16 --ref-rays 16 --frames 1 --limit-samples 0 "
                              "--oracles none --metrics rmse --cache " +
                              (dir / "cache").string() + " --out " + (dir / "s").string();
    std::filesystem::create_directories(dir / "s");
    {
        const int fd = ::open((dir / "s" / "sweep.lock").c_str(), O_RDWR | O_CREAT, 0644);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(::write(fd, "pid 12345, since now\n", 21), 21);
        ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
        const Result busy = ssaobench(small);
        EXPECT_EQ(busy.exit_code, 2) << busy.output;
        EXPECT_NE(busy.output.find("in use by another sweep (pid 12345"), std::string::npos)
            << busy.output;
        ::close(fd);
    }
    const Result free = ssaobench(small);
    EXPECT_EQ(free.exit_code, 0) << free.output;
}

// A resume keeps what a row means (the manifest) and trusts no row whose
// files are gone: they are done again, once; tables with a key twice are
// refused by check and analyze.
// A folder made before the oracles were traced cosine-only holds oracle
// files under the two-definition key (the same AO bits): a resume that must
// read one accepts it, and still refuses a file of other settings.
TEST(Sweep, ResumeAcceptsOraclesOfTheTwoDefinitionKeyAndTracesOthersAgain) {
    TempDir dir;
    const std::string sweep = "sweep --scenes corner --methods mis --samples 8 --width 24 "
                              "--height 24 --ref-rays 16 --frames 1 --limit-samples 32 "
                              "--oracles onscreen --cache " +
                              (dir / "cache").string() + " --out " + (dir / "s").string();
    ASSERT_EQ(ssaobench(sweep).exit_code, 0);
    const Scene scene = load_scene(resolve_scene_card("corner", "."));
    ReferenceSettings rs;
    rs.width = rs.height = 24;
    rs.rays = 16;
    rs.ao_radius_world = scene.ao_radius_world;
    const std::filesystem::path file = dir / "s" / "oracles" / "corner-0-r1-onscreen.exr";
    ImageChannels oracle = read_exr(file);
    ASSERT_EQ(oracle.attribute("ssaobench.cache_key"),
              oracle_cache_key(reference_cache_key(scene, scene.views[0], oracle_settings(rs)),
                               "onscreen", 0.0));
    // As an older sweep wrote it, and not yet listed in references.csv.
    const auto forget = [&](const std::string& key) {
        oracle.attributes["ssaobench.cache_key"] = key;
        write_exr(oracle, file);
        std::vector<std::string> kept;
        for (const std::string& line : lines(dir / "s" / "references.csv")) {
            if (line.find("oracles/") == std::string::npos) {
                kept.push_back(line);
            }
        }
        std::ofstream out(dir / "s" / "references.csv", std::ios::trunc);
        for (const std::string& line : kept) {
            out << line << "\n";
        }
    };
    forget(oracle_cache_key(reference_cache_key(scene, scene.views[0], rs), "onscreen", 0.0));
    const Result resumed = ssaobench(sweep);
    EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
    // Another key (other tracer code, say): traced again in place, not refused.
    forget("another key");
    const Result retraced = ssaobench(sweep);
    EXPECT_EQ(retraced.exit_code, 0) << retraced.output;
    EXPECT_NE(retraced.output.find("traced by other code or on another platform"),
              std::string::npos)
        << retraced.output;
    EXPECT_EQ(read_exr(file).attribute("ssaobench.cache_key"),
              oracle_cache_key(reference_cache_key(scene, scene.views[0], oracle_settings(rs)),
                               "onscreen", 0.0));
}

TEST(Sweep, ResumeChecksSettingsAndFilesAndDuplicatesAreRefused) {
    TempDir dir;
    const std::string options = "sweep --scenes corner --methods hbao,mis --samples 8 "
                                "--ref-rays 16 --frames 1 --limit-samples 0 --oracles onscreen "
                                "--metrics rmse --cache " +
                                (dir / "cache").string() + " --out " + (dir / "s").string();
    const std::string small = options + " --width 16 --height 16";
    ASSERT_EQ(ssaobench(small).exit_code, 0);
    const Result wider = ssaobench(options + " --width 24 --height 16");
    EXPECT_EQ(wider.exit_code, 2) << wider.output;
    EXPECT_NE(wider.output.find("--width 24 (the folder's: 16)"), std::string::npos)
        << wider.output;
    const std::vector<std::string> before = without_timings(dir / "s" / "sweep.csv");
    ASSERT_EQ(before.size(), 4u); // header, hbao, mis, the onscreen oracle
    std::filesystem::remove(dir / "s" / "rows" / "corner-0-mis-N8-s0-r1" / "render.exr");
    std::filesystem::remove_all(dir / "s" / "oracles");
    const Result one = ssaobench(small);
    ASSERT_EQ(one.exit_code, 0) << one.output;
    EXPECT_NE(one.output.find("2 finished rows had lost their files"), std::string::npos)
        << one.output;
    // Without its references every row is done again (each is scored against one).
    std::filesystem::remove_all(dir / "s" / "references");
    const Result resumed = ssaobench(small);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("lost their files"), std::string::npos) << resumed.output;
    std::vector<std::string> after = without_timings(dir / "s" / "sweep.csv");
    std::vector<std::string> sorted_before = before;
    std::sort(sorted_before.begin() + 1, sorted_before.end());
    std::sort(after.begin() + 1, after.end());
    EXPECT_EQ(after, sorted_before); // the same rows, each once
    EXPECT_TRUE(
        std::filesystem::exists(dir / "s" / "rows" / "corner-0-mis-N8-s0-r1" / "render.exr"));
    // Without the view's image (its shading of the reference) the method rows
    // are done again, the oracle row is not, and the scores are the same.
    std::filesystem::remove_all(dir / "s" / "views");
    const Result views = ssaobench(small);
    ASSERT_EQ(views.exit_code, 0) << views.output;
    EXPECT_NE(views.output.find("2 finished rows had lost their files"), std::string::npos)
        << views.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "s" / "views" / "corner-0-r1" / "view.exr"));
    after = without_timings(dir / "s" / "sweep.csv");
    std::sort(after.begin() + 1, after.end());
    EXPECT_EQ(after, sorted_before);
    // A second process's rows appended to the same table: refused.
    const std::vector<std::string> text = lines(dir / "s" / "sweep.csv");
    std::ofstream(dir / "s" / "sweep.csv", std::ios::app) << text[1] << "\n";
    const Result check = ssaobench("check --baseline " + (dir / "s" / "sweep.csv").string() + " " +
                                   (dir / "s").string());
    EXPECT_EQ(check.exit_code, 2) << check.output;
    EXPECT_NE(check.output.find("appears twice (lines 2 and 5)"), std::string::npos)
        << check.output;
    EXPECT_EQ(ssaobench("analyze " + (dir / "s").string()).exit_code, 2);
}

TEST(Sweep, BadInput) {
    TempDir dir;
    const std::string out = " --out " + (dir / "x").string();
    EXPECT_EQ(ssaobench("sweep --scenes plane --methods nope --samples 8" + out).exit_code, 2);
    EXPECT_EQ(ssaobench("sweep --scenes plane --methods mis --samples 0" + out).exit_code, 2);
    EXPECT_EQ(
        ssaobench("sweep --scenes plane --methods mis --samples 8 --normal bent" + out).exit_code,
        2);
    EXPECT_EQ(ssaobench("sweep --scenes plane --methods mis --samples 8 --oracles horizon" + out)
                  .exit_code,
              2);
    EXPECT_EQ(
        ssaobench("sweep --scenes plane --methods mis --samples 8 --thickness 0" + out).exit_code,
        2);
    EXPECT_EQ(ssaobench("sweep --scenes no-such-scene --methods mis --samples 8" + out).exit_code,
              2);
    EXPECT_EQ(ssaobench("sweep --scenes plane --methods mis --samples 8 --warmup-frames -1" + out)
                  .exit_code,
              2);
    EXPECT_FALSE(std::filesystem::exists(dir / "x")); // nothing written on bad input
    EXPECT_EQ(
        ssaobench("sweep --scenes plane --methods mis --samples 8 --param mis.colour=red" + out)
            .exit_code,
        2);
    EXPECT_EQ(
        ssaobench("check --baseline " + (dir / "none.csv").string() + " " + dir.path().string())
            .exit_code,
        2);
}

} // namespace
} // namespace ssao
