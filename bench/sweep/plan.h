// What a sweep is asked to do and what that resolves to: its options, their
// checks, the methods, parameters and scene cards they name, the rows they
// plan and the shards those split into (the workflow's units of work).
// Nothing here renders or writes.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/folder/layout.h"
#include "bench/sweep/tuned.h"
#include "renderers/renderer.h"
#include "renderers/ssao/registry.h"
#include "scenes/scene_card.h"

namespace ssao {

struct SweepOptions {
    // Methods from outside the build (--method-file, --method-dir;
    // renderers/ssao/method_file.h), registered by plan_sweep.
    std::vector<std::string> method_files;
    std::vector<std::string> method_dirs;
    std::vector<std::string> scenes;
    std::vector<std::string> methods{"all"};
    std::vector<int> samples{16, 24, 32, 64, 128, 256};
    std::vector<double> radius_scales{1.0};
    int ref_rays = 256;
    int views = 1;
    int seeds = 1;
    // Temporal accumulation: each row also at K frames averaged
    // (render_accumulated); 1 is a single frame.
    std::vector<int> accumulate{1};
    std::optional<int> width;
    std::optional<int> height;
    std::vector<std::string> params; // METHOD.KEY=VALUE
    std::string gl = "auto";
    int frames = 3;
    int warmup_frames = RenderSettings{}.warmup_frames; // untimed, before each row's frames
    int limit_samples = 1024; // 0: no limit renders, no bias/variance split
    // Oracle rows (reference/oracles/), computed with the references; "none"
    // for none. The thick oracle gets one row per thickness (units of R).
    std::vector<std::string> oracles{"onscreen", "heightfield", "thick"};
    std::vector<double> thicknesses{0.1, 0.25, 0.5, 1.0, 2.0};
    // The normal of the reference's AO hemisphere and of every method's
    // (render --ssao-normal): "geometric" or "shading".
    std::string normal = "geometric";
    // The metrics scored (names of metric units, metric_unit.h), or all.
    std::string metrics = "all";
    // The pictures each row keeps (row_outputs.h): all, report or none.
    std::string keep_maps = "report";
    std::string cache_dir;
    std::string cards_dir;
    std::string scene_root = default_scene_root().string(); // of "scenes:" models
    int max_rows = -1; // stop after this many new rows (tests of resuming)
    bool render_only = false;
    bool references_only = false;
    // tuned.json of `ssaobench tune`: each tuned method also with its fold's
    // parameters (rows METHOD+tuned, row_kind tuned; tuned.h).
    std::string tuned;
    std::string tuned_variant = "rmse_ao/affine"; // its OBJECTIVE/CALIBRATION
    // Methods (the method column: a name, or NAME+tuned) whose rows and
    // limits are done again even where their hashes match.
    std::vector<std::string> redo;
    // One shard only (SweepShard::key; `--list-shards` prints them).
    std::string shard;
    bool list_shards = false;
    std::string out;
};

// One shard of a sweep, a unit of work of the workflow (workflow/Snakefile):
// the rows of one (scene, view, radius scale) and one part of them: a
// method (with its tuned rows), "oracles" (the view's oracle rows) or
// "references" (its reference, with --references-only). A shard's folder is
// a sweep folder of its own; `ssaobench merge` puts them together.
struct SweepShard {
    std::string scene, view;
    double radius_scale = 1;
    std::string part;
    std::string key() const;    // SCENE:VIEW:RADIUS:PART
    std::string folder() const; // SCENE/VIEW/rRADIUS/PART
};
// InputError naming the text when it is not SCENE:VIEW:RADIUS:PART.
SweepShard parse_shard(const std::string& key);

// What a sweep's options resolve to: its methods, their parameters
// (METHOD -> KEY -> VALUE) and its scene cards.
struct SweepPlan {
    std::vector<const SsaoMethod*> methods;
    std::map<std::string, MethodParams> params;
    std::vector<SceneCard> cards;
    TunedParams tuned;
    std::optional<SweepShard> shard;
};

// Validates the options and resolves every card; throws InputError naming
// the option, value or scene card that is wrong; writes nothing.
SweepPlan plan_sweep(const SweepOptions& options);

// The plan's shards in the order one process renders their rows: per scene,
// radius scale and view, its references, its oracles (when the sweep has
// any), then each method.
std::vector<SweepShard> list_shards(const SweepOptions& options, const SweepPlan& plan);
// Whether a view, and a part of it, belong to the plan's shard (all do
// without one).
bool in_shard(const SweepPlan& plan, const std::string& scene, const std::string& view,
              double radius_scale);
bool shard_has_part(const SweepPlan& plan, const std::string& part);

// The rows the plan holds (in its shard), done or not.
std::size_t planned_rows(const SweepOptions& options, const SweepPlan& plan);

// The oracles of --oracles (none for "none") and the labels of each view's
// oracle rows (one per thickness for an oracle that takes one).
std::vector<std::string> active_oracles(const SweepOptions& options);
std::vector<std::string> oracle_labels(const SweepOptions& options);

// Whether the references of a sweep of these methods trace obscurance too (a
// method estimates it); part of the references' cache keys.
bool references_need_obscurance(const std::vector<const SsaoMethod*>& methods);

} // namespace ssao
