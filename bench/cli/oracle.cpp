// `ssaobench oracle`: renders (or takes from the cache) one oracle's AO
// image of one view (reference/oracles/): the reference's rays, batches,
// standard errors and EXR layout under one model of what a screen-space
// method knows, with an AO preview PNG beside it.
#include <cstdio>
#include <iostream>

#include "bench/cli/commands.h"
#include "bench/cli/reference_options.h"
#include "bench/sweep/reference_tracer.h"
#include "common/error.h"
#include "reference/oracles/oracle.h"

namespace ssao {

namespace {

struct OracleOptions {
    ReferenceOptions reference;
    std::string kind;
    std::vector<double> thickness;
};

void run_view(ReferenceTracer& source, const OracleOptions& o, const View& view,
              const std::filesystem::path& out, bool suffix_view) {
    const std::vector<ReferenceTracer::Result> results =
        source.get_oracle(view, o.kind, o.thickness);
    for (std::size_t v = 0; v < results.size(); ++v) {
        const ReferenceTracer::Result& r = results[v];
        std::string suffix = suffix_view ? view.name : "";
        if (o.thickness.size() > 1) {
            char t[40];
            std::snprintf(t, sizeof t, "t%g", o.thickness[v]);
            suffix += (suffix.empty() ? "" : "-") + std::string(t);
        }
        const std::filesystem::path file = output_path(out, suffix);
        write_result(r, file);
        std::printf("oracle %s, %s view %s: %s, mean AO %.4f (cosine-weighted only)\nwrote %s\n",
                    r.image.attributes.at("oracle.name").c_str(),
                    r.image.attributes.at("scene.name").c_str(), view.name.c_str(),
                    r.cache_hit ? "cache hit" : (std::to_string(r.stats.seconds) + " s").c_str(),
                    r.image.covered_mean("AO"), file.string().c_str());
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
    const ReferenceRun run = prepare_reference_run(ro);
    const auto limit = limit_threads(ro.threads);
    ReferenceTracer source(run.card, run.scene, run.settings, ro.cache(), ro.threads);
    if (ro.view != "all") {
        run_view(source, o, select_view(run.scene, ro.view), out, false);
        return;
    }
    for (const View& view : run.scene.views) {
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
    sub->add_option("--kind", o->kind, "onscreen, two-layer, backface, heightfield or thick")
        ->required();
    sub->add_option(
           "--thickness", o->thickness,
           "thick, backface and two-layer: slab thickness in units of R (default 1); several "
           "(comma-separated) are traced in one pass and written as OUT-t<T>.exr")
        ->delimiter(',');
    return {sub, [o] { run_oracle(*o); }};
}

} // namespace ssao
