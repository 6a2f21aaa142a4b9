// reference_rays: how well the reference traces its rays. For each scene it
// times (1) a bare loop that fills each hit pixel's ray buffer from a fixed
// table of directions and calls rtcOccluded1M, the least work that traces
// the same number of bounded hemisphere rays from the same points, and
// (2) the reference itself (scrambled Sobol directions, standard errors).
// It prints M rays/s for both and their ratio, measured in one run.
//
// Scenes: a procedural 1M-triangle scene (49 spheres of 20480 triangles on a
// plane), and the Sibenik card when ../shared is present.
//
// `--bare-process CARD` is the floor of a whole process instead: load the
// scene, build the BVH, trace the primary hits and run the bare loop at the
// reference's rays, writing nothing; reference_whole_process.sh times it
// against `ssaobench reference` of the same view, process against process.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include <CLI/CLI.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/error.h"
#include "common/memory_reuse.h"
#include "reference/ao_reference.h"
#include "reference/ao_render.h"
#include "reference/sampler.h"
#include "reference/system_info.h"
#include "scenes/builtin/mesh_builder.h"
#include "scenes/camera.h"
#include "scenes/scene_library.h"

namespace ssao {
namespace {

Scene million_triangles() {
    Scene s;
    s.name = "spheres-1M";
    MeshBuilder b(s);
    const std::uint32_t grey = b.material("grey", glm::vec3(0.8f));
    b.quad({-12, 0, 12}, {12, 0, 12}, {12, 0, -12}, {-12, 0, -12}, grey);
    for (int i = 0; i < 7; ++i) {
        for (int j = 0; j < 7; ++j) {
            b.icosphere({-7.5 + 2.5 * i, 1.0, -7.5 + 2.5 * j}, 1.0, 5, grey);
        }
    }
    finalize_geometry(s, s.name);
    View v;
    v.name = "overview";
    v.eye = {0, 9, 11};
    v.target = {0, 0, 0};
    s.views = {v};
    s.ao_radius_world = 1.0;
    return s;
}

struct HitPoint {
    glm::vec3 origin; // local frame, offset off the surface
    glm::vec3 normal;
};

// Primary hits through the reference itself (P and Ng channels).
std::vector<HitPoint> hit_points(const EmbreeScene& es, const View& view, int size) {
    ReferenceSettings s;
    s.width = s.height = size;
    s.rays = 8;
    s.batches = 8;
    ReferenceStats stats;
    const ImageChannels img = render_reference(es, view, s, stats);
    std::vector<HitPoint> hits;
    const auto& mask = img.channel("mask");
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (mask[i] > 0) {
            const glm::dvec3 p(img.channel("P.X")[i], img.channel("P.Y")[i], img.channel("P.Z")[i]);
            const glm::vec3 n(img.channel("Ng.X")[i], img.channel("Ng.Y")[i],
                              img.channel("Ng.Z")[i]);
            const glm::vec3 local = es.to_local(p);
            hits.push_back({local + 1e-4f * n, n});
        }
    }
    return hits;
}

double bare_loop(const EmbreeScene& es, const std::vector<HitPoint>& hits, int rays_per_pixel,
                 float radius, std::uint64_t& traced) {
    std::vector<glm::vec3> table(static_cast<std::size_t>(rays_per_pixel));
    std::mt19937 rng(1);
    // Half cosine-distributed, half uniform, as the reference's two definitions.
    for (std::size_t k = 0; k < table.size(); ++k) {
        table[k] = 2 * k < table.size() ? sampling::cosine_hemisphere(rng(), rng())
                                        : sampling::uniform_hemisphere(rng(), rng());
    }
    std::atomic<std::uint64_t> visible{0};
    const auto start = std::chrono::steady_clock::now();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, hits.size(), 512), [&](const auto& range) {
        std::vector<RTCRay> rays(table.size());
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        std::uint64_t local_visible = 0;
        for (std::size_t h = range.begin(); h != range.end(); ++h) {
            // A per-pixel turn of the table about the normal, so that
            // neighbouring pixels trace different directions, as the
            // reference's per-pixel scrambling does (a shared table would be
            // unfairly coherent).
            glm::vec3 t0;
            glm::vec3 b0;
            sampling::orthonormal_basis(hits[h].normal, t0, b0);
            float c;
            float s;
            sampling::cos_sin_turn(static_cast<std::uint32_t>(h) * 2654435769u, c, s);
            const glm::vec3 t = c * t0 + s * b0;
            const glm::vec3 b = -s * t0 + c * b0;
            for (std::size_t k = 0; k < table.size(); ++k) {
                const glm::vec3 w = table[k].x * t + table[k].y * b + table[k].z * hits[h].normal;
                RTCRay& r = rays[k];
                r.org_x = hits[h].origin.x;
                r.org_y = hits[h].origin.y;
                r.org_z = hits[h].origin.z;
                r.dir_x = w.x;
                r.dir_y = w.y;
                r.dir_z = w.z;
                r.tnear = 0.0f;
                r.tfar = radius;
                r.time = 0.0f;
                r.mask = ~0u;
                r.id = 0;
                r.flags = 0;
            }
            rtcOccluded1M(es.handle(), &ctx, rays.data(), static_cast<unsigned>(rays.size()),
                          sizeof(RTCRay));
            for (const RTCRay& r : rays) {
                local_visible += r.tfar >= 0.0f;
            }
        }
        visible += local_visible;
    });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    traced = hits.size() * table.size();
    return seconds;
}

void measure(const Scene& scene, int size, int rays, int repeats) {
    const auto build_start = std::chrono::steady_clock::now();
    const EmbreeScene es(scene, 0);
    const double build =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();
    const View& view = scene.views.front();
    const std::vector<HitPoint> hits = hit_points(es, view, size);
    // Interleaved, so that both see the same machine state; best and median.
    std::vector<double> bare;
    std::vector<double> ref;
    for (int r = 0; r < repeats; ++r) {
        std::uint64_t traced = 0;
        const double t =
            bare_loop(es, hits, 2 * rays, static_cast<float>(scene.ao_radius_world), traced);
        bare.push_back(traced / t / 1e6);
        ReferenceSettings s;
        s.width = s.height = size;
        s.rays = rays;
        s.ao_radius_world = scene.ao_radius_world;
        ReferenceStats stats;
        render_reference(es, view, s, stats);
        ref.push_back(stats.rays_per_second() / 1e6);
    }
    std::sort(bare.begin(), bare.end());
    std::sort(ref.begin(), ref.end());
    const double bare_median = bare[bare.size() / 2];
    const double ref_median = ref[ref.size() / 2];
    std::printf("%-14s %9zu %8.2f %8zu %9.1f %9.1f %9.1f %9.1f %7.1f%% %7.1f%%\n",
                scene.name.c_str(), scene.triangles.size(), build, hits.size(), bare.back(),
                bare_median, ref.back(), ref_median, 100 * ref.back() / bare.back(),
                100 * ref_median / bare_median);
    std::fflush(stdout);
}

} // namespace
} // namespace ssao

namespace ssao {
namespace {

// The floor of a whole reference process (see the leading comment).
int bare_process(const std::string& card, int size, int rays) {
    const Scene scene = load_scene(resolve_scene_card(card, default_cards_dir()));
    const EmbreeScene es(scene, 0);
    const Camera cam(scene.views.front(), size, size);
    const PrimaryHits primary = trace_primary_hits(es, cam);
    std::vector<HitPoint> hits;
    for (std::size_t i = 0; i < primary.points.size(); ++i) {
        if (primary.covered[i]) {
            const SurfacePoint& sp = primary.points[i];
            hits.push_back(
                {es.to_local(sp.position) + 1e-4f * sp.geometric_normal, sp.geometric_normal});
        }
    }
    std::uint64_t traced = 0;
    const double seconds =
        bare_loop(es, hits, 2 * rays, static_cast<float>(scene.ao_radius_world), traced);
    std::printf("bare loop %s: %zu hit pixels, %llu rays, %.3f s in the loop\n", scene.name.c_str(),
                hits.size(), static_cast<unsigned long long>(traced), seconds);
    return 0;
}

} // namespace
} // namespace ssao

int main(int argc, char** argv) {
    CLI::App app{"Occlusion rays per second of the AO reference against a bare Embree "
                 "rtcOccluded1M loop, on a 1M-triangle scene and on Sibenik"};
    int size = 512;
    int rays = 256;
    int repeats = 5;
    std::string sibenik = "sibenik";
    app.add_option("--size", size, "Image width and height")->capture_default_str();
    app.add_option("--rays", rays, "Rays per pixel per definition")->capture_default_str();
    app.add_option("--repeats", repeats, "Runs per measurement (the best is kept)")
        ->capture_default_str();
    app.add_option("--sibenik", sibenik, "Scene card for the second scene")->capture_default_str();
    std::string bare;
    app.add_option("--bare-process", bare,
                   "Only the floor of a whole process for this card's first view: load, BVH, "
                   "primary hits and the bare loop (reference_whole_process.sh)");
    CLI11_PARSE(app, argc, argv);
    ssao::keep_freed_memory(); // as ssaobench, whose reference this is the floor of
    if (!bare.empty()) {
        return ssao::bare_process(bare, size, rays);
    }
    std::printf("# reference_rays: %dx%d, %d rays per pixel per definition (2 definitions), "
                "best of %d\n# CPU %s (%s), Embree %s, ssaobench %s\n",
                size, size, rays, repeats, ssao::cpu_model().c_str(),
                ssao::cpu_instruction_set().c_str(), ssao::embree_version().c_str(),
                ssao::code_version().c_str());
    std::printf("# M rays/s of the bare loop and of the reference, best and median; ratio = "
                "reference / bare\n");
    std::printf("%-14s %9s %8s %8s %9s %9s %9s %9s %8s %8s\n", "scene", "triangles", "build_s",
                "hit_px", "bare_best", "bare_med", "ref_best", "ref_med", "best", "median");
    ssao::measure(ssao::million_triangles(), size, rays, repeats);
    try {
        const ssao::Scene s =
            ssao::load_scene(ssao::resolve_scene_card(sibenik, ssao::default_cards_dir()));
        ssao::measure(s, size, rays, repeats);
    } catch (const ssao::InputError& e) {
        std::printf("# %s skipped: %s\n", sibenik.c_str(), e.what());
    }
    return 0;
}
