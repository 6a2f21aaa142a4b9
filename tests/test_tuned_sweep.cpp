// `sweep --tuned`: the rows of a tune's methods at each scene's fold, and
// their agreement with the tune's own scores at the same settings.
#include <cmath>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/run_ssaobench.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

using test::ssaobench;
using test::TempDir;

// sweep.csv as one map per row, by column.
std::vector<std::map<std::string, std::string>> csv_rows(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> table;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> fields(1);
        bool quoted = false;
        for (char c : line) {
            if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                fields.emplace_back();
            } else {
                fields.back() += c;
            }
        }
        table.push_back(fields);
    }
    std::vector<std::map<std::string, std::string>> rows;
    for (std::size_t r = 1; r < table.size(); ++r) {
        std::map<std::string, std::string> row;
        for (std::size_t c = 0; c < table[0].size() && c < table[r].size(); ++c) {
            row[table[0][c]] = table[r][c];
        }
        rows.push_back(row);
    }
    return rows;
}

const std::map<std::string, std::string>*
find_row(const std::vector<std::map<std::string, std::string>>& rows, const std::string& scene,
         const std::string& method) {
    for (const auto& r : rows) {
        if (r.at("scene") == scene && r.at("method") == method) {
            return &r;
        }
    }
    return nullptr;
}

TEST(TunedSweep, RowsCarryTheirFoldAndAgreeWithTheTunesScores) {
    TempDir dir;
    const std::string common =
        " --samples 8 --width 32 --height 32 --ref-rays 16 --cache " + (dir / "cache").string();
    const auto tune = ssaobench("tune --methods hbao,crytek --scenes corner,sphere-on-plane "
                                "--max-evaluations 5 --no-self" +
                                common + " --out " + (dir / "t").string());
    ASSERT_EQ(tune.exit_code, 0) << tune.output;
    std::ifstream in(dir / "t" / "tuned.json");
    const nlohmann::json tuned = nlohmann::json::parse(in);
    const nlohmann::json& hbao =
        tuned.at("methods").at("hbao").at("variants").at("rmse_ao/affine/8").at("folds");
    ASSERT_TRUE(hbao.contains("corner") && hbao.contains("*"));

    const auto sweep =
        ssaobench("sweep --scenes corner,cornell-like --methods hbao --frames 1 "
                  "--limit-samples 0 --oracles none --tuned " +
                  (dir / "t" / "tuned.json").string() + common + " --out " + (dir / "s").string());
    ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
    const auto rows = csv_rows(dir / "s" / "sweep.csv");
    EXPECT_EQ(rows.size(), 4u); // hbao and hbao+tuned on each scene; crytek was not asked for
    EXPECT_TRUE(std::filesystem::exists(dir / "s" / "tuned.json"));
    for (const auto& [scene, fold] : {std::pair{"corner", "corner"}, {"cornell-like", "*"}}) {
        const auto* row = find_row(rows, scene, "hbao+tuned");
        ASSERT_TRUE(row) << scene;
        EXPECT_EQ(row->at("row_kind"), "tuned");
        for (const auto& [key, value] : hbao.at(fold).at("params").items()) {
            EXPECT_NE(row->at("params").find(key + "=" + value.get<std::string>()),
                      std::string::npos)
                << scene << ": " << row->at("params");
        }
        ASSERT_TRUE(find_row(rows, scene, "hbao")) << scene;
    }
    // The same size, samples, seed and reference: the sweep's RMSE of the raw
    // AO is the tune's, at the defaults exactly and tuned within float
    // rounding (the tune applies the calibration on the CPU, the sweep in
    // the shader).
    const double at_defaults = std::stod(find_row(rows, "corner", "hbao")->at("rmse_ao"));
    const double tuned_rmse = std::stod(find_row(rows, "corner", "hbao+tuned")->at("rmse_ao"));
    EXPECT_NEAR(at_defaults, hbao.at("corner").at("rmse_default").get<double>(), 1e-6);
    EXPECT_NEAR(tuned_rmse, hbao.at("corner").at("rmse_held_out").get<double>(), 1e-4);
    EXPECT_GT(std::fabs(tuned_rmse - at_defaults), 1e-3); // the tuned row is another render

    std::ofstream(dir / "bad.json") << "{\"format\": \"something else\"}";
    const auto bad =
        ssaobench("sweep --scenes corner --methods hbao --tuned " + (dir / "bad.json").string() +
                  common + " --out " + (dir / "b").string());
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.output.find("bad.json"), std::string::npos) << bad.output;
}

// Tuned per sample count: rows at N take the fit at N, or at the nearest N
// the tune has (the sweep says so); a test scene's rows take the fit on all
// training scenes; --tuned-variant picks another calibration's fits.
TEST(TunedSweep, RowsTakeTheFitOfTheirSampleCount) {
    TempDir dir;
    const std::string common =
        " --width 32 --height 32 --ref-rays 16 --cache " + (dir / "cache").string();
    const auto tune = ssaobench("tune --methods hbao,crytek --scenes corner,sphere-on-plane "
                                "--test-scenes cornell-like --samples 8,16 "
                                "--calibration affine,offset --max-evaluations 5 --no-self" +
                                common + " --out " + (dir / "t").string());
    ASSERT_EQ(tune.exit_code, 0) << tune.output;
    std::ifstream in(dir / "t" / "tuned.json");
    const nlohmann::json variants =
        nlohmann::json::parse(in).at("methods").at("hbao").at("variants");
    ASSERT_EQ(variants.size(), 4u);
    const nlohmann::json& test = variants.at("rmse_ao/affine/16").at("test");
    ASSERT_TRUE(test.contains("cornell-like"));
    EXPECT_EQ(variants.at("rmse_ao/offset/8").at("folds").at("*").at("params").at("ao_scale"), "1");

    const auto sweep =
        ssaobench("sweep --scenes cornell-like --methods hbao --samples 8,16,32 "
                  "--frames 1 --limit-samples 0 --oracles none --tuned " +
                  (dir / "t" / "tuned.json").string() + common + " --out " + (dir / "s").string());
    ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
    EXPECT_NE(sweep.output.find("hbao+tuned: tuned.json has no fit at some sample counts; the "
                                "nearest is used (32 uses 16)"),
              std::string::npos)
        << sweep.output;
    const auto rows = csv_rows(dir / "s" / "sweep.csv");
    for (const auto& [samples, fit] : {std::pair{"8", "8"}, {"16", "16"}, {"32", "16"}}) {
        const std::map<std::string, std::string>* row = nullptr;
        for (const auto& r : rows) {
            row = r.at("method") == "hbao+tuned" && r.at("samples") == samples ? &r : row;
        }
        ASSERT_TRUE(row) << samples;
        const nlohmann::json& params =
            variants.at(std::string("rmse_ao/affine/") + fit).at("folds").at("*").at("params");
        for (const auto& [key, value] : params.items()) {
            EXPECT_NE(row->at("params").find(key + "=" + value.get<std::string>()),
                      std::string::npos)
                << samples << ": " << row->at("params");
        }
    }
    // The report's fair comparison: held out and test, under each variant, by N.
    ASSERT_EQ(ssaobench("analyze " + (dir / "s").string()).exit_code, 0);
    const auto report = test::run_command("MPLBACKEND=Agg /usr/bin/python3 " SSAOBENCH_SOURCE_DIR
                                          "/scripts/report.py --samples 16 " +
                                          (dir / "s").string());
    ASSERT_EQ(report.exit_code, 0) << report.output;
    const std::string md = test::read_text(dir / "s" / "report.md");
    for (const char* text :
         {"A fair comparison: defaults against tuned", "**rmse_ao/affine at 16 samples**",
          "tuned, test [95%]", "| rmse_ao/affine | rmse_ao/offset |", "fitted at each sample count",
          "rmse_ao/offset: ranked on the training folds"}) {
        EXPECT_NE(md.find(text), std::string::npos) << text;
    }
    EXPECT_TRUE(std::filesystem::exists(dir / "s" / "plots" / "tuned_folds_vs_test.png"));

    const auto offset = ssaobench(
        "sweep --scenes cornell-like --methods hbao --samples 8 --frames 1 --limit-samples 0 "
        "--oracles none --tuned-variant rmse_ao/offset --tuned " +
        (dir / "t" / "tuned.json").string() + common + " --out " + (dir / "o").string());
    ASSERT_EQ(offset.exit_code, 0) << offset.output;
    const auto offset_rows = csv_rows(dir / "o" / "sweep.csv");
    const auto* row = find_row(offset_rows, "cornell-like", "hbao+tuned");
    ASSERT_TRUE(row);
    for (const auto& [key, value] :
         variants.at("rmse_ao/offset/8").at("folds").at("*").at("params").items()) {
        EXPECT_NE(row->at("params").find(key + "=" + value.get<std::string>()), std::string::npos)
            << row->at("params");
    }
    const auto missing = ssaobench(
        "sweep --scenes cornell-like --methods hbao --samples 8 --tuned-variant ssim_shaded/affine "
        "--tuned " +
        (dir / "t" / "tuned.json").string() + common + " --out " + (dir / "m").string());
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.output.find("no fit of variant ssim_shaded/affine"), std::string::npos)
        << missing.output;
}

} // namespace
} // namespace ssao
