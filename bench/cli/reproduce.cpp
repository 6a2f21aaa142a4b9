// `ssaobench reproduce` runs the paper's experiments on the scenes it can
// find (the built-ins always, the shared scenes' cards when their models are
// present): one sweep of every method and every oracle, one of mittring at 128 samples for
// Table 2 and, for the full run, the second parameter sets and the erratum's
// plane (run_full_extras); then the analysis (analyze.h) and scripts/report.py, which writes
// DIR/report.md and DIR/report.html. `ssaobench analyze DIR` runs the
// analysis alone.
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include "bench/analysis/analyze.h"
#include "bench/cli/commands.h"
#include "bench/cli/method_options.h"
#include "bench/sweep/run.h"
#include "common/atomic_file.h"
#include "common/stage_profile.h"
#include "reference/reference_cache.h"
#include "reference/system_info.h"
#include "scenes/builtin/builtin_scenes.h"
#include "scenes/scene_library.h"

namespace ssao {

namespace {

struct ReproduceOptions {
    MethodSources method_sources; // swept beside the built-ins
    bool quick = false;
    std::vector<std::string> scenes; // default: the built-ins, and the cards whose models exist
    std::vector<int> samples;        // default: 16 to 256 (quick: 16, 24, 32)
    std::optional<int> size;         // default: the cards' (quick: 256)
    std::string gl = "auto";
    std::string keep_maps = "report";
    int warmup_frames = RenderSettings{}.warmup_frames;
    std::string tuned; // tuned.json of ssaobench tune
    std::string cache_dir = default_cache_dir().string();
    std::string cards_dir = default_cards_dir().string();
    std::string scene_root = default_scene_root().string();
    std::string out;
};

#ifndef SSAOBENCH_SOURCE_DIR
#define SSAOBENCH_SOURCE_DIR "."
#endif

// What the analysis and the report were made from: sweep.csv, references.csv,
// the report's scripts and the code version. A rerun with nothing new to
// render finds the same fingerprint and skips them (they take most of its
// time). A stamp of this process's own making, so std::hash serves.
std::string analysis_fingerprint(const std::filesystem::path& dir,
                                 const std::filesystem::path& scripts) {
    std::string text = code_version();
    for (const std::filesystem::path& file :
         {dir / "sweep.csv", dir / "references.csv", dir / "tuned.json", scripts / "report.py",
          scripts / "report_verdicts.py", scripts / "report_viewer.py", scripts / "report_tuned.py",
          scripts / "report_layers.py", scripts / "report_teaser.py", scripts / "plot_sweep.py",
          scripts / "viewer.html", scripts / "paper_numbers.json"}) {
        text += "|" + read_file_text(file);
    }
    return std::to_string(std::hash<std::string>{}(text));
}

// The scenes of a reproduce without --scenes: the built-ins, and for the full
// run every card whose model is present. The others are named at the start,
// each with how to get its model (scenes/manifest.json).
std::vector<std::string> default_scenes(const ReproduceOptions& o, const std::string& cards_dir) {
    std::vector<std::string> scenes;
    for (const BuiltinScene* b : workload_builtin_scenes()) {
        scenes.push_back(b->name);
    }
    if (o.quick) {
        return scenes;
    }
    int skipped = 0;
    for (const auto& path : list_cards(cards_dir)) {
        const SceneCard card = read_scene_card(path, o.scene_root);
        std::error_code ec;
        if (!card.model || std::filesystem::exists(*card.model, ec)) {
            scenes.push_back(path.string());
            continue;
        }
        const std::string advice = absent_model_advice(card);
        std::cout << "reproduce: skipping " << card.name << " (" << card.model->string()
                  << " is absent)" << (advice.empty() ? "" : ": " + advice) << "\n";
        ++skipped;
    }
    if (skipped > 0) {
        std::cout << "reproduce: " << skipped << " card(s) skipped: their models are absent from "
                  << "the scene root " << o.scene_root
                  << " (--scene-root DIR, else $SSAOBENCH_SCENES, else ../shared/scenes); "
                  << "`scripts/scenes.py check --root '" << o.scene_root
                  << "'` lists what it holds\n";
    }
    return scenes;
}

SweepOptions reproduce_sweep(const ReproduceOptions& o) {
    SweepOptions s;
    s.out = o.out;
    s.gl = o.gl;
    s.keep_maps = o.keep_maps;
    s.warmup_frames = o.warmup_frames;
    s.cache_dir = o.cache_dir;
    s.cards_dir = o.cards_dir;
    s.scene_root = o.scene_root;
    s.scenes = o.scenes.empty() ? default_scenes(o, s.cards_dir) : o.scenes;
    s.samples = !o.samples.empty() ? o.samples
                : o.quick          ? std::vector<int>{16, 24, 32}
                                   : std::vector<int>{16, 24, 32, 64, 128, 256};
    if (o.size || o.quick) {
        s.width = s.height = o.size.value_or(256);
    }
    s.frames = o.quick ? 3 : 5;
    s.views = o.quick ? 1 : 8; // the full run: every view the cards have (at most 8)
    // The full run has every oracle, so the report's error budget and its
    // section on depth layers (report_layers.py) come from the same run as
    // the leaderboard; the quick run keeps the sweep's three.
    if (!o.quick) {
        s.oracles = {"onscreen", "two-layer", "backface", "heightfield", "thick"};
    }
    s.tuned = o.tuned;
    s.method_files = o.method_sources.files;
    s.method_dirs = o.method_sources.dirs;
    return s;
}

// The full run's second parameter sets: the bitmask methods with sectors
// weighted by their projected cosine estimate the reference's cosine-weighted
// AO (under constant thickness), where the source's uniform sectors do not.
const std::vector<std::string> kSecondParameterSets = {
    "vbao.weight=cos", "vbao-backface.weight=cos", "vbao-two-layer.weight=cos"};

// The full run's extra sweeps into the same folder: the second parameter sets
// at every sample count, and the reading notes' erratum (the printed MIS on
// the unoccluded plane, 1024 samples over 8 seeds). The views' oracles are
// the first sweep's, so only the plane's are new.
void run_full_extras(SweepOptions s) {
    s.tuned.clear();
    s.methods.clear();
    for (const std::string& set : kSecondParameterSets) {
        s.methods.push_back(set.substr(0, set.find('.')));
    }
    s.params = kSecondParameterSets;
    run_sweep(s);
    s.scenes = {"plane"};
    s.methods = {"mis-paper", "mis"};
    s.params.clear();
    s.samples = {1024};
    s.seeds = 8;
    run_sweep(s);
}

void run_reproduce(const ReproduceOptions& o) {
    // The plan is made once: making it reads every card and names the
    // skipped ones, which the later sweeps would repeat.
    const SweepOptions plan = reproduce_sweep(o);
    run_sweep(plan);
    // Table 2 and Fig. 9 compare mis at 16 samples with mittring at 128.
    SweepOptions s = plan;
    s.tuned.clear();
    s.methods = {"mittring"};
    s.samples = {128};
    run_sweep(s);
    if (!o.quick) {
        run_full_extras(plan);
    }
    const std::filesystem::path out(o.out);
    const std::filesystem::path stamp = out / "analysis" / "made_from.txt";
    const std::filesystem::path scripts = std::filesystem::path(SSAOBENCH_SOURCE_DIR) / "scripts";
    const std::string fingerprint = analysis_fingerprint(out, scripts);
    if (std::filesystem::exists(out / "report.html") &&
        read_file_text(stamp) == fingerprint + "\n") {
        std::cout << "reproduce: nothing new since the last report: "
                  << (out / "report.html").string() << "\n";
        return;
    }
    std::filesystem::remove(stamp); // until the report below is written
    profile::Sequence stage("analyze");
    analyze_sweep(o.out);
    stage.next("report (scripts/report.py)");
    const std::string report = "MPLBACKEND=Agg /usr/bin/python3 '" +
                               (scripts / "report.py").string() + "' '" + o.out + "' --samples 24";
    std::cout.flush();
    if (std::system(report.c_str()) != 0) {
        throw std::runtime_error("the report failed; it needs Debian's python3-matplotlib. Run: " +
                                 report);
    }
    stage.stop();
    write_text_atomically(stamp, fingerprint + "\n");
    std::cout << "reproduce: " << (std::filesystem::path(o.out) / "report.html").string() << "\n";
}

} // namespace

Subcommand add_reproduce_command(CLI::App& app) {
    auto o = std::make_shared<ReproduceOptions>();
    CLI::App* sub = app.add_subcommand(
        "reproduce", "Sweep every method over the scenes it can find and write DIR/report.html and "
                     "DIR/report.md with the paper's figures and tables");
    add_method_source_options(sub, o->method_sources);
    sub->add_flag("--quick", o->quick,
                  "Built-in scenes only, 16/24/32 samples at 256 x 256 (a few minutes)");
    sub->add_option("--scenes", o->scenes, "Scenes (default: built-ins and the present cards)")
        ->delimiter(',');
    sub->add_option("--samples", o->samples, "Sample counts (default by mode)")->delimiter(',');
    sub->add_option("--size", o->size, "Image width and height (default by mode)");
    sub->add_option("--gl", o->gl, "GL platform: auto, egl or osmesa")->capture_default_str();
    sub->add_option("--keep-maps", o->keep_maps,
                    "Pictures kept per row, as for sweep: all, report or none")
        ->capture_default_str();
    sub->add_option("--warmup-frames", o->warmup_frames,
                    "Untimed frames before each row's timed ones, as for sweep")
        ->capture_default_str();
    sub->add_option("--tuned", o->tuned,
                    "tuned.json of ssaobench tune: the tuned methods beside the defaults "
                    "(sweep --tuned) and the report's section on them");
    sub->add_option("--cache", o->cache_dir, "Reference cache folder")->capture_default_str();
    sub->add_option("--cards", o->cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_option("--scene-root", o->scene_root, kSceneRootHelp)->capture_default_str();
    sub->add_option("--out", o->out, "Output folder")->required();
    return {sub, [o] { run_reproduce(*o); }};
}

} // namespace ssao
