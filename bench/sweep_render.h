// The sweep's first part, render and time: for every (scene, view, method,
// samples, seed, radius scale) not yet in DIR/renders.csv it renders the
// variant, writes DIR/rows/<row>/ (render.exr, render.json, pictures) and
// appends a line to renders.csv; it copies each reference it uses into
// DIR/references/ and renders each variant's converged limit (the same
// method at --limit-samples) into DIR/limits/ for the bias/variance split.
// It needs only the renderer-only build and the reference files, so it can
// run where a GPU is; the scoring part (sweep_score.h) reads what it wrote.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/sweep_csv.h"
#include "bench/sweep_tuned.h"
#include "common/image.h"
#include "reference/oracle_catalogue.h"
#include "reference/reference_settings.h"
#include "renderers/renderer.h"
#include "renderers/ssao/registry.h"
#include "scenes/scene.h"
#include "scenes/scene_card.h"

namespace ssao {

struct SweepOptions {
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
    std::string metrics = "rmse,ssim,flip,vdp";
    // The pictures each row keeps (render_outputs.h): all, report or none.
    std::string keep_maps = "report";
    std::string cache_dir;
    std::string cards_dir;
    int max_rows = -1; // stop after this many new rows (tests of resuming)
    bool render_only = false;
    bool references_only = false;
    // tuned.json of `ssaobench tune`: each tuned method also with its fold's
    // parameters (rows METHOD+tuned, row_kind tuned; sweep_tuned.h).
    std::string tuned;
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

// The columns that name a row, in sweep.csv and renders.csv. A table made
// before the accumulate column existed reads as accumulate 1.
const std::vector<std::string>& sweep_key_columns();
std::string sweep_row_key(const CsvTable& table, const std::vector<std::string>& row);
// One key column's value ("1" for accumulate in a table without it).
std::string key_field(const CsvTable& table, const std::vector<std::string>& row,
                      const std::string& column);

// The image a row is scored from (row_dir relative to DIR): its render.exr,
// or for an oracle row the oracle image in DIR/oracles/ that its render.json
// names. InputError naming the file when render.json is unreadable.
std::filesystem::path row_image_path(const std::filesystem::path& dir, const std::string& row_dir);
// The files of the row itself: its image and, for a sweep's method row, the
// view image its render.json names (view_image_file). InputError as above.
std::vector<std::filesystem::path> row_files(const std::filesystem::path& dir,
                                             const std::string& row_dir);

// renders.csv: the key columns, then the row's folder, its reference and its
// limit (paths relative to DIR; the limit is empty without one).
const std::vector<std::string>& renders_columns();

// What every method row of a view shares, drawn once (Renderer::shade_view):
// for the reference `reference_file` (references/<stem>.exr, relative to
// DIR) the file views/<stem>/view.exr with mask, shaded_uniform.* and
// shaded_reference.*, which a row's render.exr then leaves out.
std::string view_image_file(const std::string& reference_file);

// The limit's seed: apart from the sweep's seeds 0..K-1, so that a row and
// its limit draw independent kernels.
inline constexpr std::uint32_t kLimitSeed = 1000003;

// Where a reference that DIR/references/ does not hold yet comes from: the
// tracer (the full build) or the cache (either build). One scene at a time:
// begin_scene is called before the views of each scene.
class ReferenceProvider {
  public:
    virtual ~ReferenceProvider() = default;
    virtual void begin_scene(const SceneCard& card, const Scene& scene) = 0;
    virtual ImageChannels get(const ReferenceSettings& settings, const View& view) = 0;
    // One oracle's images of the view (one per thickness for thick).
    virtual std::vector<ImageChannels> oracle(const ReferenceSettings& settings, const View& view,
                                              const std::string& name,
                                              const std::vector<double>& thickness) = 0;
};

// References from the cache only (throws InputError saying how to make one).
class CachedReferences : public ReferenceProvider {
  public:
    explicit CachedReferences(std::filesystem::path cache_dir) : cache_dir_(std::move(cache_dir)) {}
    void begin_scene(const SceneCard&, const Scene& scene) override { scene_ = &scene; }
    ImageChannels get(const ReferenceSettings& settings, const View& view) override;
    std::vector<ImageChannels> oracle(const ReferenceSettings& settings, const View& view,
                                      const std::string& name,
                                      const std::vector<double>& thickness) override;

  private:
    std::filesystem::path cache_dir_;
    const Scene* scene_ = nullptr;
};

// What a sweep's options resolve to: its methods, their parameters
// (METHOD -> KEY -> VALUE) and its scene cards.
struct SweepPlan {
    std::vector<const SsaoMethod*> methods;
    std::map<std::string, std::map<std::string, std::string>> params;
    std::vector<SceneCard> cards;
    TunedParams tuned;
    std::optional<SweepShard> shard;
};

// The plan's shards in the order one process renders their rows: per scene,
// radius scale and view, its references, its oracles (when the sweep has
// any), then each method.
std::vector<SweepShard> list_shards(const SweepOptions& options, const SweepPlan& plan);

// Whether the references of a sweep of these methods trace obscurance too (a
// method estimates it); part of the references' cache keys.
bool references_need_obscurance(const std::vector<const SsaoMethod*>& methods);

// Validates the options and resolves every card; throws InputError naming
// the option, value or scene card that is wrong; writes nothing.
SweepPlan plan_sweep(const SweepOptions& options);

// Called with each new renders.csv row and, for a method row, the image its
// render.exr holds, handed over (so that a one-pass sweep scores it without
// reading the file back or copying it); null for an oracle row.
using RowCallback = std::function<void(const std::vector<std::string>& row,
                                       std::shared_ptr<const ImageChannels> image)>;

// Renders what `plan` (from plan_sweep(options)) holds; `on_rendered` may be
// empty.
void render_sweep(const SweepOptions& options, const SweepPlan& plan, ReferenceProvider& references,
                  const RowCallback& on_rendered);

} // namespace ssao
