// `ssaobench sweep`: its options (sweep/plan.h) and --help; the sweep itself
// is sweep/run.h.
#include <memory>

#include "bench/cli/commands.h"
#include "bench/cli/method_options.h"
#include "bench/sweep/run.h"
#include "reference/reference_cache.h"
#include "scenes/scene_library.h"

namespace ssao {

namespace {

// What is swept: scenes, methods, counts, variants, shards.
void add_selection_options(CLI::App* sub, SweepOptions* o) {
    add_method_source_options(sub, o->method_files, o->method_dirs);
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
                    "parameters, fitted at the row's sample count or the nearest the tune has "
                    "(method METHOD+tuned, row_kind tuned)");
    sub->add_option("--tuned-variant", o->tuned_variant,
                    "The tune's OBJECTIVE/CALIBRATION whose fits --tuned uses")
        ->capture_default_str();
    sub->add_option("--redo", o->redo,
                    "Methods whose rows and limits are done again even where their code hashes "
                    "match today's (a resume redoes what changed by itself)")
        ->delimiter(',');
    sub->add_option("--shard", o->shard,
                    "Only this shard, SCENE:VIEW:RADIUS:PART (a method, oracles, or references "
                    "with --references-only), in a folder of its own; see --list-shards");
    sub->add_flag("--list-shards", o->list_shards,
                  "Print the sweep's shards in order, one JSON object per line (the workflow's "
                  "jobs; workflow/Snakefile), and stop");
}

// How each row is rendered and scored, and where things go.
void add_rendering_options(CLI::App* sub, SweepOptions* o) {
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
                    "references and cached like them: onscreen, two-layer, backface, heightfield, "
                    "thick, or none (two-layer and backface, as thick, once per --thickness)")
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
    sub->add_option("--scene-root", o->scene_root, kSceneRootHelp)->capture_default_str();
    sub->add_option("--max-rows", o->max_rows, "Stop after this many new rows (tests)");
    sub->add_flag("--render-only", o->render_only,
                  "Render and time only (renders.csv, rows/); references from DIR/references or "
                  "the cache; score later with `ssaobench score DIR`");
#ifndef SSAOBENCH_RENDERER_ONLY
    sub->add_flag("--references-only", o->references_only,
                  "Only put the references into DIR/references (to carry DIR to a GPU machine)");
#endif
}

} // namespace

Subcommand add_sweep_command(CLI::App& app) {
    auto o = std::make_shared<SweepOptions>();
    o->cache_dir = default_cache_dir().string();
    o->cards_dir = default_cards_dir().string();
    CLI::App* sub =
        app.add_subcommand("sweep", "Render and score every method at every sample "
                                    "count; one CSV row each; resumes where it stopped");
    add_selection_options(sub, o.get());
    add_rendering_options(sub, o.get());
    sub->add_option("--out", o->out, "Output folder (sweep.csv, renders.csv, rows/)")->required();
    return {sub, [o] { run_sweep(*o); }};
}

} // namespace ssao
