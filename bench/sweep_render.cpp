#include "bench/sweep_render.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "bench/progress.h"
#include "bench/render_outputs.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/stage_profile.h"
#include "reference/reference_cache.h"
#include "reference/system_info.h"
#include "renderers/gl/gl_context.h"
#include "renderers/renderer.h"
#include "renderers/ssao/registry.h"
#include "scenes/scene_library.h"

namespace ssao {

namespace {

using Params = std::map<std::string, std::string>;

std::map<std::string, Params> method_params(const std::vector<std::string>& items) {
    std::map<std::string, Params> out;
    for (const std::string& item : items) {
        const MethodParamFlag f = parse_method_param_flag(item);
        out[f.method][f.key] = f.value;
    }
    return out;
}

std::vector<const SsaoMethod*> selected_methods(const std::vector<std::string>& names) {
    std::vector<const SsaoMethod*> out;
    if (names.size() == 1 && names[0] == "all") {
        for (const SsaoMethod& m : ssao_methods()) {
            out.push_back(&m);
        }
        return out;
    }
    for (const std::string& n : names) {
        out.push_back(&find_ssao_method(n));
    }
    return out;
}

std::string params_text(const Params& p) {
    std::string out;
    for (const auto& [k, v] : p) {
        out += (out.empty() ? "" : ";") + k + "=" + v;
    }
    return out;
}

// A file-name-safe form of the parameters ("" without any).
std::string params_tag(const Params& given) {
    std::string tag;
    for (char c : params_text(given)) {
        tag += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
    }
    return tag.empty() ? "" : "-" + tag;
}

// Every name the sweep gives a file or folder inside DIR, in one place:
// <scene>-<view>[-<what>]-r<radius scale>, under the folder of its kind.
struct DirNames {
    const Scene& scene;
    const View& view;
    double radius_scale;

    std::string stem() const { return scene.name + "-" + view.name; }
    std::string scale() const { return "-r" + csv_number(radius_scale); }
    std::string reference() const { return "references/" + stem() + scale() + ".exr"; }
    std::string oracle(const std::string& label) const {
        return "oracles/" + stem() + scale() + "-" + label + ".exr";
    }
    // `method` is the method's name with its parameters' tag (params_tag).
    std::string limit(const std::string& method, int limit_samples) const {
        return "limits/" + stem() + "-" + method + "-N" + std::to_string(limit_samples) + scale() +
               ".exr";
    }
    std::string method_row(const std::string& method, int samples, int seed, int accumulate) const {
        return "rows/" + stem() + "-" + method + "-N" + std::to_string(samples) + "-s" +
               std::to_string(seed) + (accumulate > 1 ? "-a" + std::to_string(accumulate) : "") +
               scale();
    }
    std::string oracle_row(const std::string& label) const {
        return "rows/" + stem() + "-" + oracle_row_method(label) + scale();
    }
};

// A row's key: its key columns' values, each followed by '|'.
std::string joined_key(const std::vector<std::string>& fields) {
    std::string key;
    for (const std::string& f : fields) {
        key += f + "|";
    }
    return key;
}

std::vector<std::string> active_oracles(const SweepOptions& o) {
    return o.oracles.size() == 1 && o.oracles[0] == "none" ? std::vector<std::string>{} : o.oracles;
}

// The labels of the oracle rows of each view.
std::vector<std::string> oracle_labels(const SweepOptions& o) {
    std::vector<std::string> labels;
    for (const std::string& name : active_oracles(o)) {
        if (find_oracle_info(name).takes_thickness) {
            for (double t : o.thicknesses) {
                labels.push_back(oracle_label(name, t));
            }
        } else {
            labels.push_back(name);
        }
    }
    return labels;
}

// Whether a view and a part belong to the sweep's --shard (all do without one).
bool in_shard(const SweepPlan& plan, const std::string& scene, const std::string& view,
              double radius_scale) {
    return !plan.shard || (plan.shard->scene == scene && plan.shard->view == view &&
                           csv_number(plan.shard->radius_scale) == csv_number(radius_scale));
}

bool shard_has_part(const SweepPlan& plan, const std::string& part) {
    return !plan.shard || plan.shard->part == part;
}

void validate_options(const SweepOptions& o, const std::vector<const SsaoMethod*>& methods,
                      const std::map<std::string, Params>& params) {
    if (o.scenes.empty()) {
        throw InputError("--scenes: at least one scene");
    }
    for (const auto& [name, p] : params) {
        find_ssao_method(name);
    }
    for (int n : o.samples) {
        if (n < 1 || n > kMaxSamples) {
            throw InputError("--samples " + std::to_string(n) + ": expected 1 to " +
                             std::to_string(kMaxSamples) + " depth fetches per pixel");
        }
    }
    if (o.limit_samples != 0 && (o.limit_samples < 1 || o.limit_samples > kMaxSamples)) {
        throw InputError("--limit-samples " + std::to_string(o.limit_samples) +
                         ": expected 0 or 1 to " + std::to_string(kMaxSamples));
    }
    for (const SsaoMethod* m : methods) {
        const Params given = params.count(m->name) ? params.at(m->name) : Params{};
        for (int n : o.samples) {
            if (n >= m->min_samples) {
                resolve_params(*m, n, given);
            }
        }
        if (o.limit_samples > 0) {
            resolve_params(*m, std::max(o.limit_samples, m->min_samples), given);
        }
    }
    for (double k : o.radius_scales) {
        if (!(k > 0) || !std::isfinite(k)) {
            throw InputError("--radius-scale " + csv_number(k) + ": expected positive scales");
        }
    }
    for (const std::string& name : active_oracles(o)) {
        const OracleInfo& info = find_oracle_info(name);
        if (info.takes_thickness) {
            validate_thickness(info, o.thicknesses);
        }
    }
    if (o.normal != "geometric" && o.normal != "shading") {
        throw InputError("--normal " + o.normal + ": expected geometric or shading");
    }
    parse_pictures(o.keep_maps, "--keep-maps");
    if (o.views < 1 || o.seeds < 1 || o.frames < 1) {
        throw InputError("--views, --seeds and --frames must be at least 1");
    }
    if (o.warmup_frames < 0) {
        throw InputError("--warmup-frames " + std::to_string(o.warmup_frames) +
                         ": expected 0 or more");
    }
    for (int k : o.accumulate) {
        if (k < 1 || k > 1024) {
            throw InputError("--accumulate " + std::to_string(k) + ": expected 1 to 1024 frames");
        }
    }
}

// One line per reference first used (the paper's Table 1: triangles, time
// and rays per second, as recorded when the reference was rendered).
// Oracles get a line each too (kind oracle-<label>: their time beside the
// reference's).
const std::vector<std::string> kReferenceColumns = {
    "scene",          "paper_scene", "view", "radius_scale", "triangles",
    "width",          "height",      "rays", "seconds",      "rays_per_second",
    "embree_version", "cpu",         "file", "kind"};

void record_reference(const std::filesystem::path& out, const SceneCard& card, const Scene& scene,
                      const View& view, double radius_scale, const ImageChannels& ref,
                      const std::string& file, const std::string& kind = "reference") {
    append_csv_row(out / "references.csv",
                   {scene.name, card.paper_scene, view.name, csv_number(radius_scale),
                    std::to_string(scene.triangles.size()), std::to_string(ref.width),
                    std::to_string(ref.height), ref.reference_rays(),
                    ref.attribute("reference.seconds"), ref.attribute("reference.rays_per_second"),
                    ref.attribute("embree.version"), ref.attribute("cpu.model"), file, kind});
}

// The cache keys of the references that serve `settings`: its own, and for a
// sweep without obscurance the one with it (the same AO, one channel more).
std::vector<std::string> serving_reference_keys(const Scene& scene, const View& view,
                                                const ReferenceSettings& settings) {
    std::vector<std::string> keys = {reference_cache_key(scene, view, settings)};
    if (!settings.obscurance) {
        ReferenceSettings with_obscurance = settings;
        with_obscurance.obscurance = true;
        keys.push_back(reference_cache_key(scene, view, with_obscurance));
    }
    return keys;
}

// The reference of a view inside DIR (references/<scene>-<view>-r<k>.exr and
// its picture): taken from there when its cache key matches these settings,
// else from the provider and copied in.
class DirReferences {
  public:
    DirReferences(std::filesystem::path out, ReferenceProvider& provider)
        : out_(std::move(out)), provider_(provider) {}

    const ImageChannels& get(const SceneCard& card, const Scene& scene,
                             const ReferenceSettings& settings, const View& view,
                             double radius_scale) {
        file_ = DirNames{scene, view, radius_scale}.reference();
        if (file_ == loaded_file_) {
            return image_;
        }
        const std::filesystem::path path = out_ / file_;
        const profile::Scope stage("references: get (trace, cache or DIR)");
        if (std::filesystem::exists(path)) {
            image_ = read_exr(path);
            const std::vector<std::string> keys = serving_reference_keys(scene, view, settings);
            if (std::find(keys.begin(), keys.end(), image_.attribute("ssaobench.cache_key")) ==
                keys.end()) {
                throw InputError(path.string() +
                                 " was made with other reference settings (rays, "
                                 "size, radius or definitions); sweep into a new folder");
            }
        } else {
            image_ = provider_.get(settings, view);
            std::filesystem::create_directories(path.parent_path());
            write_exr(image_, path);
        }
        // The picture and the Table 1 line follow the EXR, also after an
        // interruption between them.
        std::filesystem::path png = out_ / file_;
        png.replace_extension(".png");
        if (!std::filesystem::exists(png)) {
            write_png_grey(png, image_.channel("AO"), image_.width, image_.height,
                           &image_.channel("mask"));
        }
        if (!recorded().count(file_)) {
            record_reference(out_, card, scene, view, radius_scale, image_, file_);
            recorded_.insert(file_);
        }
        loaded_file_ = file_;
        return image_;
    }
    const std::string& file() const { return file_; }

    // One oracle's images of the view inside DIR (oracles/<scene>-<view>-
    // r<k>-<label>.exr, checked by their cache keys), from the provider when
    // any is missing; each gets a line in references.csv. Returns, per
    // variant, its label and file (relative to DIR).
    std::vector<std::pair<std::string, std::string>>
    oracles(const SceneCard& card, const Scene& scene, const ReferenceSettings& settings,
            const View& view, double radius_scale, const std::string& name,
            const std::vector<double>& thickness) {
        const bool thick = find_oracle_info(name).takes_thickness;
        const std::vector<double> variants = thick ? thickness : std::vector<double>{0.0};
        const std::string reference_key =
            reference_cache_key(scene, view, oracle_settings(settings));
        // Oracles made before they were traced cosine-only hold the same AO
        // bits (and AO_uniform besides): their key is accepted too.
        const std::string two_definition_key = reference_cache_key(scene, view, settings);
        std::vector<std::pair<std::string, std::string>> files;
        bool present = true;
        for (double t : variants) {
            const std::string label = oracle_label(name, t);
            files.emplace_back(label, DirNames{scene, view, radius_scale}.oracle(label));
            present = present && std::filesystem::exists(out_ / files.back().second);
        }
        bool all_recorded = present;
        for (const auto& f : files) {
            all_recorded = all_recorded && recorded().count(f.second);
        }
        if (all_recorded) {
            return files; // a resumed sweep: nothing to read
        }
        const profile::Scope stage("oracles: get (trace, cache or DIR)");
        std::vector<ImageChannels> images;
        if (present) {
            for (std::size_t v = 0; v < files.size(); ++v) {
                images.push_back(read_exr(out_ / files[v].second));
                const std::string found = images.back().attribute("ssaobench.cache_key");
                if (found != oracle_cache_key(reference_key, name, variants[v]) &&
                    found != oracle_cache_key(two_definition_key, name, variants[v])) {
                    throw InputError((out_ / files[v].second).string() +
                                     " was made with other settings; sweep into a new folder");
                }
            }
        } else {
            images =
                provider_.oracle(settings, view, name, thick ? thickness : std::vector<double>{});
            std::filesystem::create_directories(out_ / "oracles");
            for (std::size_t v = 0; v < files.size(); ++v) {
                write_exr(images[v], out_ / files[v].second);
                // a preview beside it, as a reference has (the report's viewer shows it)
                std::filesystem::path png = out_ / files[v].second;
                write_png_grey(png.replace_extension(".png"), images[v].channel("AO"),
                               images[v].width, images[v].height, &images[v].channel("mask"));
            }
        }
        for (std::size_t v = 0; v < files.size(); ++v) {
            if (!recorded().count(files[v].second)) {
                record_reference(out_, card, scene, view, radius_scale, images[v], files[v].second,
                                 oracle_row_method(files[v].first));
                recorded_.insert(files[v].second);
            }
        }
        return files;
    }

  private:
    // The references listed in references.csv.
    const std::set<std::string>& recorded() {
        if (!recorded_read_) {
            const CsvTable t = open_csv(out_ / "references.csv", kReferenceColumns);
            for (const auto& row : t.rows) {
                recorded_.insert(t.at(row, "file"));
            }
            recorded_read_ = true;
        }
        return recorded_;
    }

    std::filesystem::path out_;
    ReferenceProvider& provider_;
    std::set<std::string> recorded_;
    bool recorded_read_ = false;
    ImageChannels image_;
    std::string file_;
    std::string loaded_file_;
};

struct SweepContext {
    const SweepOptions& options;
    const SweepPlan& plan;
    const std::vector<const SsaoMethod*>& methods;
    const std::map<std::string, Params>& params;
    const TunedParams& tuned;
    std::filesystem::path out;
    std::set<std::string> done; // keys in renders.csv
    std::size_t planned = 0;
    int new_rows = 0;
};

std::size_t planned_rows(const SweepContext& c, const std::vector<SceneCard>& cards) {
    std::size_t planned = 0;
    const std::size_t per_count = static_cast<std::size_t>(c.options.seeds) *
                                  c.options.accumulate.size() *
                                  (c.plan.shard ? 1 : c.options.radius_scales.size());
    for (const SceneCard& card : cards) {
        if (c.plan.shard && c.plan.shard->scene != card.name) {
            continue;
        }
        const std::size_t views =
            c.plan.shard ? 1
                         : std::min<std::size_t>(static_cast<std::size_t>(c.options.views),
                                                 card.views.size());
        for (const SsaoMethod* m : c.methods) {
            const std::size_t kinds = tuned_params_for(c.tuned, m->name, card.name) ? 2 : 1;
            for (int n : c.options.samples) {
                planned += n >= m->min_samples && shard_has_part(c.plan, m->name)
                               ? kinds * views * per_count
                               : 0;
            }
        }
        planned += shard_has_part(c.plan, "oracles")
                       ? views * (c.plan.shard ? 1 : c.options.radius_scales.size()) *
                             oracle_labels(c.options).size()
                       : 0;
    }
    return planned > c.done.size() ? planned - c.done.size() : 0;
}

// A method as a sweep renders it: at the sweep's parameters (row_kind
// method), or at its tuned fold's (METHOD+tuned, row_kind tuned).
struct MethodRows {
    const SsaoMethod& method;
    std::string label; // the method column
    Params given;
    bool tuned;
    std::string file_stem() const { return label + params_tag(given); }
};

// The method at the limit count, AO only, rendered once per (view, method,
// parameters, radius scale); returns its path relative to DIR.
std::string ensure_limit(const SweepContext& c, Renderer& renderer, const Scene& scene,
                         const View& view, const MethodRows& rows, const RenderSettings& row) {
    const SsaoMethod& m = rows.method;
    const std::string file =
        DirNames{scene, view, row.radius_scale}.limit(rows.file_stem(), c.options.limit_samples);
    if (std::filesystem::exists(c.out / file)) {
        return file;
    }
    const profile::Scope stage("limit: render and write");
    RenderSettings s = row;
    s.samples = std::max(c.options.limit_samples, m.min_samples);
    s.seed = kLimitSeed;
    s.warmup_frames = 0;
    s.timed_frames = 1;
    s.ao_only = true; // the limit keeps AO and the mask: no shading, blur or G-buffer read-back
    s.blur = false;
    const RenderOutput r = renderer.render(view, s);
    ImageChannels limit(r.image.width, r.image.height);
    limit.channels["AO"] = r.image.channel("AO");
    limit.channels["mask"] = r.image.channel("mask");
    limit.attributes["ssaobench.kind"] = "limit";
    limit.attributes["ssaobench.limit_samples"] = std::to_string(s.samples);
    limit.attributes["ssaobench.limit"] = m.name + " at " + std::to_string(s.samples) +
                                          " samples, seed " + std::to_string(kLimitSeed) + ", " +
                                          params_text(r.params);
    std::filesystem::create_directories((c.out / file).parent_path());
    write_exr(limit, c.out / file);
    return file;
}

} // namespace

const std::vector<std::string>& sweep_key_columns() {
    static const std::vector<std::string> k = {"scene",   "view", "method",     "params",
                                               "samples", "seed", "accumulate", "radius_scale"};
    return k;
}

std::string view_image_file(const std::string& reference_file) {
    return "views/" + std::filesystem::path(reference_file).stem().string() + "/view.exr";
}

const std::vector<std::string>& renders_columns() {
    static const std::vector<std::string> k = [] {
        std::vector<std::string> c = sweep_key_columns();
        c.insert(c.end(), {"row_dir", "reference", "limit"});
        return c;
    }();
    return k;
}

std::vector<std::filesystem::path> row_files(const std::filesystem::path& dir,
                                             const std::string& row_dir) {
    const std::filesystem::path json = dir / row_dir / "render.json";
    std::ifstream in(json);
    if (!in) {
        throw InputError(json.string() + ": missing (the render part did not finish this row)");
    }
    try {
        const nlohmann::json info = nlohmann::json::parse(in);
        if (info.value("row_kind", "method") == "oracle") {
            return {dir / info.at("image").get<std::string>()};
        }
        std::vector<std::filesystem::path> files = {dir / row_dir / "render.exr"};
        if (const std::string view = info.value("view_image", ""); !view.empty()) {
            files.push_back(dir / view);
        }
        return files;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(json.string() + ": " + e.what());
    }
}

std::filesystem::path row_image_path(const std::filesystem::path& dir, const std::string& row_dir) {
    return row_files(dir, row_dir).front();
}

std::string key_field(const CsvTable& t, const std::vector<std::string>& row,
                      const std::string& column) {
    return column == "accumulate" && t.column(column) < 0 ? "1" : t.at(row, column);
}

std::string sweep_row_key(const CsvTable& t, const std::vector<std::string>& row) {
    std::vector<std::string> fields;
    for (const std::string& c : sweep_key_columns()) {
        fields.push_back(key_field(t, row, c));
    }
    return joined_key(fields);
}

ImageChannels CachedReferences::get(const ReferenceSettings& settings, const View& view) {
    const std::vector<std::string> keys = serving_reference_keys(*scene_, view, settings);
    const std::filesystem::path path = reference_cache_path(cache_dir_, *scene_, view, keys[0]);
    std::string mismatch;
    std::optional<ImageChannels> hit;
    for (std::size_t k = 0; k < keys.size() && !hit; ++k) {
        std::string ignored;
        hit = read_cache_entry(reference_cache_path(cache_dir_, *scene_, view, keys[k]), keys[k],
                               k == 0 ? mismatch : ignored);
    }
    if (!hit) {
        throw InputError("the reference of " + scene_->name + " view " + view.name +
                         " is in neither DIR/references nor the cache (" +
                         (mismatch.empty() ? path.string() : mismatch) +
                         "); make it with the full build first: ssaobench sweep "
                         "--references-only with the same options, or ssaobench reference");
    }
    return std::move(*hit);
}

std::vector<ImageChannels> CachedReferences::oracle(const ReferenceSettings& settings,
                                                    const View& view, const std::string& name,
                                                    const std::vector<double>& thickness) {
    const std::string reference_key = reference_cache_key(*scene_, view, oracle_settings(settings));
    std::vector<ImageChannels> out;
    for (double t : thickness.empty() ? std::vector<double>{0.0} : thickness) {
        const std::filesystem::path path =
            oracle_cache_path(cache_dir_, *scene_, view, oracle_label(name, t),
                              oracle_cache_key(reference_key, name, t));
        std::string mismatch;
        auto hit = read_cache_entry(path, oracle_cache_key(reference_key, name, t), mismatch);
        if (!hit) {
            throw InputError("the " + oracle_label(name, t) + " oracle of " + scene_->name +
                             " view " + view.name + " is in neither DIR/oracles nor the cache (" +
                             (mismatch.empty() ? path.string() : mismatch) +
                             "); make it with the full build first: ssaobench sweep "
                             "--references-only with the same options");
        }
        out.push_back(std::move(*hit));
    }
    return out;
}

std::string SweepShard::key() const {
    return scene + ":" + view + ":" + csv_number(radius_scale) + ":" + part;
}

std::string SweepShard::folder() const {
    return scene + "/" + view + "/r" + csv_number(radius_scale) + "/" + part;
}

SweepShard parse_shard(const std::string& key) {
    std::vector<std::string> fields(1);
    for (char ch : key) {
        if (ch == ':') {
            fields.emplace_back();
        } else {
            fields.back() += ch;
        }
    }
    double radius = 0;
    const auto [stop, error] =
        std::from_chars(fields.size() == 4 ? fields[2].data() : nullptr,
                        fields.size() == 4 ? fields[2].data() + fields[2].size() : nullptr, radius);
    if (fields.size() != 4 || error != std::errc() || stop != fields[2].data() + fields[2].size() ||
        fields[0].empty() || fields[1].empty() || fields[3].empty()) {
        throw InputError("--shard " + key +
                         ": expected SCENE:VIEW:RADIUS:PART (as --list-shards prints them)");
    }
    return {fields[0], fields[1], radius, fields[3]};
}

std::vector<SweepShard> list_shards(const SweepOptions& o, const SweepPlan& plan) {
    std::vector<SweepShard> out;
    for (const SceneCard& card : plan.cards) {
        for (double radius : o.radius_scales) {
            const std::size_t views = std::min<std::size_t>(o.views, card.views.size());
            for (std::size_t v = 0; v < views; ++v) {
                const std::string& view = card.views[v].name;
                out.push_back({card.name, view, radius, "references"});
                if (!oracle_labels(o).empty()) {
                    out.push_back({card.name, view, radius, "oracles"});
                }
                for (const SsaoMethod* m : plan.methods) {
                    out.push_back({card.name, view, radius, m->name});
                }
            }
        }
    }
    return out;
}

namespace {

// The shard that --shard names, checked against the plan's.
SweepShard planned_shard(const SweepOptions& o, const SweepPlan& plan) {
    const SweepShard wanted = parse_shard(o.shard);
    if (wanted.part == "references" && !o.references_only) {
        throw InputError("--shard " + o.shard + ": a references part needs --references-only");
    }
    for (const SweepShard& s : list_shards(o, plan)) {
        if (s.key() == wanted.key()) {
            return s;
        }
    }
    throw InputError("--shard " + o.shard +
                     ": not a shard of this sweep (see --list-shards with the same options)");
}

} // namespace

bool references_need_obscurance(const std::vector<const SsaoMethod*>& methods) {
    return std::any_of(methods.begin(), methods.end(), [](const SsaoMethod* m) {
        return m->reference_channel.rfind("obscurance", 0) == 0;
    });
}

SweepPlan plan_sweep(const SweepOptions& o) {
    SweepPlan plan{selected_methods(o.methods), method_params(o.params), {}, {}, {}};
    validate_options(o, plan.methods, plan.params);
    if (!o.tuned.empty()) {
        plan.tuned = read_tuned(o.tuned);
    }
    for (const std::string& scene_name : o.scenes) {
        plan.cards.push_back(resolve_scene_card(scene_name, o.cards_dir));
    }
    if (!o.shard.empty()) {
        plan.shard = planned_shard(o, plan);
    }
    return plan;
}

namespace {

// One view of one scene at one radius scale, and what its rows share.
struct ViewJob {
    const SceneCard& card;
    const Scene& scene;
    const View& view;
    ReferenceSettings reference;
    double radius_scale;
};

struct RowSink {
    std::filesystem::path renders_csv;
    ProgressBar& bar;
    const RowCallback& on_rendered;
};

ReferenceSettings reference_settings(const SweepContext& c, const SceneCard& card,
                                     const Scene& scene, double radius_scale) {
    ReferenceSettings rs;
    rs.width = c.options.width.value_or(card.resolution.x);
    rs.height = c.options.height.value_or(card.resolution.y);
    rs.rays = c.options.ref_rays;
    rs.ao_radius_world = scene.ao_radius_world * radius_scale;
    rs.obscurance = references_need_obscurance(c.methods);
    rs.shading_normal = c.options.normal == "shading";
    validate(rs);
    return rs;
}

// What tells a method's rows of one view apart.
struct RowVariant {
    int samples;
    int seed;
    int accumulate;
};

// What a view's method rows are drawn with: the scene's renderer and its
// GL context, the folder's references and where new rows go.
struct RowTools {
    Renderer& renderer;
    const GLContext& context;
    DirReferences& references;
    const RowSink& sink;
};

// The view's shared channels, drawn into DIR/views/ before its first row
// (and again when they are gone).
void ensure_view_image(const SweepContext& c, Renderer& renderer, const ViewJob& job,
                       const RenderSettings& row, const std::string& reference_file,
                       const ImageChannels& reference) {
    const std::filesystem::path file = c.out / view_image_file(reference_file);
    if (std::filesystem::exists(file)) {
        return;
    }
    const profile::Scope stage("view image: shading and write");
    write_view_outputs(file.parent_path(),
                       renderer.shade_view(job.view, row, reference.channel("AO")),
                       parse_pictures(c.options.keep_maps, "--keep-maps"));
}

// Renders one row unless renders.csv has it; false once --max-rows is reached.
bool render_row(SweepContext& c, const ViewJob& job, const RowTools& tools, const MethodRows& rows,
                const RowVariant& variant) {
    auto& [renderer, context, references, sink] = tools;
    const SsaoMethod& m = rows.method;
    const Params& given = rows.given;
    const int samples = variant.samples;
    const int seed = variant.seed;
    const std::vector<std::string> key_fields = {job.scene.name,
                                                 job.view.name,
                                                 rows.label,
                                                 params_text(resolve_params(m, samples, given)),
                                                 std::to_string(samples),
                                                 std::to_string(seed),
                                                 std::to_string(variant.accumulate),
                                                 csv_number(job.radius_scale)};
    const std::string key = joined_key(key_fields);
    if (c.done.count(key)) {
        return true;
    }
    if (c.options.max_rows >= 0 && c.new_rows >= c.options.max_rows) {
        std::cout << "sweep: stopped after " << c.new_rows << " new rows (--max-rows)\n";
        return false;
    }
    const profile::Scope stage("render row: in all (limit, render, outputs)");
    RenderSettings s;
    s.width = job.reference.width;
    s.height = job.reference.height;
    s.method = m.name;
    s.samples = samples;
    s.seed = static_cast<std::uint32_t>(seed);
    s.params = given;
    s.timed_frames = c.options.frames;
    s.warmup_frames = c.options.warmup_frames;
    s.radius_scale = job.radius_scale;
    s.ssao_shading_normal = job.reference.shading_normal;
    s.view_channels = false; // the view's, not the row's: DIR/views/ (ensure_view_image)
    const ImageChannels& reference =
        references.get(job.card, job.scene, job.reference, job.view, job.radius_scale);
    ensure_view_image(c, renderer, job, s, references.file(), reference);
    const std::string limit = c.options.limit_samples > 0
                                  ? ensure_limit(c, renderer, job.scene, job.view, rows, s)
                                  : std::string();
    RenderOutput r =
        render_accumulated(renderer, job.view, s, variant.accumulate, &reference.channel("AO"));
    const std::string row_dir = DirNames{job.scene, job.view, job.radius_scale}.method_row(
        rows.file_stem(), samples, seed, variant.accumulate);
    nlohmann::json info = describe_render(s, r, context, m, job.scene, job.view, references.file());
    info["view_image"] = view_image_file(references.file()); // its shading of the reference
    if (rows.tuned) {                                        // fitted against AO, from tuned.json
        info["row_kind"] = "tuned";
        info["reference_channel"] = "AO";
        info["tuned_from"] = c.tuned.file.string();
    }
    write_render_outputs(c.out / row_dir, r, info,
                         parse_pictures(c.options.keep_maps, "--keep-maps"));
    std::vector<std::string> row = key_fields;
    row.insert(row.end(), {row_dir, references.file(), limit});
    append_csv_row(sink.renders_csv, row);
    c.done.insert(key);
    ++c.new_rows;
    sink.bar.update(c.planned ? std::min(1.0, c.new_rows / double(c.planned)) : 1.0);
    if (sink.on_rendered) {
        sink.on_rendered(row, std::make_shared<const ImageChannels>(std::move(r.image)));
    } else {
        std::printf("%-16s %-6s %-16s N=%-4d seed %d x%d: frame %.2f ms\n", job.scene.name.c_str(),
                    job.view.name.c_str(), m.name.c_str(), samples, seed, variant.accumulate,
                    r.frame.median_ms);
        std::fflush(stdout);
    }
    return true;
}

std::vector<std::string> oracle_key(const ViewJob& job, const std::string& label) {
    return {job.scene.name,
            job.view.name,
            oracle_row_method(label),
            "",
            "0",
            "0",
            "1",
            csv_number(job.radius_scale)};
}

// One oracle row: its folder holds render.json, which names the oracle's
// image in DIR/oracles/ (and, once scored, the row's maps).
void write_oracle_row(SweepContext& c, const ViewJob& job, DirReferences& references,
                      const RowSink& sink, const std::string& label, const std::string& file) {
    const std::vector<std::string> key_fields = oracle_key(job, label);
    const std::string row_dir = DirNames{job.scene, job.view, job.radius_scale}.oracle_row(label);
    references.get(job.card, job.scene, job.reference, job.view, job.radius_scale);
    const nlohmann::json info = {{"row_kind", "oracle"},
                                 {"oracle", label},
                                 {"image", file},
                                 {"width", job.reference.width},
                                 {"height", job.reference.height},
                                 {"ao_radius", job.reference.ao_radius_world},
                                 {"reference_channel", "AO"},
                                 {"code_version", code_version()}};
    std::filesystem::create_directories(c.out / row_dir);
    write_text_atomically(c.out / row_dir / "render.json", info.dump(2) + "\n");
    std::vector<std::string> row = key_fields;
    row.insert(row.end(), {row_dir, references.file(), ""});
    append_csv_row(sink.renders_csv, row);
    c.done.insert(joined_key(key_fields));
    ++c.new_rows;
    sink.bar.update(c.planned ? std::min(1.0, c.new_rows / double(c.planned)) : 1.0);
    if (sink.on_rendered) {
        sink.on_rendered(row, nullptr);
    }
}

// The view's oracle rows (samples 0), before its methods' rows; an oracle
// is computed (or read) only when one of its rows is missing.
bool render_oracle_rows(SweepContext& c, const ViewJob& job, DirReferences& references,
                        const RowSink& sink) {
    if (!oracle_labels(c.options).empty()) { // the reference first, in references.csv too
        references.get(job.card, job.scene, job.reference, job.view, job.radius_scale);
    }
    for (const std::string& name : active_oracles(c.options)) {
        // Cheap when the files are there and in references.csv; recomputed
        // when they are gone, even for rows already scored.
        const auto files = references.oracles(job.card, job.scene, job.reference, job.view,
                                              job.radius_scale, name, c.options.thicknesses);
        for (const auto& [label, file] : files) {
            if (c.done.count(joined_key(oracle_key(job, label)))) {
                continue;
            }
            if (c.options.max_rows >= 0 && c.new_rows >= c.options.max_rows) {
                std::cout << "sweep: stopped after " << c.new_rows << " new rows (--max-rows)\n";
                return false;
            }
            write_oracle_row(c, job, references, sink, label, file);
        }
    }
    return true;
}

bool render_view(SweepContext& c, const ViewJob& job, const RowTools& tools) {
    if (shard_has_part(c.plan, "oracles") &&
        !render_oracle_rows(c, job, tools.references, tools.sink)) {
        return false;
    }
    for (const SsaoMethod* m : c.methods) {
        if (!shard_has_part(c.plan, m->name)) {
            continue;
        }
        std::vector<MethodRows> kinds = {
            {*m, m->name, c.params.count(m->name) ? c.params.at(m->name) : Params{}, false}};
        if (const Params* tuned = tuned_params_for(c.tuned, m->name, job.scene.name)) {
            kinds.push_back({*m, m->name + kTunedSuffix, *tuned, true});
        }
        for (const MethodRows& rows : kinds) {
            for (int n : c.options.samples) {
                for (int seed = 0; n >= m->min_samples && seed < c.options.seeds; ++seed) {
                    for (int k : c.options.accumulate) {
                        if (!render_row(c, job, tools, rows, {n, seed, k})) {
                            return false;
                        }
                    }
                }
            }
        }
    }
    return true;
}

// The tuned.json the tuned rows came from, kept as DIR/tuned.json for the
// report (the rows themselves name their parameters).
void copy_tuned(const TunedParams& tuned, const std::filesystem::path& out) {
    const std::filesystem::path kept = out / "tuned.json";
    if (tuned.file.empty() ||
        (std::filesystem::exists(kept) && std::filesystem::equivalent(tuned.file, kept))) {
        return;
    }
    write_atomically(kept, [&](const std::filesystem::path& tmp) {
        std::filesystem::copy_file(tuned.file, tmp);
    });
}

} // namespace

void render_sweep(const SweepOptions& o, const SweepPlan& plan, ReferenceProvider& provider,
                  const RowCallback& on_rendered) {
    SweepContext c{o, plan, plan.methods, plan.params, plan.tuned, o.out, {}, 0, 0};
    const std::vector<SceneCard>& cards = plan.cards;
    std::filesystem::create_directories(c.out / "rows");
    const std::filesystem::path renders_csv = c.out / "renders.csv";
    const CsvTable renders = open_csv(renders_csv, renders_columns());
    for (const auto& row : renders.rows) {
        c.done.insert(sweep_row_key(renders, row));
    }
    profile::Sequence stage("GL context");
    const auto context = o.references_only ? nullptr : GLContext::create(parse_gl_backend(o.gl));
    stage.stop();
    c.planned = planned_rows(c, cards);
    DirReferences references(c.out, provider);
    copy_tuned(plan.tuned, c.out);
    const auto programs = context ? std::make_shared<SsaoPrograms>() : nullptr;
    ProgressBar bar(o.references_only ? "references" : "sweep");
    const RowSink sink{renders_csv, bar, on_rendered};
    for (const SceneCard& card : cards) {
        if (plan.shard && plan.shard->scene != card.name) {
            continue;
        }
        stage.next("scene: load");
        const Scene scene = load_scene(card);
        provider.begin_scene(card, scene);
        stage.next("scene: GL upload and programs");
        std::unique_ptr<Renderer> renderer =
            context ? std::make_unique<Renderer>(*context, scene, programs) : nullptr;
        stage.stop();
        for (const double radius_scale : o.radius_scales) {
            const ReferenceSettings rs = reference_settings(c, card, scene, radius_scale);
            const int views = std::min<int>(o.views, static_cast<int>(scene.views.size()));
            for (int vi = 0; vi < views; ++vi) {
                const ViewJob job{card, scene, scene.views[static_cast<std::size_t>(vi)], rs,
                                  radius_scale};
                if (!in_shard(plan, scene.name, job.view.name, radius_scale)) {
                    continue;
                }
                if (o.references_only) {
                    references.get(card, scene, rs, job.view, radius_scale);
                    const auto oracles = shard_has_part(plan, "oracles")
                                             ? active_oracles(o)
                                             : std::vector<std::string>{};
                    for (const std::string& name : oracles) {
                        references.oracles(card, scene, rs, job.view, radius_scale, name,
                                           o.thicknesses);
                    }
                } else if (!render_view(c, job, {*renderer, *context, references, sink})) {
                    return;
                }
            }
        }
    }
    std::cout << "sweep: " << c.new_rows << " new renders, " << c.done.size() << " in "
              << renders_csv.string() << "\n";
}

} // namespace ssao
