// The sweep driver: resuming loses nothing and changes nothing; `check`
// catches a planted regression, passes an identical run, and the committed
// quick baseline still holds.
#include <algorithm>
#include <array>
#include <cstdio>
#include <sstream>
#include <sys/wait.h>

#include "run_ssaobench.h"
#include "test_util.h"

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
    const Result rest = ssaobench(small + " --out " + (dir / "b").string());
    ASSERT_EQ(rest.exit_code, 0) << rest.output;
    EXPECT_NE(rest.output.find("5 new rows"), std::string::npos) << rest.output;
    EXPECT_EQ(without_timings(dir / "a" / "sweep.csv"), without_timings(dir / "b" / "sweep.csv"));
    EXPECT_TRUE(
        std::filesystem::exists(dir / "b" / "rows" / "corner-0-hbao-N16-s0-r1" / "render.exr"));
}

TEST(Sweep, CheckCatchesARegressionAndPassesAnIdenticalRun) {
    TempDir dir;
    const std::string small = "sweep --scenes corner --methods mis,hemi-uniform --samples 8 "
                              "--width 24 --height 24 --ref-rays 16 --frames 1 --cache " +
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

// reproduce: the report holds the paper's figures done so far, and every
// image it links exists.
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
         {"Table 1", "Fig. 5 columns", "Fig. 7 columns", "Fig. 8", "speed against error",
          "RMSE and speed", "Hard cases at 24 samples", "hard-foliage"}) {
        EXPECT_NE(md.find(section), std::string::npos) << section;
    }
    std::size_t links = 0;
    for (std::size_t at = md.find("]("); at != std::string::npos; at = md.find("](", at + 2)) {
        const std::string path = md.substr(at + 2, md.find(')', at) - at - 2);
        EXPECT_TRUE(std::filesystem::exists(dir / "rep" / path)) << path;
        ++links;
    }
    EXPECT_GE(links, 2u * (4 + 4 + 2)); // two scenes: Fig. 5, Fig. 7 and the two plots
    EXPECT_TRUE(std::filesystem::exists(dir / "rep" / "report.html"));
}

TEST(Sweep, BadInput) {
    TempDir dir;
    const std::string out = " --out " + (dir / "x").string();
    EXPECT_EQ(ssaobench("sweep --scenes plane --methods nope --samples 8" + out).exit_code, 2);
    EXPECT_EQ(ssaobench("sweep --scenes plane --methods mis --samples 0" + out).exit_code, 2);
    EXPECT_EQ(ssaobench("sweep --scenes no-such-scene --methods mis --samples 8" + out).exit_code,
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
