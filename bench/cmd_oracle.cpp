// `ssaobench oracle`: renders (or takes from the cache) one oracle's AO
// image of one view (reference/oracles/): the reference's rays, batches,
// standard errors and EXR layout under one model of what a screen-space
// method knows, with an AO preview PNG beside it.
#include <cstdio>
#include <iostream>

#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "oracles/oracle.h"
#include "reference_options.h"
#include "reference_source.h"

namespace ssao {

namespace {

struct OracleOptions {
    ReferenceOptions reference;
    std::string kind;
    std::vector<double> thickness;
};

void write_outputs(const ReferenceSource::Result& r, const std::filesystem::path& out) {
    if (r.cached.empty()) {
        write_exr(r.image, out);
    } else {
        write_atomically(out, [&](const std::filesystem::path& tmp) {
            std::filesystem::copy_file(r.cached, tmp,
                                       std::filesystem::copy_options::overwrite_existing);
        });
    }
    std::filesystem::path png = out;
    write_png_grey(png.replace_extension(".png"), r.image.channel("AO"), r.image.width,
                   r.image.height, &r.image.channel("mask"));
}

void run_view(ReferenceSource& source, const OracleOptions& o, const View& view,
              const std::filesystem::path& out, bool suffix_view) {
    const std::vector<ReferenceSource::Result> results =
        source.get_oracle(view, o.kind, o.thickness);
    for (std::size_t v = 0; v < results.size(); ++v) {
        const ReferenceSource::Result& r = results[v];
        std::string suffix = suffix_view ? view.name : "";
        if (o.thickness.size() > 1) {
            char t[40];
            std::snprintf(t, sizeof t, "t%g", o.thickness[v]);
            suffix += (suffix.empty() ? "" : "-") + std::string(t);
        }
        const std::filesystem::path file = output_path(out, suffix);
        write_outputs(r, file);
        std::printf("oracle %s, %s view %s: %s, mean AO %.4f, mean AO_uniform %.4f\nwrote %s\n",
                    r.image.attributes.at("oracle.name").c_str(),
                    r.image.attributes.at("scene.name").c_str(), view.name.c_str(),
                    r.cache_hit ? "cache hit" : (std::to_string(r.stats.seconds) + " s").c_str(),
                    r.image.covered_mean("AO"), r.image.covered_mean("AO_uniform"),
                    file.string().c_str());
    }
}

void run_oracle(OracleOptions o) {
    const Oracle& oracle = find_oracle(o.kind); // a bad --kind is bad input (exit 2)
    if (oracle.info.takes_thickness && o.thickness.empty()) {
        o.thickness = {1.0};
    }
    validate_thickness(oracle.info, o.thickness);
    const ReferenceOptions& ro = o.reference;
    const std::filesystem::path out(ro.out);
    const SceneCard card = resolve_scene_card(ro.scene, ro.cards_dir);
    const ReferenceSettings s = reference_settings(ro, card);
    const Scene scene = load_scene(card);
    if (const std::string note = dropped_geometry_note(scene.name, scene.stats); !note.empty()) {
        std::cerr << note << "\n";
    }
    const auto limit = limit_threads(ro.threads);
    if (!out.parent_path().empty()) {
        std::filesystem::create_directories(out.parent_path());
    }
    ReferenceSource source(card, scene, s, ro.cache(), ro.threads);
    if (ro.view != "all") {
        run_view(source, o, select_view(scene, ro.view), out, false);
        return;
    }
    for (const View& view : scene.views) {
        run_view(source, o, view, out, true);
    }
}

} // namespace

Subcommand add_oracle_command(CLI::App& app) {
    auto o = std::make_shared<OracleOptions>();
    std::string kinds;
    for (const Oracle& oracle : oracles()) {
        kinds +=
            "\n  " + oracle.info.name + ": " + oracle.info.knows + "; loses " + oracle.info.loses;
    }
    CLI::App* sub = app.add_subcommand(
        "oracle", "Render one oracle's AO image of a view: the reference's rays under one model "
                  "of what a screen-space method knows (Embree and the CPU, all cores)");
    sub->footer("Oracles:" + kinds +
                "\nOutside the image nothing occludes, under every oracle (one of the losses).");
    add_reference_options(sub, o->reference);
    sub->add_option("--kind", o->kind, "onscreen, heightfield or thick")->required();
    sub->add_option("--thickness", o->thickness,
                    "thick only: slab thickness in units of R (default 1); several "
                    "(comma-separated) are traced in one pass and written as OUT-t<T>.exr")
        ->delimiter(',');
    return {sub, [o] { run_oracle(*o); }};
}

} // namespace ssao
