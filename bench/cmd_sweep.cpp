// `ssaobench sweep` renders (or takes from the cache) each reference, renders
// each method at each sample count, scores it, and appends one CSV row per
// (scene, view, method, samples, seed, radius scale) as soon as it is done;
// the same command resumes an interrupted sweep. It splits in two for GPU
// runs: `sweep --render-only` (the renderer-only build, with the reference
// files) and `ssaobench score DIR` (anywhere), which together give the same
// sweep.csv as one sweep.
#include <algorithm>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/commands.h"
#include "bench/render_outputs.h"
#include "bench/sweep.h"
#include "bench/sweep_folder.h"
#include "common/error.h"
#include "common/stage_profile.h"
#include "reference/reference_cache.h"
#include "scenes/scene_library.h"
#ifndef SSAOBENCH_RENDERER_ONLY
#include "bench/reference_source.h"
#include "bench/sweep_score.h"
#endif

namespace ssao {

namespace {

#ifndef SSAOBENCH_RENDERER_ONLY
// References traced with Embree (through the cache); one BVH per scene. With
// both depth-buffer oracles in the sweep, they are marched together.
class TracedReferences : public ReferenceProvider {
  public:
    explicit TracedReferences(const SweepOptions& o) : cache_dir_(o.cache_dir) {
        const auto has = [&](const char* name) {
            return std::find(o.oracles.begin(), o.oracles.end(), name) != o.oracles.end();
        };
        if (has("heightfield") && has("thick")) {
            paired_thickness_ = o.thicknesses;
        }
    }
    void begin_scene(const SceneCard& card, const Scene& scene) override {
        card_ = &card;
        scene_ = &scene;
        source_.reset();
    }
    ImageChannels get(const ReferenceSettings& settings, const View& view) override {
        const profile::Scope stage("references: trace or read the cache");
        return source(settings).get(view).image;
    }
    std::vector<ImageChannels> oracle(const ReferenceSettings& settings, const View& view,
                                      const std::string& name,
                                      const std::vector<double>& thickness) override {
        const profile::Scope stage("oracles: trace or read the cache");
        std::vector<ImageChannels> out;
        for (ReferenceSource::Result& r : source(settings).get_oracle(view, name, thickness)) {
            out.push_back(std::move(r.image));
        }
        return out;
    }

  private:
    ReferenceSource& source(const ReferenceSettings& settings) {
        if (!source_ || !(settings_ == settings)) {
            source_ = std::make_unique<ReferenceSource>(*card_, *scene_, settings, cache_dir_, 0);
            if (paired_thickness_) {
                source_->pair_depth_marches(*paired_thickness_);
            }
            settings_ = settings;
        }
        return *source_;
    }

    std::string cache_dir_;
    std::optional<std::vector<double>> paired_thickness_;
    const SceneCard* card_ = nullptr;
    const Scene* scene_ = nullptr;
    ReferenceSettings settings_;
    std::unique_ptr<ReferenceSource> source_;
};
#endif

} // namespace

void run_sweep(SweepOptions o) {
    const SweepPlan plan = plan_sweep(o); // before anything is written
    if (o.list_shards) {
        for (const SweepShard& s : list_shards(o, plan)) {
            std::cout << nlohmann::json{{"shard", s.key()},
                                        {"folder", s.folder()},
                                        {"scene", s.scene},
                                        {"view", s.view},
                                        {"radius_scale", s.radius_scale},
                                        {"part", s.part}}
                             .dump()
                      << "\n";
        }
        return;
    }
    const FolderLock lock(o.out);
    check_manifest(o);
    // Before anything is scored or rendered: a row whose files are gone is done again.
    drop_rows_without_files(o.out, std::filesystem::path(o.out) / "renders.csv", renders_columns());
    CachedReferences cached(o.cache_dir);
#ifdef SSAOBENCH_RENDERER_ONLY
    if (!o.render_only) {
        throw InputError("this is the renderer-only build: add --render-only, then score the "
                         "folder with the full build (ssaobench score DIR)");
    }
    render_sweep(o, plan, cached, {});
#else
    TracedReferences traced(o);
    if (o.render_only || o.references_only) {
        render_sweep(o, plan, o.render_only ? static_cast<ReferenceProvider&>(cached) : traced, {});
        return;
    }
    std::filesystem::create_directories(o.out);
    drop_rows_without_files(o.out, std::filesystem::path(o.out) / "sweep.csv", sweep_columns());
    SweepScorer scorer(o.out, o.metrics,
                       parse_pictures(o.keep_maps, "--keep-maps") == Pictures::All);
    if (std::filesystem::exists(std::filesystem::path(o.out) / "renders.csv")) {
        scorer.score_pending(); // rows rendered before an interruption
    }
    try {
        render_sweep(
            o, plan, traced,
            [&](const std::vector<std::string>& row, std::shared_ptr<const ImageChannels> image) {
                scorer.score(row, std::move(image));
            });
    } catch (...) {
        // The rows rendered before the error are scored; the error is the
        // one reported (a row that then fails to score is left to a rerun).
        try {
            scorer.flush();
        } catch (...) {
        }
        throw;
    }
    scorer.flush();
    std::cout << "sweep: " << scorer.new_rows() << " new rows, " << scorer.rows() << " in "
              << (std::filesystem::path(o.out) / "sweep.csv").string() << "\n";
#endif
}

Subcommand add_sweep_command(CLI::App& app) {
    auto o = std::make_shared<SweepOptions>();
    o->cache_dir = default_cache_dir().string();
    o->cards_dir = default_cards_dir().string();
    CLI::App* sub =
        app.add_subcommand("sweep", "Render and score every method at every sample "
                                    "count; one CSV row each; resumes where it stopped");
    sub->add_option("--scenes", o->scenes, "Scenes (built-in names, card names or paths)")
        ->required()
        ->delimiter(',');
    sub->add_option("--methods", o->methods, "Methods, or 'all'")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--samples", o->samples, "Sample counts")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--ref-rays", o->ref_rays, "Reference rays per pixel")->capture_default_str();
    sub->add_option("--radius-scale", o->radius_scales,
                    "AO radius scales (times each card's radius): sensitivity to the radius")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--views", o->views, "Views per scene (the first K)")->capture_default_str();
    sub->add_option("--seeds", o->seeds, "Seeds per (method, samples)")->capture_default_str();
    sub->add_option("--accumulate", o->accumulate,
                    "Frames averaged per row, as TAA with a static camera (the key column "
                    "accumulate; frame i of seed s uses seed s K + i); a list sweeps each")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--width", o->width, "Image width (default: each card's)");
    sub->add_option("--height", o->height, "Image height (default: each card's)");
    sub->add_option("--param", o->params, "METHOD.KEY=VALUE (repeatable)");
    sub->add_option("--tuned", o->tuned,
                    "tuned.json of ssaobench tune: each tuned method also at its scene's fold's "
                    "parameters (method METHOD+tuned, row_kind tuned)");
    sub->add_option("--shard", o->shard,
                    "Only this shard, SCENE:VIEW:RADIUS:PART (a method, oracles, or references "
                    "with --references-only), in a folder of its own; see --list-shards");
    sub->add_flag("--list-shards", o->list_shards,
                  "Print the sweep's shards in order, one JSON object per line (the workflow's "
                  "jobs; workflow/Snakefile), and stop");
    sub->add_option("--gl", o->gl, "GL platform: auto, egl or osmesa")->capture_default_str();
    sub->add_option("--frames", o->frames, "Timed frames per row")->capture_default_str();
    sub->add_option("--warmup-frames", o->warmup_frames,
                    "Untimed frames before each row's timed ones (render.json keeps every "
                    "frame's times, each_frame_ms)")
        ->capture_default_str();
    sub->add_option("--limit-samples", o->limit_samples,
                    "Samples of each variant's converged limit, for the bias/variance split "
                    "(0: none)")
        ->capture_default_str();
    sub->add_option("--oracles", o->oracles,
                    "Oracle rows per view (row_kind oracle, samples 0), computed with the "
                    "references and cached like them: onscreen, heightfield, thick, or none")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--thickness", o->thicknesses,
                    "The thick oracle's slab thicknesses, in units of R (one row each)")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--normal", o->normal,
                    "geometric or shading: the reference's AO hemisphere and every method's "
                    "normal (render --ssao-normal) together")
        ->capture_default_str();
    sub->add_option("--metrics", o->metrics, "Metrics on the AO term")->capture_default_str();
    sub->add_option("--keep-maps", o->keep_maps,
                    "Pictures kept per row: all (every PNG and the metric maps), report (those "
                    "the report and its viewer show: ao, ao_blurred, shaded_blurred, and the "
                    "view's shaded_uniform in DIR/views/) or none (render.exr and render.json "
                    "only)")
        ->capture_default_str();
    sub->add_option("--cache", o->cache_dir, "Reference cache folder")->capture_default_str();
    sub->add_option("--cards", o->cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_option("--max-rows", o->max_rows, "Stop after this many new rows (tests)");
    sub->add_flag("--render-only", o->render_only,
                  "Render and time only (renders.csv, rows/); references from DIR/references or "
                  "the cache; score later with `ssaobench score DIR`");
#ifndef SSAOBENCH_RENDERER_ONLY
    sub->add_flag("--references-only", o->references_only,
                  "Only put the references into DIR/references (to carry DIR to a GPU machine)");
#endif
    sub->add_option("--out", o->out, "Output folder (sweep.csv, renders.csv, rows/)")->required();
    return {sub, [o] { run_sweep(*o); }};
}

} // namespace ssao
