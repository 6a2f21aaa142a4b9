#include "bench/sweep/plan.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>

#include "bench/sweep/row_outputs.h"
#include "common/error.h"
#include "reference/oracle_catalogue.h"
#include "reference/reference_settings.h"
#include "renderers/ssao/method_file.h"
#include "scenes/scene_library.h"

namespace ssao {

namespace {

using Params = MethodParams;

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

// The options that size the images and the references, named as the
// command line names them (before anything is written: the reference's own
// check would name no option, and come after the folder's manifest).
void validate_sizes(const SweepOptions& o) {
    for (const auto& [flag, value] : {std::pair{"--width", o.width}, {"--height", o.height}}) {
        if (value && (*value < 1 || *value > 16384)) {
            throw InputError(std::string(flag) + " " + std::to_string(*value) +
                             ": expected 1 to 16384 pixels");
        }
    }
    const int batches = ReferenceSettings{}.batches;
    if (o.ref_rays < batches || o.ref_rays > (1 << 20)) {
        throw InputError("--ref-rays " + std::to_string(o.ref_rays) + ": expected " +
                         std::to_string(batches) + " (one per batch) to 1048576 rays per pixel");
    }
    if (o.render_only && o.references_only) {
        throw InputError("--render-only and --references-only: give one of them (the render "
                         "part, or the references for it)");
    }
}

// A --param names a method the sweep renders, and one of its parameters.
void validate_param_methods(const std::map<std::string, Params>& params,
                            const std::vector<const SsaoMethod*>& methods) {
    for (const auto& [name, p] : params) {
        find_ssao_method(name);
        const bool swept = std::any_of(methods.begin(), methods.end(),
                                       [&](const SsaoMethod* m) { return m->name == name; });
        if (!swept) {
            throw InputError("--param " + name + "." + p.begin()->first + "=" + p.begin()->second +
                             ": " + name + " is not swept (add it to --methods)");
        }
    }
}

void validate_options(const SweepOptions& o, const std::vector<const SsaoMethod*>& methods,
                      const std::map<std::string, Params>& params) {
    if (o.scenes.empty()) {
        throw InputError("--scenes: at least one scene");
    }
    validate_sizes(o);
    validate_param_methods(params, methods);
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
// The shard that --shard names, checked against the plan's.
SweepShard planned_shard(const SweepOptions& o, const SweepPlan& plan);

} // namespace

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

std::size_t planned_rows(const SweepOptions& o, const SweepPlan& plan) {
    std::size_t planned = 0;
    const std::size_t radius_scales = plan.shard ? 1 : o.radius_scales.size();
    const std::size_t per_count =
        static_cast<std::size_t>(o.seeds) * o.accumulate.size() * radius_scales;
    for (const SceneCard& card : plan.cards) {
        if (plan.shard && plan.shard->scene != card.name) {
            continue;
        }
        const std::size_t views =
            plan.shard
                ? 1
                : std::min<std::size_t>(static_cast<std::size_t>(o.views), card.views.size());
        for (const SsaoMethod* m : plan.methods) {
            for (int n : o.samples) {
                const std::size_t kinds =
                    tuned_params_for(plan.tuned, m->name, card.name, n) ? 2 : 1;
                planned += n >= m->min_samples && shard_has_part(plan, m->name)
                               ? kinds * views * per_count
                               : 0;
            }
        }
        planned +=
            shard_has_part(plan, "oracles") ? views * radius_scales * oracle_labels(o).size() : 0;
    }
    return planned;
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

// --redo names methods of the sweep (or their tuned rows).
void validate_redo(const SweepOptions& o, const std::vector<const SsaoMethod*>& methods) {
    for (const std::string& name : o.redo) {
        const bool swept = std::any_of(methods.begin(), methods.end(), [&](const SsaoMethod* m) {
            return name == m->name || name == m->name + kTunedSuffix;
        });
        if (!swept) {
            throw InputError("--redo " + name + ": not a method of this sweep (--methods)");
        }
    }
}

namespace {

// Says once per tuned method which of its rows' sample counts use a fit at
// another N (the tune has none at theirs).
void report_tuned_samples(const TunedParams& tuned, const std::vector<const SsaoMethod*>& methods,
                          const std::vector<int>& samples) {
    for (const SsaoMethod* m : methods) {
        std::string moved;
        for (int n : samples) {
            const int used = tuned_samples_for(tuned, m->name, n);
            if (used != 0 && used != n) {
                moved += (moved.empty() ? "" : ", ") + std::to_string(n) + " uses " +
                         std::to_string(used);
            }
        }
        if (!moved.empty()) {
            std::cout << "sweep: " << m->name << kTunedSuffix << ": tuned.json has no fit at "
                      << "some sample counts; the nearest is used (" << moved << ")\n";
        }
    }
}

} // namespace

SweepPlan plan_sweep(const SweepOptions& o) {
    load_methods(o.method_files, o.method_dirs);
    SweepPlan plan{selected_methods(o.methods), method_params(o.params), {}, {}, {}};
    validate_options(o, plan.methods, plan.params);
    validate_redo(o, plan.methods);
    if (!o.tuned.empty()) {
        plan.tuned = read_tuned(o.tuned, o.tuned_variant);
        report_tuned_samples(plan.tuned, plan.methods, o.samples);
    }
    for (const std::string& scene_name : o.scenes) {
        plan.cards.push_back(resolve_scene_card(scene_name, o.cards_dir, o.scene_root));
    }
    if (!o.shard.empty()) {
        plan.shard = planned_shard(o, plan);
    }
    return plan;
}

} // namespace ssao
