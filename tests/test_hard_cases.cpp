// The hard-case suite: the harness's own numbers hold there. The reference
// is invariant under translation and scale of the scene (with the radius
// and views transformed alike), and the renderer's depth, reconstructed into
// positions, stays within 1% of the AO radius of the reference's.
#include <algorithm>
#include <cmath>

#include "builtin/builtin_scenes.h"
#include "camera.h"
#include "error.h"
#include "gl/gl_context.h"
#include "renderer.h"
#include "scene_library.h"
#include "ssao/registry.h"
#include "test_util.h"

namespace ssao {
namespace {

Scene builtin(const std::string& name) {
    return load_scene(resolve_scene_card(name, "."));
}

ImageChannels reference(const Scene& scene, int size, int rays, int batches = 16) {
    ReferenceSettings s;
    s.width = s.height = size;
    s.rays = rays;
    s.batches = batches;
    s.ao_radius_world = scene.ao_radius_world;
    return test::render(scene, scene.views[0], s);
}

// Mean AO over covered pixels and its standard error, sqrt(sum SE^2) / n
// (pixels' batches are scrambled independently).
std::pair<double, double> mean_and_error(const ImageChannels& img) {
    const auto& mask = img.channel("mask");
    const auto& ao = img.channel("AO");
    const auto& se = img.channel("AO_se");
    double sum = 0;
    double var = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ao.size(); ++i) {
        if (mask[i] > 0) {
            sum += ao[i];
            var += double(se[i]) * se[i];
            ++n;
        }
    }
    return {sum / static_cast<double>(n), std::sqrt(var) / static_cast<double>(n)};
}

TEST(HardCases, ReferenceIsInvariantUnderTranslationAndScale) {
    const auto [unit, unit_se] = mean_and_error(reference(builtin("corner"), 64, 64));
    for (const char* name : {"hard-far-from-origin", "hard-tiny", "hard-huge"}) {
        const auto [mean, se] = mean_and_error(reference(builtin(name), 64, 64));
        EXPECT_NEAR(mean, unit, 4 * std::sqrt(se * se + unit_se * unit_se)) << name;
    }
}

TEST(HardCases, DepthReconstructionStaysWithinOnePercentOfTheRadius) {
    std::unique_ptr<GLContext> context;
    try {
        context = GLContext::create(GLBackend::Auto);
    } catch (const std::exception&) {
        GTEST_SKIP() << "no OpenGL 4.5 context here";
    }
    const int size = 96;
    for (const BuiltinScene& entry : builtin_scenes()) {
        if (entry.name.rfind("hard-", 0) != 0) {
            continue;
        }
        const Scene scene = builtin(entry.name);
        const View& view = scene.views[0];
        Renderer renderer(*context, scene);
        RenderSettings s;
        s.width = s.height = size;
        s.method = "hemi-cosine";
        s.samples = 1;
        s.warmup_frames = 0;
        s.timed_frames = 1;
        const ImageChannels gl_img = renderer.render(view, s).image;
        const ImageChannels ref = reference(scene, size, 8, 8);
        const Camera cam(view, size, size);
        std::size_t interior = 0;
        std::size_t within = 0;
        for (int y = 1; y + 1 < size; ++y) {
            for (int x = 1; x + 1 < size; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * size + x;
                // Interior: this pixel and its 4 neighbours covered in both.
                bool inside = true;
                for (const std::size_t j : {i, i - 1, i + 1, i - size, i + size}) {
                    inside = inside && ref.channel("mask")[j] > 0 && gl_img.channel("mask")[j] > 0;
                }
                if (!inside) {
                    continue;
                }
                ++interior;
                const double depth_error =
                    std::abs(double(gl_img.channel("depth")[i]) - ref.channel("depth")[i]);
                const double world_error =
                    depth_error * glm::length(cam.pixel_center_direction(x, y));
                within += world_error < 0.01 * scene.ao_radius_world;
            }
        }
        ASSERT_GT(interior, 100u) << entry.name;
        EXPECT_GE(within, 0.99 * interior) << entry.name << ": " << within << " of " << interior;
    }
}

} // namespace
} // namespace ssao

namespace ssao {
namespace {

std::unique_ptr<GLContext> try_context() {
    try {
        return GLContext::create(GLBackend::Auto);
    } catch (const std::exception&) {
        return nullptr;
    }
}

ImageChannels render_with(GLContext& context, const Scene& scene, const std::string& method,
                          int samples, int size, std::uint32_t seed = 0) {
    Renderer renderer(context, scene);
    RenderSettings s;
    s.width = s.height = size;
    s.method = method;
    s.samples = samples;
    s.seed = seed;
    s.warmup_frames = 0;
    s.timed_frames = 1;
    return renderer.render(scene.views[0], s).image;
}

void expect_finite_in_range(const ImageChannels& img, const std::string& what) {
    for (float v : img.channel("AO")) {
        ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f) << what << ": " << v;
    }
}

// Each method at its smallest N, at a prime (a non-square: its loops split
// unevenly) and at the maximum; below its smallest N is a clear error.
TEST(HardCases, EveryMethodAtItsSampleLimits) {
    const auto context = try_context();
    if (!context) {
        GTEST_SKIP() << "no OpenGL 4.5 context here";
    }
    const Scene scene = builtin("hard-crease-10");
    for (const SsaoMethod& m : ssao_methods()) {
        for (const int n : {m.min_samples, 23, kMaxSamples}) {
            expect_finite_in_range(render_with(*context, scene, m.name, n, 16),
                                   m.name + " N=" + std::to_string(n));
            EXPECT_LE(m.layout(n).fetches, n) << m.name;
            EXPECT_GE(m.layout(n).fetches, 1) << m.name;
        }
        EXPECT_THROW(resolve_params(m, m.min_samples - 1, {}), InputError) << m.name;
    }
}

// Units: the corner at 1e-3 and 1e4 units (radius scaled alike) gives every
// method the same mean AO as at unit scale, within 4 standard deviations of
// that mean over 4 seeds at unit scale (plus 1e-3 for methods whose seeds
// agree exactly).
TEST(HardCases, EveryMethodIgnoresTheScenesUnits) {
    const auto context = try_context();
    if (!context) {
        GTEST_SKIP() << "no OpenGL 4.5 context here";
    }
    const Scene unit = builtin("corner");
    const Scene tiny = builtin("hard-tiny");
    const Scene huge = builtin("hard-huge");
    for (const SsaoMethod& m : ssao_methods()) {
        std::vector<double> means;
        for (std::uint32_t seed = 0; seed < 4; ++seed) {
            means.push_back(render_with(*context, unit, m.name, 16, 48, seed).covered_mean("AO"));
        }
        double mean = 0;
        for (double v : means) {
            mean += v / 4;
        }
        double var = 0;
        for (double v : means) {
            var += (v - mean) * (v - mean) / 3;
        }
        const double tolerance = 4 * std::sqrt(var) + 1e-3;
        EXPECT_NEAR(render_with(*context, tiny, m.name, 16, 48).covered_mean("AO"), means[0],
                    tolerance)
            << m.name;
        EXPECT_NEAR(render_with(*context, huge, m.name, 16, 48).covered_mean("AO"), means[0],
                    tolerance)
            << m.name;
    }
}

} // namespace
} // namespace ssao
