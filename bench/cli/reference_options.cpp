#include "bench/cli/reference_options.h"
#include <chrono>

#include <iostream>

#include "bench/cli/commands.h"
#include "common/error.h"

namespace ssao {

void add_reference_options(CLI::App* sub, ReferenceOptions& o) {
    sub->add_option("--scene", o.scene, "Built-in scene name, card name or card path")->required();
    sub->add_option("--view", o.view,
                    "View index or name; 'all' writes every view, as OUT-<view>.exr")
        ->capture_default_str();
    sub->add_option("--rays", o.rays, "AO rays per pixel, for each definition")
        ->capture_default_str();
    sub->add_option("--batches", o.batches,
                    "Independently scrambled batches for the standard error (>= 8)")
        ->capture_default_str();
    sub->add_option("--radius", o.radius, "AO radius in world units (default: the card's)");
    sub->add_option("--width", o.width, "Image width (default: the card's)");
    sub->add_option("--height", o.height, "Image height (default: the card's)");
    sub->add_option("--threads", o.threads, "Worker threads (0: all cores)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    sub->add_option("--seed", o.seed, "Seed of the per-pixel scrambling")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    sub->add_flag("--obscurance", o.obscurance,
                  "Also write the obscurance with falloff 1 - t^2/R^2 (closest hits: slower)");
    sub->add_option("--normal", o.normal,
                    "The AO rays' hemisphere: geometric (default) or shading (as Cycles; rays "
                    "below the geometric surface count as blocked)")
        ->capture_default_str();
    sub->add_option("--cache", o.cache_dir, "Reference cache folder")->capture_default_str();
    sub->add_flag("--no-cache", o.no_cache, "Neither read nor write the cache");
    sub->add_option("--cards", o.cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_option("--scene-root", o.scene_root, kSceneRootHelp)->capture_default_str();
    sub->add_option("--out", o.out, "Output EXR (a preview PNG of AO is written beside it)")
        ->required();
}

bool parse_normal(const std::string& normal) {
    if (normal != "geometric" && normal != "shading") {
        throw InputError("--normal " + normal + ": expected geometric or shading");
    }
    return normal == "shading";
}

ReferenceSettings reference_settings(const ReferenceOptions& o, const SceneCard& card) {
    if (std::filesystem::path(o.out).extension() != ".exr") {
        throw InputError("--out " + o.out + ": expected a file name ending in .exr");
    }
    ReferenceSettings s;
    s.width = o.width.value_or(card.resolution.x);
    s.height = o.height.value_or(card.resolution.y);
    s.ao_radius_world = o.radius.value_or(card.ao_radius_world);
    s.rays = o.rays;
    s.batches = o.batches;
    s.seed = o.seed;
    s.obscurance = o.obscurance;
    s.shading_normal = parse_normal(o.normal);
    validate(s);
    return s;
}

ReferenceRun prepare_reference_run(const ReferenceOptions& o) {
    ReferenceRun run{resolve_scene_card(o.scene, o.cards_dir, o.scene_root), {}, {}};
    run.settings = reference_settings(o, run.card);
    const auto start = std::chrono::steady_clock::now();
    run.scene = load_scene(run.card);
    run.load_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (const std::string note = dropped_geometry_note(run.scene.name, run.scene.stats);
        !note.empty()) {
        std::cerr << note << "\n";
    }
    const std::filesystem::path out(o.out);
    if (!out.parent_path().empty()) {
        std::filesystem::create_directories(out.parent_path());
    }
    return run;
}

std::unique_ptr<tbb::global_control> limit_threads(int threads) {
    if (threads <= 0) {
        return nullptr;
    }
    return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                 threads);
}

std::filesystem::path output_path(const std::filesystem::path& out, const std::string& suffix) {
    if (suffix.empty()) {
        return out;
    }
    return out.parent_path() / (out.stem().string() + "-" + suffix + ".exr");
}

} // namespace ssao
