#include "reference_source.h"

#include "progress.h"
#include "reference_cache.h"
#include "system_info.h"

namespace ssao {

namespace {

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

} // namespace

ReferenceSource::ReferenceSource(const SceneCard& card, const Scene& scene,
                                 const ReferenceSettings& settings, std::filesystem::path cache_dir,
                                 int threads)
    : card_(card), scene_(scene), settings_(settings), cache_dir_(std::move(cache_dir)),
      threads_(threads) {}

ReferenceSource::~ReferenceSource() = default;

ReferenceSource::Result ReferenceSource::get(const View& view) {
    Result r;
    const std::string key = reference_cache_key(scene_, view, settings_);
    if (!cache_dir_.empty()) {
        r.cached = reference_cache_path(cache_dir_, scene_, view, key);
        if (std::filesystem::exists(r.cached)) {
            r.image = read_exr(r.cached); // a damaged entry is an error, not a hit
            r.cache_hit = true;
            return r;
        }
    }
    if (!embree_) {
        embree_ = std::make_unique<EmbreeScene>(scene_, threads_);
    }
    ProgressBar bar("reference " + scene_.name + " view " + view.name);
    r.image =
        render_reference(*embree_, view, settings_, r.stats, [&](double f) { bar.update(f); });
    bar.finish();
    annotate(r.image, card_, scene_, view, settings_, r.stats, threads_, key);
    if (!r.cached.empty()) {
        std::filesystem::create_directories(r.cached.parent_path());
        write_exr(r.image, r.cached);
    }
    return r;
}

} // namespace ssao
