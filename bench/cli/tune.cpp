// `ssaobench tune`: each method at its best parameters, fitted on other
// scenes and scored on held-out ones and on a test set no search sees
// (bench/tune/cross_validation.h), for every sample count, objective and
// calibration asked for (a variant each). Writes DIR/tuned.json after each
// method and variant (a rerun with the same settings keeps what is done, and
// one with other variants adds them); `sweep --tuned DIR/tuned.json` renders
// the tuned variants.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/cli/commands.h"
#include "bench/cli/method_options.h"
#include "bench/sweep/plan.h"
#include "bench/sweep/reference_tracer.h"
#include "bench/tune/cross_validation.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "reference/reference_cache.h"
#include "reference/system_info.h"
#include "renderers/gl/gl_context.h"
#include "scenes/scene_library.h"

namespace ssao {

namespace {

struct TuneCommandOptions {
    MethodSources method_sources;
    std::vector<std::string> methods{"all"};
    std::vector<std::string> scenes;
    std::vector<std::string> test_scenes;
    std::vector<std::string> bounds; // METHOD.KEY=LO:HI
    std::vector<std::string> params; // METHOD.KEY=VALUE, kept fixed
    std::vector<std::string> objectives{"rmse_ao"};
    std::vector<std::string> calibrations{"affine"};
    std::vector<int> samples{64};
    int width = 256;
    int height = 256;
    int views = 0; // 0: every view
    int ref_rays = 256;
    std::string normal = "geometric";
    int max_evaluations = 80;
    double f_tolerance = tune::SearchOptions{}.f_tolerance;
    int scan = 0;
    bool no_self = false;
    std::string gl = "auto";
    std::string cache_dir = default_cache_dir().string();
    std::string cards_dir = default_cards_dir().string();
    std::string scene_root = default_scene_root().string();
    std::string out;
};

// One scene of the study: what its views' renders and references need.
struct StudyScene {
    SceneCard card;
    Scene scene;
    std::unique_ptr<Renderer> renderer;
    std::vector<ImageChannels> references;
};

std::vector<const SsaoMethod*> tune_methods(const std::vector<std::string>& names) {
    std::vector<const SsaoMethod*> out;
    for (const SsaoMethod& m : ssao_methods()) {
        if (names == std::vector<std::string>{"all"} ||
            std::find(names.begin(), names.end(), m.name) != names.end()) {
            out.push_back(&m);
        }
    }
    for (const std::string& n : names) {
        if (n != "all") {
            find_ssao_method(n); // InputError naming an unknown one
        }
    }
    return out;
}

void check_lists(const TuneCommandOptions& o) {
    for (int n : o.samples) {
        if (n < 1 || n > kMaxSamples) {
            throw InputError("--samples " + std::to_string(n) + ": expected 1 to " +
                             std::to_string(kMaxSamples));
        }
    }
    const auto check = [](const std::vector<std::string>& given,
                          const std::vector<std::string>& known, const std::string& option) {
        for (const std::string& g : given) {
            if (std::find(known.begin(), known.end(), g) == known.end()) {
                std::string list;
                for (const std::string& k : known) {
                    list += (list.empty() ? "" : ", ") + k;
                }
                throw InputError(option + " " + g + ": expected one of " + list);
            }
        }
    };
    check(o.objectives, tune::objective_names(), "--objective");
    check(o.calibrations, tune::calibration_names(), "--calibration");
    for (const std::string& t : o.test_scenes) {
        if (std::find(o.scenes.begin(), o.scenes.end(), t) != o.scenes.end()) {
            throw InputError("--test-scenes " + t +
                             ": also in --scenes; a test scene is one "
                             "that no search sees");
        }
    }
}

tune::TuneOptions parse_options(const TuneCommandOptions& o,
                                const std::vector<const SsaoMethod*>& methods) {
    check_lists(o);
    tune::TuneOptions t;
    if (o.samples.empty() || o.objectives.empty() || o.calibrations.empty() || o.width < 8 ||
        o.height < 8 || o.views < 0 || o.max_evaluations < 3) {
        throw InputError("--samples, --objective and --calibration (at least one each), --width "
                         "and --height (8 or more), --views (0: all) and --max-evaluations (3 or "
                         "more) out of range");
    }
    t.objective = {o.objectives[0],      o.samples[0], o.width, o.height, o.calibrations[0], 0,
                   o.normal == "shading"};
    if (o.normal != "geometric" && o.normal != "shading") {
        throw InputError("--normal " + o.normal + ": expected geometric or shading");
    }
    t.search.max_evaluations = o.max_evaluations;
    if (!(o.f_tolerance >= 0)) {
        throw InputError("--f-tolerance: expected a number >= 0");
    }
    t.search.f_tolerance = o.f_tolerance;
    t.self_fits = !o.no_self;
    t.test_scenes = o.test_scenes;
    if (o.scan < 0 || o.scan == 1 || o.scan > 1000) {
        throw InputError("--scan " + std::to_string(o.scan) + ": expected 0 (none) or 2 to 1000");
    }
    t.scan_points = o.scan;
    for (const std::string& item : o.bounds) {
        tune::parse_bound_override(item, t.bounds);
    }
    for (const std::string& item : o.params) {
        const MethodParamFlag f = parse_method_param_flag(item);
        t.fixed[f.method][f.key] = f.value;
    }
    for (const auto& [name, keys] : t.bounds) {
        find_ssao_method(name); // InputError naming an unknown method
    }
    for (const auto& [name, keys] : t.fixed) {
        find_ssao_method(name);
    }
    for (const SsaoMethod* m : methods) {
        tune::search_box(*m, t); // bad bounds: before any work
        for (int n : o.samples) {
            resolve_params(*m, std::max(n, m->min_samples),
                           t.fixed.count(m->name) ? t.fixed.at(m->name) : tune::Params{});
        }
    }
    return t;
}

nlohmann::json settings_json(const TuneCommandOptions& o) {
    return {{"scenes", o.scenes},     {"test_scenes", o.test_scenes},
            {"width", o.width},       {"height", o.height},
            {"views", o.views},       {"reference_rays", o.ref_rays},
            {"normal", o.normal},     {"params", o.params},
            {"bounds", o.bounds},     {"max_evaluations", o.max_evaluations},
            {"self_fits", !o.no_self}};
}

// The study's scenes with their renderers and references (traced or cached).
std::vector<std::unique_ptr<StudyScene>> load_study(const TuneCommandOptions& o,
                                                    const GLContext& context,
                                                    const std::vector<const SsaoMethod*>& methods) {
    std::vector<std::unique_ptr<StudyScene>> study;
    const auto programs = std::make_shared<SsaoPrograms>();
    std::vector<std::string> names = o.scenes;
    names.insert(names.end(), o.test_scenes.begin(), o.test_scenes.end());
    for (const std::string& name : names) {
        auto s = std::make_unique<StudyScene>();
        s->card = resolve_scene_card(name, o.cards_dir, o.scene_root);
        s->scene = load_scene(s->card);
        ReferenceSettings rs;
        rs.width = o.width;
        rs.height = o.height;
        rs.rays = o.ref_rays;
        rs.ao_radius_world = s->scene.ao_radius_world;
        rs.shading_normal = o.normal == "shading";
        rs.obscurance = references_need_obscurance(methods); // as the sweep's, to share its cache
        validate(rs);
        ReferenceTracer source(s->card, s->scene, rs, o.cache_dir, 0);
        const std::size_t views = o.views == 0
                                      ? s->scene.views.size()
                                      : std::min<std::size_t>(o.views, s->scene.views.size());
        for (std::size_t v = 0; v < views; ++v) {
            s->references.push_back(source.get(s->scene.views[v]).image);
        }
        s->renderer = std::make_unique<Renderer>(context, s->scene, programs);
        study.push_back(std::move(s));
    }
    return study;
}

std::vector<tune::TuneView> study_views(const std::vector<std::unique_ptr<StudyScene>>& study) {
    std::vector<tune::TuneView> views;
    for (const auto& s : study) {
        for (std::size_t v = 0; v < s->references.size(); ++v) {
            views.push_back(
                {s->scene.name, &s->scene.views[v], s->renderer.get(), &s->references[v]});
        }
    }
    return views;
}

// The tuned.json a rerun continues, or a new one; InputError when DIR holds
// a tune of other settings.
nlohmann::json open_tuned(const std::filesystem::path& file, const nlohmann::json& settings) {
    if (!std::filesystem::exists(file)) {
        return {{"format", "ssaobench tuned 2"},
                {"settings", settings},
                {"methods", nlohmann::json::object()}};
    }
    std::ifstream in(file);
    nlohmann::json tuned;
    try {
        tuned = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(file.string() + ": not JSON (" + e.what() + ")");
    }
    if (tuned.value("format", "") != "ssaobench tuned 2") {
        throw InputError(file.string() + ": not a tuned.json of this version (format '" +
                         tuned.value("format", "") + "'); choose another --out");
    }
    if (tuned.value("settings", nlohmann::json()) != settings) {
        throw InputError(file.string() + ": made with other settings (" +
                         tuned.value("settings", nlohmann::json()).dump() +
                         "); rerun them or choose another --out");
    }
    return tuned;
}

void print_summary(const tune::MethodTuning& t) {
    double defaults = 0, calibrated = 0, held_out = 0;
    int folds = 0;
    for (const tune::Fit& f : t.folds) {
        if (!std::isnan(f.rmse_held_out)) {
            defaults += f.rmse_default;
            calibrated += f.rmse_default_calibrated;
            held_out += f.rmse_held_out;
            ++folds;
        }
    }
    const std::string key = tune::variant_key(t.objective);
    if (folds > 0) {
        std::printf("tune: %-16s %s mean held-out RMSE: defaults %.4f, calibrated %.4f, tuned "
                    "%.4f (%d folds)\n",
                    t.method.c_str(), key.c_str(), defaults / folds, calibrated / folds,
                    held_out / folds, folds);
    }
    double test = 0;
    for (const tune::Fit& f : t.test) {
        test += f.rmse_held_out * f.rmse_held_out;
    }
    if (!t.test.empty()) {
        std::printf("tune: %-16s %s test-set RMSE (root mean over %zu scenes): tuned %.4f\n",
                    t.method.c_str(), key.c_str(), t.test.size(),
                    std::sqrt(test / static_cast<double>(t.test.size())));
    }
    std::printf("tune: %-16s %s %d renders in %.1f s\n", t.method.c_str(), key.c_str(), t.renders,
                t.seconds);
    std::fflush(stdout);
}

// Every variant asked for: each sample count under each objective and
// calibration.
std::vector<tune::ObjectiveSettings> variants(const TuneCommandOptions& o,
                                              const tune::ObjectiveSettings& first) {
    std::vector<tune::ObjectiveSettings> out;
    for (int n : o.samples) {
        for (const std::string& objective : o.objectives) {
            for (const std::string& calibration : o.calibrations) {
                tune::ObjectiveSettings s = first;
                s.samples = n;
                s.objective = objective;
                s.calibration = calibration;
                out.push_back(s);
            }
        }
    }
    return out;
}

void run_tune(const TuneCommandOptions& o) {
    if (o.scenes.empty()) {
        throw InputError("--scenes: at least one scene");
    }
    load_method_sources(o.method_sources);
    const std::vector<const SsaoMethod*> methods = tune_methods(o.methods);
    tune::TuneOptions options = parse_options(o, methods);
    const std::filesystem::path file = std::filesystem::path(o.out) / "tuned.json";
    nlohmann::json tuned = open_tuned(file, settings_json(o));
    const auto context = GLContext::create(parse_gl_backend(o.gl));
    const auto study = load_study(o, *context, methods);
    const std::vector<tune::TuneView> views = study_views(study);
    std::filesystem::create_directories(o.out);
    for (const tune::ObjectiveSettings& variant : variants(o, options.objective)) {
        options.objective = variant;
        const std::string key = tune::variant_key(variant);
        for (const SsaoMethod* m : methods) {
            nlohmann::json& entry = tuned["methods"][m->name]["variants"];
            if (entry.contains(key)) {
                std::cout << "tune: " << m->name << " " << key << " already in " << file.string()
                          << "\n";
                continue;
            }
            const tune::MethodTuning t =
                tune::tune_method(*m, views, options, [&](const std::string& line) {
                    std::cout << "tune: " << key << " " << line << "\n" << std::flush;
                });
            print_summary(t);
            entry[key] = tune::to_json(t);
            tuned["code_version"] = code_version();
            write_text_atomically(file, tuned.dump(2) + "\n");
        }
    }
    std::cout << "tune: " << tuned["methods"].size() << " methods in " << file.string() << "\n";
}

} // namespace

Subcommand add_tune_command(CLI::App& app) {
    auto o = std::make_shared<TuneCommandOptions>();
    CLI::App* sub = app.add_subcommand(
        "tune", "Fit each method's parameters and a calibration against the reference, leave "
                "one scene out (BOBYQA); writes DIR/tuned.json for sweep --tuned");
    add_method_source_options(sub, o->method_sources);
    sub->add_option("--methods", o->methods, "Methods, or 'all'")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--scenes", o->scenes,
                    "Training scenes: the folds (built-in names, card names or paths)")
        ->required()
        ->delimiter(',');
    sub->add_option("--test-scenes", o->test_scenes,
                    "Test scenes: no search sees them; the fit on all training scenes is scored "
                    "on each")
        ->delimiter(',');
    sub->add_option("--params", o->bounds,
                    "Search bounds METHOD.KEY=LO:HI, replacing the registry's (a number "
                    "parameter that is not searched by default becomes searched)")
        ->delimiter(',');
    sub->add_option("--param", o->params,
                    "METHOD.KEY=VALUE, kept fixed (a searched parameter so set is not searched)");
    sub->add_option("--objective", o->objectives,
                    "rmse_ao (raw AO), rmse_ao_blurred, rmse_shaded, or ssim_shaded (1 - SSIM of "
                    "the shaded frame), against the reference; a list tunes each")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--calibration", o->calibrations,
                    "affine: also fit ao' = clamp(a ao + b) in closed form at every point; "
                    "offset: the same with a = 1 (keeps the contrast); none; a list tunes each")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--samples", o->samples,
                    "Samples per pixel of every render; a list (16,32,64,256) fits each")
        ->delimiter(',')
        ->capture_default_str();
    sub->add_option("--width", o->width, "Image width")->capture_default_str();
    sub->add_option("--height", o->height, "Image height")->capture_default_str();
    sub->add_option("--views", o->views, "Views per scene (the first K; 0: all)")
        ->capture_default_str();
    sub->add_option("--ref-rays", o->ref_rays, "Reference rays per pixel")->capture_default_str();
    sub->add_option("--normal", o->normal, "geometric or shading (as sweep --normal)")
        ->capture_default_str();
    sub->add_option("--max-evaluations", o->max_evaluations, "Objective evaluations per search")
        ->capture_default_str();
    sub->add_option("--f-tolerance", o->f_tolerance,
                    "Stop a search when a step changes the RMSE by less than this (0: only when "
                    "the parameters settle)")
        ->capture_default_str();
    sub->add_option("--scan", o->scan,
                    "Also scan each searched parameter at this many points through the fit on "
                    "all scenes (tuned.json 'scans': the objective's landscape, a check of the "
                    "search)")
        ->capture_default_str();
    sub->add_flag("--no-self", o->no_self,
                  "Skip the fits of each scene on itself (the optimistic bound)");
    sub->add_option("--gl", o->gl, "GL platform: auto, egl or osmesa")->capture_default_str();
    sub->add_option("--cache", o->cache_dir, "Reference cache folder")->capture_default_str();
    sub->add_option("--cards", o->cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_option("--scene-root", o->scene_root, kSceneRootHelp)->capture_default_str();
    sub->add_option("--out", o->out, "Output folder (tuned.json)")->required();
    return {sub, [o] { run_tune(*o); }};
}

} // namespace ssao
