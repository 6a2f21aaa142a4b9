// `ssaobench reference`: renders (or takes from the cache) the AO reference
// of one view of a scene, as one multi-channel EXR plus an AO preview PNG.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include <tbb/global_control.h>

#include "ao_reference.h"
#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "progress.h"
#include "reference_cache.h"
#include "scene_library.h"
#include "system_info.h"

namespace ssao {

namespace {

struct ReferenceOptions {
    std::string scene;
    std::string view = "0";
    int rays = 256;
    int batches = 16;
    std::optional<double> radius; // default: the card's
    std::optional<int> width;
    std::optional<int> height;
    int threads = 0;
    std::uint64_t seed = 0;
    bool obscurance = false;
    std::string cache_dir = default_cache_dir().string();
    bool no_cache = false;
    std::string out;
    std::string cards_dir = default_cards_dir().string();
};

nlohmann::json view_json(const View& v) {
    return {{"name", v.name},
            {"eye", {v.eye.x, v.eye.y, v.eye.z}},
            {"target", {v.target.x, v.target.y, v.target.z}},
            {"up", {v.up.x, v.up.y, v.up.z}},
            {"fov_y_deg", v.fov_y_deg},
            {"near", v.near},
            {"far", v.far}};
}

void annotate(ImageChannels& image, const SceneCard& card, const Scene& scene, const View& view,
              const ReferenceSettings& s, const ReferenceStats& stats, int threads,
              const std::string& key) {
    auto& a = image.attributes;
    a["ssaobench.kind"] = "reference";
    a["ssaobench.version"] = code_version();
    a["ssaobench.reference_version"] = std::to_string(kReferenceAlgorithmVersion);
    a["ssaobench.cache_key"] = key;
    a["scene.name"] = scene.name;
    a["scene.card"] = card.json.dump();
    a["scene.triangles"] = std::to_string(scene.triangles.size());
    a["scene.dropped_degenerate"] = std::to_string(scene.stats.dropped_degenerate);
    a["view"] = view_json(view).dump();
    a["reference.ao_radius"] = std::to_string(s.ao_radius_world);
    a["reference.rays"] = std::to_string(s.rays) + " per pixel per definition (cosine, uniform)";
    a["reference.batches"] = std::to_string(s.batches);
    a["reference.seed"] = std::to_string(s.seed);
    a["reference.definitions"] =
        "AO: cosine-weighted (1/pi) int V cos; AO_uniform: uniform (1/2pi) int V (paper Eq. 8)" +
        std::string(s.obscurance ? "; obscurance(_uniform): 1 - mean W(t), W = 1 - t^2/R^2" : "");
    a["reference.seconds"] = std::to_string(stats.seconds);
    a["reference.rays_per_second"] = std::to_string(stats.rays_per_second());
    a["reference.threads"] = threads > 0 ? std::to_string(threads) : "all";
    a["embree.version"] = embree_version();
    a["cpu.model"] = cpu_model();
    a["cpu.isa"] = cpu_instruction_set();
}

void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to) {
    write_atomically(to, [&](const std::filesystem::path& tmp) {
        std::filesystem::copy_file(from, tmp, std::filesystem::copy_options::overwrite_existing);
    });
}

// One scene, several views: the scene is loaded and its BVH built once.
class ReferenceJob {
  public:
    ReferenceJob(const ReferenceOptions& o, const SceneCard& card, const Scene& scene,
                 const ReferenceSettings& s)
        : o_(o), card_(card), scene_(scene), settings_(s) {}

    void run(const View& view, const std::filesystem::path& out) {
        const std::string key = reference_cache_key(scene_, view, settings_);
        const std::filesystem::path cached = reference_cache_path(o_.cache_dir, scene_, view, key);
        if (!o_.no_cache && std::filesystem::exists(cached)) {
            const ImageChannels image = read_exr(cached); // a damaged entry is an error, not a hit
            copy_file_atomically(cached, out);
            write_preview(image, out);
            std::cout << "reference " << scene_.name << " view " << view.name << ": cache hit "
                      << cached.string() << "\nwrote " << out.string() << "\n";
            return;
        }
        if (!embree_) {
            embree_ = std::make_unique<EmbreeScene>(scene_, o_.threads);
        }
        ReferenceStats stats;
        ProgressBar bar("reference " + scene_.name + " view " + view.name);
        ImageChannels image =
            render_reference(*embree_, view, settings_, stats, [&](double f) { bar.update(f); });
        bar.finish();
        annotate(image, card_, scene_, view, settings_, stats, o_.threads, key);
        if (!o_.no_cache) {
            std::filesystem::create_directories(cached.parent_path());
            write_exr(image, cached);
            copy_file_atomically(cached, out);
        } else {
            write_exr(image, out);
        }
        write_preview(image, out);
        std::printf("reference %s view %s: %zu triangles, %dx%d, %d rays/pixel/definition, "
                    "%.2f s, %.1f M rays/s, mean AO %.4f, mean AO_uniform %.4f\nwrote %s\n",
                    scene_.name.c_str(), view.name.c_str(), scene_.triangles.size(),
                    settings_.width, settings_.height, settings_.rays, stats.seconds,
                    stats.rays_per_second() / 1e6, image.covered_mean("AO"),
                    image.covered_mean("AO_uniform"), out.string().c_str());
    }

  private:
    static void write_preview(const ImageChannels& image, const std::filesystem::path& out) {
        std::filesystem::path png = out;
        write_png_grey(png.replace_extension(".png"), image.channel("AO"), image.width,
                       image.height, &image.channel("mask"));
    }

    const ReferenceOptions& o_;
    const SceneCard& card_;
    const Scene& scene_;
    ReferenceSettings settings_;
    std::unique_ptr<EmbreeScene> embree_;
};

void run_reference(const ReferenceOptions& o) {
    const std::filesystem::path out(o.out);
    if (out.extension() != ".exr") {
        throw InputError("--out " + o.out + ": expected a file name ending in .exr");
    }
    const SceneCard card = resolve_scene_card(o.scene, o.cards_dir);
    ReferenceSettings s;
    s.width = o.width.value_or(card.resolution.x);
    s.height = o.height.value_or(card.resolution.y);
    s.ao_radius_world = o.radius.value_or(card.ao_radius_world);
    s.rays = o.rays;
    s.batches = o.batches;
    s.seed = o.seed;
    s.obscurance = o.obscurance;
    validate(s); // before the (possibly slow) load
    const Scene scene = load_scene(card);
    std::unique_ptr<tbb::global_control> limit;
    if (o.threads > 0) {
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      o.threads);
    }
    if (!out.parent_path().empty()) {
        std::filesystem::create_directories(out.parent_path());
    }
    ReferenceJob job(o, card, scene, s);
    if (o.view != "all") {
        job.run(select_view(scene, o.view), out);
        return;
    }
    for (const View& view : scene.views) {
        job.run(view, out.parent_path() / (out.stem().string() + "-" + view.name + ".exr"));
    }
}

} // namespace

Subcommand add_reference_command(CLI::App& app) {
    auto o = std::make_shared<ReferenceOptions>();
    CLI::App* sub = app.add_subcommand(
        "reference", "Render the path-traced AO reference of one view (Embree, all cores)");
    sub->add_option("--scene", o->scene, "Built-in scene name, card name or card path")->required();
    sub->add_option("--view", o->view,
                    "View index or name; 'all' writes every view, as OUT-<view>.exr")
        ->capture_default_str();
    sub->add_option("--rays", o->rays, "AO rays per pixel, for each definition")
        ->capture_default_str();
    sub->add_option("--batches", o->batches,
                    "Independently scrambled batches for the standard error (>= 8)")
        ->capture_default_str();
    sub->add_option("--radius", o->radius, "AO radius in world units (default: the card's)");
    sub->add_option("--width", o->width, "Image width (default: the card's)");
    sub->add_option("--height", o->height, "Image height (default: the card's)");
    sub->add_option("--threads", o->threads, "Worker threads (0: all cores)")
        ->capture_default_str();
    sub->add_option("--seed", o->seed, "Seed of the per-pixel scrambling")->capture_default_str();
    sub->add_flag("--obscurance", o->obscurance,
                  "Also write the obscurance with falloff 1 - t^2/R^2 (closest hits: slower)");
    sub->add_option("--cache", o->cache_dir, "Reference cache folder")->capture_default_str();
    sub->add_flag("--no-cache", o->no_cache, "Neither read nor write the cache");
    sub->add_option("--cards", o->cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_option("--out", o->out, "Output EXR (a preview PNG of AO is written beside it)")
        ->required();
    return {sub, [o] { run_reference(*o); }};
}

} // namespace ssao
