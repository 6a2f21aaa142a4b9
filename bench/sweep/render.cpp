#include "bench/sweep/render.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "bench/folder/keyed_table.h"
#include "bench/folder/layout.h"
#include "bench/progress.h"
#include "bench/sweep/freshness.h"
#include "bench/sweep/row_outputs.h"
#include "common/atomic_file.h"
#include "common/stage_profile.h"
#include "common/text_hash.h"
#include "reference/oracle_catalogue.h"
#include "reference/system_info.h"
#include "renderers/code_hash.h"
#include "renderers/gl/gl_context.h"
#include "scenes/scene_library.h"

namespace ssao {

namespace {

using Params = MethodParams;

// One sweep's settings, plan and progress.
struct SweepContext {
    const SweepOptions& options;
    const SweepPlan& plan;
    std::filesystem::path out;
    KeyedTable& renders;
    std::string platform; // gl_platform of the context; empty with --references-only
    RedoneLog& log;
    std::size_t planned = 0;
    int new_rows = 0;
    bool forced(const std::string& method) const {
        return std::find(options.redo.begin(), options.redo.end(), method) != options.redo.end();
    }
};

// A method as a sweep renders it: at the sweep's parameters (row_kind
// method), or at its tuned fold's (METHOD+tuned, row_kind tuned).
struct MethodRows {
    const SsaoMethod& method;
    std::string label; // the method column
    Params given;
    bool tuned;
    std::string limit_hash; // its limit's code hash, the same for all its rows ("": no limit)
    std::string file_stem() const { return label + params_tag(given); }
};

int limit_sample_count(const SweepContext& c, const SsaoMethod& m) {
    return std::max(c.options.limit_samples, m.min_samples);
}

// The code hash of a method's limit at these parameters ("" without limits).
std::string limit_hash(const SweepContext& c, const SsaoMethod& m, const Params& given) {
    if (c.options.limit_samples <= 0) {
        return "";
    }
    const int n = limit_sample_count(c, m);
    return method_code_hash(m, resolve_params(m, n, given), n);
}

// Whether an EXR of DIR carries this code hash and platform (its header).
bool made_by(const std::filesystem::path& file, const std::string& code_hash,
             const std::string& platform) {
    if (!std::filesystem::exists(file)) {
        return false;
    }
    const auto a = read_exr_attributes(file);
    const auto hash = a.find("ssaobench.code_hash");
    const auto made_on = a.find("ssaobench.platform");
    return hash != a.end() && hash->second == code_hash && made_on != a.end() &&
           made_on->second == platform;
}

// The method at the limit count, AO only, rendered once per (view, method,
// parameters, radius scale), and again when today's code or platform would
// make another; returns its path relative to DIR.
std::string ensure_limit(SweepContext& c, Renderer& renderer, const Scene& scene, const View& view,
                         const MethodRows& rows, const RenderSettings& row) {
    const SsaoMethod& m = rows.method;
    const std::string file = DirNames{scene.name, view.name, row.radius_scale}.limit(
        rows.file_stem(), c.options.limit_samples);
    const std::string& hash = rows.limit_hash;
    const bool exists = std::filesystem::exists(c.out / file);
    if (!c.forced(rows.label) && made_by(c.out / file, hash, c.platform)) {
        return file;
    }
    if (exists) {
        c.log.limit(rows.label);
    }
    const profile::Scope stage("limit: render and write");
    RenderSettings s = row;
    s.samples = limit_sample_count(c, m);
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
    limit.attributes["ssaobench.code_hash"] = hash;
    limit.attributes["ssaobench.platform"] = c.platform;
    std::filesystem::create_directories((c.out / file).parent_path());
    write_exr(limit, c.out / file);
    return file;
}

// One view of one scene at one radius scale, and what its rows share.
struct ViewJob {
    const SceneCard& card;
    const Scene& scene;
    const View& view;
    ReferenceSettings reference;
    double radius_scale;
    std::vector<std::string> reference_keys; // that serve it (serving_reference_keys)
};

struct RowSink {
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
    rs.obscurance = references_need_obscurance(c.plan.methods);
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
    FolderReferences& references;
    const RowSink& sink;
};

// The view's shared channels, drawn into DIR/views/ before its first row
// (and again when they are gone, or were drawn by other code, on another
// platform or from another reference).
void ensure_view_image(const SweepContext& c, Renderer& renderer, const ViewJob& job,
                       const RenderSettings& row, const std::string& reference_file,
                       const ImageChannels& reference) {
    const std::filesystem::path file = c.out / view_image_file(reference_file);
    const std::string hash =
        hex_hash(view_code_hash() + ";" + reference.attribute("ssaobench.cache_key"));
    if (made_by(file, hash, c.platform)) {
        return;
    }
    const profile::Scope stage("view image: shading and write");
    ImageChannels view = renderer.shade_view(job.view, row, reference.channel("AO"));
    view.attributes["ssaobench.code_hash"] = hash;
    view.attributes["ssaobench.platform"] = c.platform;
    write_view_outputs(file.parent_path(), view,
                       parse_pictures(c.options.keep_maps, "--keep-maps"));
}

// Whether --max-rows lets one more new row be made (saying so when not).
bool may_add_row(const SweepContext& c) {
    if (c.options.max_rows >= 0 && c.new_rows >= c.options.max_rows) {
        std::cout << "sweep: stopped after " << c.new_rows << " new rows (--max-rows)\n";
        return false;
    }
    return true;
}

// Puts a finished row into renders.csv (appended, or in place of its stale
// line) and hands it on.
void add_row(SweepContext& c, const RowSink& sink, const std::vector<std::string>& row,
             std::shared_ptr<const ImageChannels> image) {
    c.renders.put(row);
    ++c.new_rows;
    sink.bar.update(c.planned ? std::min(1.0, c.new_rows / double(c.planned)) : 1.0);
    if (sink.on_rendered) {
        sink.on_rendered(row, std::move(image));
    }
}

// A method row's key columns.
std::vector<std::string> method_key(const ViewJob& job, const MethodRows& rows,
                                    const RowVariant& variant) {
    return {job.scene.name,
            job.view.name,
            rows.label,
            params_text(resolve_params(rows.method, variant.samples, rows.given)),
            std::to_string(variant.samples),
            std::to_string(variant.seed),
            std::to_string(variant.accumulate),
            csv_number(job.radius_scale)};
}

RenderSettings row_settings(const SweepContext& c, const ViewJob& job, const MethodRows& rows,
                            const RowVariant& variant) {
    RenderSettings s;
    s.width = job.reference.width;
    s.height = job.reference.height;
    s.method = rows.method.name;
    s.samples = variant.samples;
    s.seed = static_cast<std::uint32_t>(variant.seed);
    s.params = rows.given;
    s.timed_frames = c.options.frames;
    s.warmup_frames = c.options.warmup_frames;
    s.radius_scale = job.radius_scale;
    s.ssao_shading_normal = job.reference.shading_normal;
    s.view_channels = false; // the view's, not the row's: DIR/views/ (ensure_view_image)
    return s;
}

// The method row's image, rendered and written to its folder.
RenderOutput render_method_row(const SweepContext& c, const ViewJob& job, const RowTools& tools,
                               const MethodRows& rows, const RowVariant& variant,
                               const RenderSettings& s, const std::string& row_dir) {
    const ImageChannels& reference =
        tools.references.get(job.card, job.scene, job.reference, job.view, job.radius_scale);
    RenderOutput r = render_accumulated(tools.renderer, job.view, s, variant.accumulate,
                                        &reference.channel("AO"));
    nlohmann::json info = describe_render(s, r, tools.context, rows.method, job.scene, job.view,
                                          tools.references.file());
    info["view_image"] = view_image_file(tools.references.file()); // its shading of the reference
    if (rows.tuned) { // fitted against AO, from tuned.json
        info["row_kind"] = "tuned";
        info["reference_channel"] = "AO";
        info["tuned_from"] = c.plan.tuned.file.string();
    }
    write_render_outputs(c.out / row_dir, r, info,
                         parse_pictures(c.options.keep_maps, "--keep-maps"));
    return r;
}

// Renders one row unless renders.csv has it as today's code would make it;
// a row whose reference or limit alone changed keeps its image and is
// handed on to be scored again. False once --max-rows is reached.
bool render_row(SweepContext& c, const ViewJob& job, const RowTools& tools, const MethodRows& rows,
                const RowVariant& variant) {
    auto& [renderer, context, references, sink] = tools;
    std::vector<std::string> row = method_key(job, rows, variant);
    const std::vector<std::string>* old = c.renders.find(joined_key(row));
    const std::map<std::string, std::string> resolved =
        resolve_params(rows.method, variant.samples, rows.given);
    RowOrigin now{method_code_hash(rows.method, resolved, variant.samples), c.platform, "",
                  rows.limit_hash};
    const RowOrigin was = old ? origin_of(c.renders, *old) : RowOrigin{};
    const Judgement verdict =
        judge(old ? &was : nullptr, now, job.reference_keys, c.forced(rows.label));
    if (verdict.what == Freshness::Fresh) {
        return true;
    }
    if (!may_add_row(c)) {
        return false;
    }
    const profile::Scope stage("render row: in all (limit, render, outputs)");
    const RenderSettings s = row_settings(c, job, rows, variant);
    const ImageChannels& reference =
        references.get(job.card, job.scene, job.reference, job.view, job.radius_scale);
    now.reference_hash = reference.attribute("ssaobench.cache_key");
    ensure_view_image(c, renderer, job, s, references.file(), reference);
    const std::string limit = c.options.limit_samples > 0
                                  ? ensure_limit(c, renderer, job.scene, job.view, rows, s)
                                  : std::string();
    const std::string row_dir =
        DirNames{job.scene.name, job.view.name, job.radius_scale}.method_row(
            rows.file_stem(), variant.samples, variant.seed, variant.accumulate);
    row.insert(row.end(), {row_dir, references.file(), limit, now.code_hash, now.platform,
                           now.reference_hash, now.limit_hash});
    if (verdict.what != Freshness::New) {
        c.log.row(rows.label, verdict.cause);
    }
    if (verdict.what == Freshness::Rescore) { // its image stands: scored again from its file
        add_row(c, sink, row, nullptr);
        return true;
    }
    RenderOutput r = render_method_row(c, job, tools, rows, variant, s, row_dir);
    const bool printed_by_scorer = static_cast<bool>(sink.on_rendered);
    add_row(c, sink, row, std::make_shared<const ImageChannels>(std::move(r.image)));
    if (!printed_by_scorer) {
        std::printf("%-16s %-6s %-16s N=%-4d seed %d x%d: frame %.2f ms\n", job.scene.name.c_str(),
                    job.view.name.c_str(), rows.method.name.c_str(), variant.samples, variant.seed,
                    variant.accumulate, r.frame.median_ms);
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
void write_oracle_row(SweepContext& c, const ViewJob& job, FolderReferences& references,
                      const RowSink& sink, const FolderReferences::OracleFile& oracle) {
    const std::string& label = oracle.label;
    const std::vector<std::string> key_fields = oracle_key(job, label);
    const std::string row_dir =
        DirNames{job.scene.name, job.view.name, job.radius_scale}.oracle_row(label);
    const ImageChannels& reference =
        references.get(job.card, job.scene, job.reference, job.view, job.radius_scale);
    const nlohmann::json info = {
        {"row_kind", "oracle"},           {"oracle", label},
        {"image", oracle.file},           {"width", job.reference.width},
        {"height", job.reference.height}, {"ao_radius", job.reference.ao_radius_world},
        {"reference_channel", "AO"},      {"code_version", code_version()}};
    std::filesystem::create_directories(c.out / row_dir);
    write_text_atomically(c.out / row_dir / "render.json", info.dump(2) + "\n");
    std::vector<std::string> row = key_fields;
    row.insert(row.end(), {row_dir, references.file(), "", oracle.key, oracle.platform,
                           reference.attribute("ssaobench.cache_key"), ""});
    add_row(c, sink, row, nullptr);
}

// The view's oracle rows (samples 0), before its methods' rows; an oracle
// is computed (or read) only when one of its rows is missing.
bool render_oracle_rows(SweepContext& c, const ViewJob& job, FolderReferences& references,
                        const RowSink& sink) {
    if (!oracle_labels(c.options).empty()) { // the reference first, in references.csv too
        references.get(job.card, job.scene, job.reference, job.view, job.radius_scale);
    }
    for (const std::string& name : active_oracles(c.options)) {
        // Cheap when the files are there and in references.csv; recomputed
        // when they are gone, even for rows already scored.
        const auto files = references.oracles(job.card, job.scene, job.reference, job.view,
                                              job.radius_scale, name, c.options.thicknesses);
        for (const FolderReferences::OracleFile& oracle : files) {
            const std::vector<std::string>* old =
                c.renders.find(joined_key(oracle_key(job, oracle.label)));
            const RowOrigin was = old ? origin_of(c.renders, *old) : RowOrigin{};
            const Judgement verdict =
                judge(old ? &was : nullptr, {oracle.key, oracle.platform, "", ""},
                      job.reference_keys, false);
            if (verdict.what == Freshness::Fresh) {
                continue;
            }
            if (!may_add_row(c)) {
                return false;
            }
            if (verdict.what != Freshness::New) {
                c.log.row(oracle_row_method(oracle.label), verdict.cause);
            }
            write_oracle_row(c, job, references, sink, oracle);
        }
    }
    return true;
}

bool render_view(SweepContext& c, const ViewJob& job, const RowTools& tools) {
    if (shard_has_part(c.plan, "oracles") &&
        !render_oracle_rows(c, job, tools.references, tools.sink)) {
        return false;
    }
    for (const SsaoMethod* m : c.plan.methods) {
        if (!shard_has_part(c.plan, m->name)) {
            continue;
        }
        const Params given = c.plan.params.count(m->name) ? c.plan.params.at(m->name) : Params{};
        const MethodRows defaults{*m, m->name, given, false, limit_hash(c, *m, given)};
        std::map<Params, MethodRows> tuned_rows; // the tune's fits by N share their rows' kind
        for (bool tuned : {false, true}) {
            for (int n : c.options.samples) {
                const Params* fit =
                    tuned ? tuned_params_for(c.plan.tuned, m->name, job.scene.name, n) : nullptr;
                if (tuned && !fit) {
                    continue;
                }
                if (fit && !tuned_rows.count(*fit)) {
                    tuned_rows.emplace(*fit, MethodRows{*m, m->name + kTunedSuffix, *fit, true,
                                                        limit_hash(c, *m, *fit)});
                }
                const MethodRows& rows = tuned ? tuned_rows.at(*fit) : defaults;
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

// What a scene's rows are drawn with: its renderer and the GL context (both
// null with --references-only), the folder's references and where rows go.
struct SceneTools {
    Renderer* renderer;
    const GLContext* context;
    FolderReferences& references;
    const RowSink& sink;
};

// With --references-only: the view's reference and oracles into DIR.
void copy_view_references(const SweepContext& c, const ViewJob& job, FolderReferences& references) {
    references.get(job.card, job.scene, job.reference, job.view, job.radius_scale);
    if (!shard_has_part(c.plan, "oracles")) {
        return;
    }
    for (const std::string& name : active_oracles(c.options)) {
        references.oracles(job.card, job.scene, job.reference, job.view, job.radius_scale, name,
                           c.options.thicknesses);
    }
}

// Every view of the scene in the plan, at each radius scale; false once
// --max-rows is reached.
bool render_scene(SweepContext& c, const SceneCard& card, const Scene& scene,
                  const SceneTools& tools) {
    for (const double radius_scale : c.options.radius_scales) {
        const ReferenceSettings rs = reference_settings(c, card, scene, radius_scale);
        const int views = std::min<int>(c.options.views, static_cast<int>(scene.views.size()));
        for (int vi = 0; vi < views; ++vi) {
            const View& view = scene.views[static_cast<std::size_t>(vi)];
            if (!in_shard(c.plan, scene.name, view.name, radius_scale)) {
                continue;
            }
            const ViewJob job{card, scene,        view,
                              rs,   radius_scale, serving_reference_keys(scene, view, rs)};
            if (c.options.references_only) {
                copy_view_references(c, job, tools.references);
            } else if (!render_view(
                           c, job,
                           {*tools.renderer, *tools.context, tools.references, tools.sink})) {
                return false;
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

void render_sweep(const SweepOptions& o, const SweepPlan& plan, ReferenceSource& source,
                  const RowCallback& on_rendered) {
    std::filesystem::create_directories(std::filesystem::path(o.out) / "rows");
    const std::filesystem::path renders_csv = std::filesystem::path(o.out) / "renders.csv";
    KeyedTable renders(renders_csv, renders_columns());
    RedoneLog log;
    profile::Sequence stage("GL context");
    const auto context = o.references_only ? nullptr : GLContext::create(parse_gl_backend(o.gl));
    stage.stop();
    SweepContext c{o, plan, o.out, renders, context ? gl_platform(*context) : "", log, 0, 0};
    const std::size_t planned = planned_rows(o, plan);
    c.planned = planned > renders.size() ? planned - renders.size() : 0;
    FolderReferences references(c.out, source);
    copy_tuned(plan.tuned, c.out);
    const auto programs = context ? std::make_shared<SsaoPrograms>() : nullptr;
    ProgressBar bar(o.references_only ? "references" : "sweep");
    const RowSink sink{bar, on_rendered};
    for (const SceneCard& card : plan.cards) {
        if (plan.shard && plan.shard->scene != card.name) {
            continue;
        }
        stage.next("scene: load");
        const Scene scene = load_scene(card);
        source.begin_scene(card, scene);
        stage.next("scene: GL upload and programs");
        std::unique_ptr<Renderer> renderer =
            context ? std::make_unique<Renderer>(*context, scene, programs) : nullptr;
        stage.stop();
        if (!render_scene(c, card, scene, {renderer.get(), context.get(), references, sink})) {
            break;
        }
    }
    renders.flush();
    log.print();
    std::cout << "sweep: " << c.new_rows << " new renders, " << renders.size() << " in "
              << renders_csv.string() << "\n";
}

} // namespace ssao
