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
#include "reference_options.h"
#include "reference_source.h"
#include "scene_library.h"
#include "system_info.h"

namespace ssao {

namespace {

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
        : source_(card, scene, s, o.cache(), o.threads), scene_(scene), settings_(s) {}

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
    const SceneCard card = resolve_scene_card(o.scene, o.cards_dir);
    const ReferenceSettings s = reference_settings(o, card); // before the (possibly slow) load
    const Scene scene = load_scene(card);
    if (const std::string note = dropped_geometry_note(scene.name, scene.stats); !note.empty()) {
        std::cerr << note << "\n";
    }
    const auto limit = limit_threads(o.threads);
    if (!out.parent_path().empty()) {
        std::filesystem::create_directories(out.parent_path());
    }
    ReferenceJob job(o, card, scene, s);
    if (o.view != "all") {
        job.run(select_view(scene, o.view), out);
        return;
    }
    for (const View& view : scene.views) {
        job.run(view, output_path(out, view.name));
    }
}

} // namespace

Subcommand add_reference_command(CLI::App& app) {
    auto o = std::make_shared<ReferenceOptions>();
    CLI::App* sub = app.add_subcommand(
        "reference", "Render the path-traced AO reference of one view (Embree, all cores)");
    add_reference_options(sub, *o);
    return {sub, [o] { run_reference(*o); }};
}

} // namespace ssao
