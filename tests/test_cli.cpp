// The command line: exit codes, clear errors, no output left behind, cache.
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <sys/wait.h>

#include "renderers/ssao/registry.h"
#include "tests/run_ssaobench.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

using test::CommandResult;
using test::ssaobench;
using test::TempDir;
using test::write_text;

const char* kSmall = " --width 16 --height 16 --rays 16 --batches 8 --no-cache";

void expect_bad_input(const TempDir& dir, const std::string& args, const std::string& fragment) {
    const std::filesystem::path out = dir / "out.exr";
    const CommandResult r = ssaobench("reference " + args + kSmall + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
    }
}

TEST(Cli, HelpOnEveryCommand) {
    for (const char* cmd : {"--help", "scenes --help", "reference --help", "oracle --help",
                            "render --help", "methods --help", "compare --help", "tune --help"}) {
        const CommandResult r = ssaobench(cmd);
        EXPECT_EQ(r.exit_code, 0) << cmd;
        EXPECT_NE(r.output.find("Usage"), std::string::npos) << cmd;
    }
    EXPECT_EQ(ssaobench("no-such-command").exit_code, 2);
    EXPECT_EQ(ssaobench("reference").exit_code, 2); // --scene and --out are required
}

TEST(Cli, ScenesListsBuiltinsWithTriangleCounts) {
    const CommandResult r = ssaobench("scenes");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("sphere-on-plane"), std::string::npos);
    EXPECT_NE(r.output.find("20482"), std::string::npos); // 20480 sphere + 2 plane triangles
}

TEST(Cli, ScenesShowsGroupsAndKeepsTheOrientationSuiteOutOfTheWorkload) {
    const CommandResult r = ssaobench("scenes");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("orientation-plane          orientation"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("hard-degenerate            hard"), std::string::npos);
    EXPECT_NE(r.output.find("(2 degenerate triangles dropped on load)"), std::string::npos);
    const CommandResult names = ssaobench("scenes --builtin-names");
    EXPECT_EQ(names.exit_code, 0);
    EXPECT_NE(names.output.find("hard-degenerate\n"), std::string::npos);
    EXPECT_EQ(names.output.find("orientation-"), std::string::npos) << names.output;
}

TEST(Cli, ScenesCardsMustBeAFolderAndACardPathListsThatCard) {
    TempDir dir;
    write_text(dir / "one.json",
               R"({"name": "one-card", "builtin": "plane", "ao_radius": 1,
        "views": [{"eye": [0, 3, 6], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.05, "far": 100}]})");
    for (const std::string& bad : {(dir / "one.json").string(), (dir / "missing").string()}) {
        const CommandResult r = ssaobench("scenes --cards " + bad);
        EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
        EXPECT_NE(r.output.find("--cards " + bad), std::string::npos) << r.output;
    }
    const CommandResult one = ssaobench("scenes " + (dir / "one.json").string());
    EXPECT_EQ(one.exit_code, 0) << one.output;
    EXPECT_NE(one.output.find("one-card"), std::string::npos);
    EXPECT_EQ(one.output.find("sphere-on-plane"), std::string::npos) << "listed the built-ins";
    const CommandResult absent = ssaobench("scenes " + (dir / "absent.json").string());
    EXPECT_EQ(absent.exit_code, 2);
    EXPECT_NE(absent.output.find("absent.json"), std::string::npos);
}

// --scene-root (else $SSAOBENCH_SCENES) is where a card's "scenes:" model is
// found; a card whose model is absent there says how to get it, and
// reproduce names at its start the cards it skips.
TEST(Cli, SceneRootFindsScenesModelsAndAbsentOnesSayHowToGetThem) {
    TempDir root;
    TempDir empty;
    std::filesystem::create_directories(root / "toy");
    write_text(root / "toy" / "toy.obj", "v 0 0 0\nv 1 0 0\nv 0 0 -1\nf 1 2 3\n");
    write_text(root / "toy.json",
               R"({"name": "toy-card", "model": "scenes:toy/toy.obj", "ao_radius": 1,
        "views": [{"eye": [0, 3, 6], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.05, "far": 100}]})");
    const std::string card = (root / "toy.json").string();
    for (const std::string& args : {"scenes " + card + " --scene-root " + root.path().string(),
                                    "SSAOBENCH_SCENES=" + root.path().string() + " " +
                                        SSAOBENCH_BINARY + " scenes " + card}) {
        const CommandResult r =
            args.starts_with("scenes") ? ssaobench(args) : test::run_command(args);
        EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("toy-card"), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("unavailable"), std::string::npos) << args << "\n" << r.output;
    }
    const CommandResult absent =
        ssaobench("scenes " + card + " --scene-root " + empty.path().string());
    EXPECT_NE(absent.output.find("unavailable"), std::string::npos) << absent.output;
    EXPECT_NE(absent.output.find("absent from the scene root " + empty.path().string()),
              std::string::npos)
        << absent.output;
    // The project's cards: sibenik can be fetched, the converted bunny cannot.
    const CommandResult reproduce =
        ssaobench("reproduce --samples 0 --scene-root " + empty.path().string() + " --out " +
                  (empty / "out").string());
    EXPECT_EQ(reproduce.exit_code, 2) << reproduce.output; // --samples 0, after the listing
    EXPECT_NE(reproduce.output.find("reproduce: skipping sibenik"), std::string::npos)
        << reproduce.output;
    EXPECT_NE(reproduce.output.find("scripts/scenes.py fetch --root '" + empty.path().string() +
                                    "' sibenik"),
              std::string::npos)
        << reproduce.output;
    EXPECT_NE(reproduce.output.find("reproduce: skipping bunny"), std::string::npos);
    EXPECT_NE(reproduce.output.find("no download reproduces"), std::string::npos);
    EXPECT_NE(reproduce.output.find("card(s) skipped"), std::string::npos);
}

TEST(Cli, ReferenceAndRenderReportDroppedTrianglesAndPreviewsSayTheyAreSrgb) {
    TempDir dir;
    const std::string note = "scene 'hard-degenerate': dropped 2 degenerate (zero-area) triangles";
    const CommandResult ref = ssaobench("reference --scene hard-degenerate" + std::string(kSmall) +
                                        " --out " + (dir / "r.exr").string());
    EXPECT_EQ(ref.exit_code, 0) << ref.output;
    EXPECT_NE(ref.output.find(note), std::string::npos) << ref.output;
    // The preview says in its metadata that it is sRGB-encoded.
    std::ifstream png(dir / "r.png", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(png)),
                            std::istreambuf_iterator<char>());
    EXPECT_NE(bytes.find(std::string("tEXtDescription\0", 16)), std::string::npos);
    EXPECT_NE(bytes.find("sRGB transfer curve"), std::string::npos);
    const CommandResult render =
        ssaobench("render --scene hard-degenerate --method mis --samples 2 --width 16 --height 16 "
                  "--frames 1 --out " +
                  (dir / "g").string());
    if (render.output.find("no OpenGL") == std::string::npos) {
        EXPECT_EQ(render.exit_code, 0) << render.output;
        EXPECT_NE(render.output.find(note), std::string::npos) << render.output;
    }
}

TEST(Cli, OracleIsCachedLikeAReferenceAndBadKindOrThicknessExitsTwo) {
    TempDir dir;
    const std::string common = "oracle --scene corner --width 24 --height 16 --rays 16 --batches 8 "
                               "--cache " +
                               (dir / "cache").string();
    const CommandResult first =
        ssaobench(common + " --kind thick --thickness 0.5,2 --out " + (dir / "a.exr").string());
    ASSERT_EQ(first.exit_code, 0) << first.output;
    const CommandResult again =
        ssaobench(common + " --kind thick --thickness 0.5,2 --out " + (dir / "b.exr").string());
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find("cache hit"), std::string::npos) << again.output;
    for (const char* t : {"t0.5", "t2"}) {
        const auto a = dir / ("a-" + std::string(t) + ".exr");
        const auto b = dir / ("b-" + std::string(t) + ".exr");
        ASSERT_TRUE(std::filesystem::exists(a)) << a;
        EXPECT_EQ(std::filesystem::file_size(a), std::filesystem::file_size(b));
        EXPECT_TRUE(std::filesystem::exists(dir / ("a-" + std::string(t) + ".png")));
    }
    for (const auto& [args, fragment] : std::vector<std::pair<std::string, std::string>>{
             {"--kind horizon", "horizon"},
             {"--kind thick --thickness 0", "--thickness 0"},
             {"--kind thick --thickness -1", "--thickness -1"},
             {"--kind onscreen --thickness 0.5", "takes no thickness"}}) {
        const CommandResult r =
            ssaobench(common + " " + args + " --out " + (dir / "c.exr").string());
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
        EXPECT_FALSE(std::filesystem::exists(dir / "c.exr")) << args;
    }
}

TEST(Cli, BadInputIsAClearErrorWithExitCodeTwo) {
    TempDir dir;
    expect_bad_input(dir, "--scene " + (dir / "absent.json").string(), "absent.json");
    write_text(dir / "malformed.json", "{\"name\": \"x\", ");
    expect_bad_input(dir, "--scene " + (dir / "malformed.json").string(), "not valid JSON");
    write_text(dir / "unknown.json",
               R"({"name": "u", "builtin": "plane", "ao_radius": 1, "colour": 1,
        "views": [{"eye": [0, 3, 6], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.05, "far": 100}]})");
    expect_bad_input(dir, "--scene " + (dir / "unknown.json").string(), "colour");
    write_text(dir / "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
    write_text(dir / "nan.json", R"({"name": "n", "model": "nan.obj", "ao_radius": 1,
        "views": [{"eye": [0, 3, 6], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.05, "far": 100}]})");
    expect_bad_input(dir, "--scene " + (dir / "nan.json").string(), "nan.obj");
    write_text(dir / "missing-model.json", R"({"name": "m", "model": "gone.glb", "ao_radius": 1,
        "views": [{"eye": [0, 3, 6], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.05, "far": 100}]})");
    expect_bad_input(dir, "--scene " + (dir / "missing-model.json").string(), "gone.glb");
    expect_bad_input(dir, "--scene plane --radius 0", "radius");
    expect_bad_input(dir, "--scene plane --radius -1", "radius");
    expect_bad_input(dir, "--scene plane --rays 0", "rays");
    expect_bad_input(dir, "--scene plane --view 7", "view");
    expect_bad_input(dir, "--scene no-such-scene", "unknown scene");
    expect_bad_input(dir, "--scene plane --normal bent", "--normal bent");
    // Found by trying what a hostile but fair user would (results/reliability/).
    expect_bad_input(dir, "--scene " + dir.path().string(), "a folder, not a scene card");
    write_text(dir / "overflow.json", R"({"name": "o", "builtin": "plane", "ao_radius": 1e999,
        "views": [{"eye": [0, 3, 6], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.05, "far": 100}]})");
    expect_bad_input(dir, "--scene " + (dir / "overflow.json").string(), "number overflow");
    expect_bad_input(dir, "--scene plane --seed -1", "--seed");
    expect_bad_input(dir, "--scene plane --threads -2", "--threads");
}

// The workflow's shards: listed in order, one per line; a shard that is not
// the sweep's, or a malformed key, exits 2 naming it, before any work.
TEST(Cli, SweepListsItsShardsAndRefusesOneItDoesNotHave) {
    TempDir dir;
    const std::string sweep =
        "sweep --scenes corner,plane --methods hbao,mis --samples 8 --out " + (dir / "s").string();
    const CommandResult list = ssaobench(sweep + " --list-shards");
    ASSERT_EQ(list.exit_code, 0) << list.output;
    const std::vector<std::string> expected = {"corner:0:1:references", "corner:0:1:oracles",
                                               "corner:0:1:hbao", "corner:0:1:mis"};
    std::size_t at = 0;
    for (const std::string& key : expected) {
        at = list.output.find("\"shard\":\"" + key + "\"", at);
        EXPECT_NE(at, std::string::npos) << key << " in order in:\n" << list.output;
    }
    EXPECT_EQ(std::count(list.output.begin(), list.output.end(), '\n'), 8); // 2 scenes x 4
    for (const char* bad : {"corner:0:1:gtao", "corner:9:1:hbao", "corner:0", "corner:0:x:hbao",
                            "corner:0:1:references"}) { // the last needs --references-only
        const CommandResult r = ssaobench(sweep + " --shard " + bad);
        EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
        EXPECT_NE(r.output.find(std::string("--shard ") + bad), std::string::npos) << r.output;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "s" / "renders.csv"));
}

// check: tolerances must be numbers >= 0, and a baseline figure that is not
// a number is an error naming the file, row and column (it was read as 0).
TEST(Cli, CheckRefusesBadTolerancesAndBaselineFigures) {
    TempDir dir;
    const std::string sweep = "sweep --scenes corner --methods hbao --samples 8 --width 16 "
                              "--height 16 --ref-rays 16 --frames 1 --limit-samples 0 "
                              "--oracles none --metrics rmse --cache " +
                              (dir / "cache").string() + " --out " + (dir / "s").string();
    ASSERT_EQ(ssaobench(sweep).exit_code, 0);
    const std::string base = (dir / "base.csv").string();
    ASSERT_EQ(ssaobench("check --update --baseline " + base + " " + (dir / "s").string()).exit_code,
              0);
    const CommandResult nowhere =
        ssaobench("check --update --baseline " + (dir / "gone" / "b.csv").string() + " " +
                  (dir / "s").string());
    EXPECT_EQ(nowhere.exit_code, 2) << nowhere.output; // was "cannot write (disk full?)"
    EXPECT_NE(nowhere.output.find("does not exist"), std::string::npos) << nowhere.output;
    const std::string check = "check --baseline " + base + " " + (dir / "s").string();
    EXPECT_EQ(ssaobench(check).exit_code, 0);
    for (const char* bad : {" --abs-tolerance -1", " --rel-tolerance nan"}) {
        const CommandResult r = ssaobench(check + bad);
        EXPECT_EQ(r.exit_code, 2) << bad << r.output;
    }
    // A baseline from before the accumulate column (read as 1), with a word
    // where a figure should be.
    write_text(dir / "base.csv",
               "scene,view,method,params,samples,seed,radius_scale,rmse_ao,rmse_ao_blurred,"
               "rmse_shaded,rmse_shaded_blurred\ncorner,0,hbao,,8,0,1,abc,0.1,0.1,0.1\n");
    const CommandResult r = ssaobench(check);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("column rmse_ao: 'abc' is not an RMSE"), std::string::npos) << r.output;
}

TEST(Cli, RenderBadInputIsAClearErrorWithExitCodeTwo) {
    TempDir dir;
    const std::string out = " --width 16 --height 16 --frames 1 --out " + (dir / "r").string();
    for (const auto& [args, fragment] : std::vector<std::pair<std::string, std::string>>{
             {"--scene plane --method nope --samples 16", "valid: crytek"},
             {"--scene plane --method mis --samples 0", "--samples 0"},
             {"--scene plane --method mis --samples 100000", "--samples 100000"},
             {"--scene plane --method mis --samples 16 --gl vulkan", "--gl vulkan"},
             {"--scene plane --method mis --samples 16 --param colour=red", "colour"},
             {"--scene plane --method mis --samples 16 --blur maybe", "--blur"},
             {"--scene plane --method mis --samples 16 --warmup-frames -1",
              "--warmup-frames -1"}}) {
        const CommandResult r = ssaobench("render " + args + out);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
        EXPECT_FALSE(std::filesystem::exists(dir / "r")) << args;
    }
}

TEST(Cli, MethodsListsTheRegistry) {
    const CommandResult r = ssaobench("methods");
    EXPECT_EQ(r.exit_code, 0);
    ASSERT_GE(ssao_methods().size(), 14u);
    for (const SsaoMethod& m : ssao_methods()) {
        EXPECT_NE(r.output.find(m.name + "\n"), std::string::npos) << m.name;
    }
}

TEST(Cli, ReferenceWritesExrAndPreviewAndCacheHitReturnsTheSameFile) {
    TempDir dir;
    const std::string common = "reference --scene corner --width 24 --height 16 --rays 16 "
                               "--batches 8 --cache " +
                               (dir / "cache").string();
    const CommandResult first = ssaobench(common + " --out " + (dir / "a.exr").string());
    ASSERT_EQ(first.exit_code, 0) << first.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "a.png"));
    const CommandResult second = ssaobench(common + " --out " + (dir / "b.exr").string());
    ASSERT_EQ(second.exit_code, 0) << second.output;
    EXPECT_NE(second.output.find("cache hit"), std::string::npos) << second.output;
    std::ifstream a(dir / "a.exr", std::ios::binary);
    std::ifstream b(dir / "b.exr", std::ios::binary);
    const std::string bytes_a((std::istreambuf_iterator<char>(a)), {});
    const std::string bytes_b((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(bytes_a.empty());
    EXPECT_EQ(bytes_a, bytes_b);
    const ImageChannels img = read_exr(dir / "a.exr");
    EXPECT_EQ(img.width, 24);
    EXPECT_EQ(img.height, 16);
    for (const char* ch :
         {"AO", "AO_se", "AO_uniform", "AO_uniform_se", "depth", "mask", "Ng.X", "Ns.Y", "P.Z"}) {
        EXPECT_TRUE(img.channels.count(ch)) << ch;
    }
    for (const char* attr : {"embree.version", "cpu.model", "cpu.isa", "reference.rays",
                             "reference.seed", "scene.card"}) {
        EXPECT_TRUE(img.attributes.count(attr)) << attr;
    }
    // A different seed is a different cache entry.
    const CommandResult third = ssaobench(common + " --seed 3 --out " + (dir / "c.exr").string());
    EXPECT_EQ(third.output.find("cache hit"), std::string::npos) << third.output;
    // An entry replaced by another valid EXR (the seed-3 one) is not trusted:
    // its stored key differs, so it is rendered again, as before.
    std::vector<std::filesystem::path> entries;
    for (const auto& e : std::filesystem::directory_iterator(dir / "cache" / "references")) {
        entries.push_back(e.path());
    }
    ASSERT_EQ(entries.size(), 2u);
    const std::filesystem::path seed0 =
        read_exr(entries[0]).attributes.at("reference.seed") == "0" ? entries[0] : entries[1];
    const std::filesystem::path seed3 = seed0 == entries[0] ? entries[1] : entries[0];
    std::filesystem::copy_file(seed3, seed0, std::filesystem::copy_options::overwrite_existing);
    const CommandResult replaced = ssaobench(common + " --out " + (dir / "d.exr").string());
    ASSERT_EQ(replaced.exit_code, 0) << replaced.output;
    EXPECT_NE(replaced.output.find("rendering it again"), std::string::npos) << replaced.output;
    EXPECT_EQ(read_exr(dir / "d.exr").channel("AO"), img.channel("AO"));
}

} // namespace
} // namespace ssao

namespace ssao {
namespace {

// Every command that `ssaobench --help` lists has its section in
// docs/commands.md ("## `NAME`"), so that a new command cannot land
// undocumented.
TEST(Cli, EveryCommandIsDocumented) {
    const auto help = test::ssaobench("--help");
    ASSERT_EQ(help.exit_code, 0) << help.output;
    std::ifstream in(std::filesystem::path(SSAOBENCH_SOURCE_DIR) / "docs" / "commands.md");
    const std::string docs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(docs.empty()) << "docs/commands.md is missing";
    std::istringstream lines(help.output.substr(help.output.find("Subcommands:")));
    std::string line;
    std::getline(lines, line); // the heading
    int commands = 0;
    while (std::getline(lines, line)) {
        std::istringstream words(line);
        std::string name;
        if (!(words >> name) || line.rfind("  ", 0) != 0 || line[2] == ' ') {
            continue; // a wrapped description
        }
        ++commands;
        EXPECT_NE(docs.find("## `" + name + "`"), std::string::npos)
            << name << " has no section in docs/commands.md";
    }
    EXPECT_GE(commands, 14);
}

// Every column of a sweep.csv, as a user's sweep writes it, has its entry in
// docs/sweep-columns.md.
TEST(Docs, EverySweepColumnIsDocumented) {
    TempDir dir;
    const auto sweep = ssaobench("sweep --scenes plane --methods crytek --samples 1 --width 8 "
                                 "--height 8 --ref-rays 16 --frames 1 --limit-samples 0 --oracles "
                                 "none --cache " +
                                 (dir / "cache").string() + " --out " + (dir / "s").string());
    ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
    std::ifstream csv(dir / "s" / "sweep.csv");
    std::string header;
    std::getline(csv, header);
    std::ifstream in(std::filesystem::path(SSAOBENCH_SOURCE_DIR) / "docs" / "sweep-columns.md");
    const std::string docs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(docs.empty()) << "docs/sweep-columns.md is missing";
    std::istringstream columns(header);
    int count = 0;
    for (std::string column; std::getline(columns, column, ',');) {
        ++count;
        EXPECT_NE(docs.find("`" + column + "`"), std::string::npos)
            << column << " has no entry in docs/sweep-columns.md";
    }
    EXPECT_GT(count, 60);
}

} // namespace
} // namespace ssao
