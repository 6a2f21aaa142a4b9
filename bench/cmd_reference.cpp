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
#include "reference_source.h"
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
        : source_(card, scene, s,
                  o.no_cache ? std::filesystem::path() : std::filesystem::path(o.cache_dir),
                  o.threads),
          scene_(scene), settings_(s) {}

    void run(const View& view, const std::filesystem::path& out) {
        const ReferenceSource::Result r = source_.get(view);
        if (r.cached.empty()) {
            write_exr(r.image, out);
        } else {
            copy_file_atomically(r.cached, out);
        }
        std::filesystem::path png = out;
        write_png_grey(png.replace_extension(".png"), r.image.channel("AO"), r.image.width,
                       r.image.height, &r.image.channel("mask"));
        if (r.cache_hit) {
            std::cout << "reference " << scene_.name << " view " << view.name << ": cache hit "
                      << r.cached.string() << "\nwrote " << out.string() << "\n";
            return;
        }
        std::printf("reference %s view %s: %zu triangles, %dx%d, %d rays/pixel/definition, "
                    "%.2f s, %.1f M rays/s, mean AO %.4f, mean AO_uniform %.4f\nwrote %s\n",
                    scene_.name.c_str(), view.name.c_str(), scene_.triangles.size(),
                    settings_.width, settings_.height, settings_.rays, r.stats.seconds,
                    r.stats.rays_per_second() / 1e6, r.image.covered_mean("AO"),
                    r.image.covered_mean("AO_uniform"), out.string().c_str());
    }

  private:
    ReferenceSource source_;
    const Scene& scene_;
    ReferenceSettings settings_;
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
    if (const std::string note = dropped_geometry_note(scene.name, scene.stats); !note.empty()) {
        std::cerr << note << "\n";
    }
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
