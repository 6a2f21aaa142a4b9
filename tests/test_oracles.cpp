// The oracles (reference/oracles/) against the reference on scenes where
// the answer is known: where every nearby surface is seen, onscreen is the
// reference bit for bit and heightfield agrees with it; where a wall hides
// off screen, onscreen is brighter beside it; behind a thin slab, the
// heightfield is darker than the truth and a slab of the right thickness
// mends it. Two estimates with standard errors s1, s2 agree at a pixel
// when they differ by at most max(4 sqrt(s1^2 + s2^2), e), e per test.
#include <cmath>
#include <tuple>

#include <tbb/global_control.h>

#include "common/error.h"
#include "reference/ao_render.h"
#include "reference/oracles/oracle.h"
#include "reference/reference_cache.h"
#include "renderers/gl/gl_context.h"
#include "renderers/renderer.h"
#include "scenes/scene_library.h"
#include "tests/gl_test_context.h"
#include "tests/same_bits.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

Scene builtin(const std::string& name) {
    return load_scene(resolve_scene_card(name, "."));
}

ReferenceSettings small(int size, int rays) {
    ReferenceSettings s;
    s.width = s.height = size;
    s.rays = rays;
    s.batches = 16;
    return s;
}

std::vector<ImageChannels> oracle(const Scene& scene, const ReferenceSettings& s,
                                  const std::string& name, std::vector<double> thickness = {}) {
    const EmbreeScene embree(scene, 0);
    ReferenceStats stats;
    return render_oracle(find_oracle(name), embree, scene.views[0], s, thickness, 0, stats);
}

using test::same_bits;

// Pixels whose R-neighbourhood projects inside the image: a projected
// radius bounded by R S / (z - R), S = H / (2 tan(fov / 2)).
std::vector<bool> neighbourhood_inside(const ImageChannels& ref, const View& view, double radius) {
    const double s = ref.height / (2 * std::tan(view.fov_y_deg * M_PI / 360));
    std::vector<bool> inside(ref.pixel_count(), false);
    for (int y = 0; y < ref.height; ++y) {
        for (int x = 0; x < ref.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * ref.width + x;
            const double z = ref.channel("depth")[i];
            if (ref.channel("mask")[i] <= 0 || z <= 2 * radius) {
                continue;
            }
            const double reach = radius * s / (z - radius);
            inside[i] =
                x - reach >= 0 && x + reach < ref.width && y - reach >= 0 && y + reach < ref.height;
        }
    }
    return inside;
}

// The signed mean difference a - b over the selected pixels and its standard
// error, sqrt(sum (s_a^2 + s_b^2)) / n (pixels' batches are independent).
struct MeanDifference {
    double mean = 0;
    double se = 0;
    std::size_t n = 0;
};

MeanDifference mean_difference(const ImageChannels& a, const ImageChannels& b,
                               const std::function<bool(std::size_t)>& select) {
    MeanDifference d;
    double var = 0;
    for (std::size_t i = 0; i < a.pixel_count(); ++i) {
        if (!select(i)) {
            continue;
        }
        d.mean += a.channel("AO")[i] - b.channel("AO")[i];
        var +=
            std::pow(double(a.channel("AO_se")[i]), 2) + std::pow(double(b.channel("AO_se")[i]), 2);
        ++d.n;
    }
    d.mean /= static_cast<double>(d.n);
    d.se = std::sqrt(var) / static_cast<double>(d.n);
    return d;
}

TEST(Oracles, OnscreenIsTheReferenceAndHeightfieldAgreesWhereEverySurfaceIsSeen) {
    // The corner from the front: both planes are seen, so every ray that
    // meets anything meets a seen triangle.
    const Scene scene = builtin("corner");
    const ReferenceSettings s = small(96, 128);
    const ImageChannels ref = test::render(scene, scene.views[0], s);
    const ImageChannels onscreen = oracle(scene, s, "onscreen").front();
    for (const char* c : {"AO", "AO_se", "AO_uniform", "AO_uniform_se", "depth", "mask"}) {
        EXPECT_TRUE(same_bits(ref.channel(c), onscreen.channel(c))) << c;
    }
    // The heightfield: on pixels whose neighbourhood is on screen, within
    // 4 SE or e = 2/rays (a texel straddling the crease can turn a ray or
    // two of the batch).
    const ImageChannels height = oracle(scene, s, "heightfield").front();
    const std::vector<bool> inside = neighbourhood_inside(ref, scene.views[0], 1.0);
    std::size_t n = 0;
    std::size_t agree = 0;
    for (std::size_t i = 0; i < ref.pixel_count(); ++i) {
        if (!inside[i]) {
            continue;
        }
        ++n;
        const double s1 = ref.channel("AO_se")[i];
        const double s2 = height.channel("AO_se")[i];
        const double tol = std::max(4 * std::sqrt(s1 * s1 + s2 * s2), 2.0 / s.rays);
        agree += std::abs(double(ref.channel("AO")[i]) - height.channel("AO")[i]) <= tol;
    }
    ASSERT_GT(n, 2000u);
    EXPECT_GE(agree, 0.99 * n) << agree << " of " << n;
}

TEST(Oracles, OnscreenMissesTheWallOffScreenAndOnlyNearIt) {
    // A low wall just beyond the left edge of a top-down view (inner face at
    // x = -1.8): the floor beside it is darker in the reference.
    const Scene scene = builtin("hard-offscreen-occluders");
    const ReferenceSettings s = small(64, 256);
    const ImageChannels ref = test::render(scene, scene.views[0], s);
    const ImageChannels onscreen = oracle(scene, s, "onscreen").front();
    const auto& px = ref.channel("P.X");
    const MeanDifference edge = mean_difference(onscreen, ref, [&](std::size_t i) {
        return ref.channel("mask")[i] > 0 && px[i] < -1.8 + 0.5;
    });
    ASSERT_GT(edge.n, 50u);
    EXPECT_GT(edge.mean, 10 * edge.se) << edge.mean << " +- " << edge.se;
    // More than R from the wall no ray reaches it: the same bits.
    std::size_t far = 0;
    for (std::size_t i = 0; i < ref.pixel_count(); ++i) {
        if (ref.channel("mask")[i] > 0 && px[i] > -1.8 + 1.0 + 1e-3) {
            ++far;
            ASSERT_EQ(ref.channel("AO")[i], onscreen.channel("AO")[i]) << i;
        }
    }
    EXPECT_GT(far, 1000u);
}

// hard-thin-slab's pixels behind the slab: the wall (z = -1) and the floor
// between slab and wall, within 0.6 of the slab's sides.
std::function<bool(std::size_t)> behind_thin_slab(const ImageChannels& ref) {
    return [&ref](std::size_t i) {
        return ref.channel("mask")[i] > 0 && ref.channel("P.Z")[i] < -0.72 &&
               std::abs(ref.channel("P.X")[i]) < 1.6 && ref.channel("P.Y")[i] < 2.6;
    };
}

TEST(Oracles, HeightfieldIsDarkBehindAThinSlabAndTheRightThicknessMendsIt) {
    // A slab 0.02 thick with a 0.29 gap to the wall behind it (R = 1). The
    // region: the wall (z = -1) and the floor between slab and wall, within
    // 0.6 of the slab's sides, where rays pass behind the slab.
    const Scene scene = builtin("hard-thin-slab");
    const ReferenceSettings s = small(96, 256);
    const ImageChannels ref = test::render(scene, scene.views[0], s);
    const ImageChannels height = oracle(scene, s, "heightfield").front();
    const std::vector<double> thickness = {0.02, 0.1, 0.25};
    const std::vector<ImageChannels> thick = oracle(scene, s, "thick", thickness);
    const auto behind = behind_thin_slab(ref);
    const MeanDifference dark = mean_difference(height, ref, behind);
    ASSERT_GT(dark.n, 200u);
    EXPECT_LT(dark.mean, -10 * dark.se) << dark.mean << " +- " << dark.se;
    for (std::size_t k = 0; k < thickness.size(); ++k) {
        const MeanDifference e = mean_difference(thick[k], ref, behind);
        // |error| below the heightfield's by 10 SE of the two errors' difference.
        const MeanDifference gap = mean_difference(thick[k], height, behind);
        EXPECT_LT(std::abs(e.mean), std::abs(dark.mean) - 10 * gap.se)
            << "T = " << thickness[k] << ": " << e.mean << " against " << dark.mean;
    }
}

// The slab of hard-thin-slab is a closed box: a back-face pass knows its
// true thickness, so behind it the backface oracle agrees with the
// reference, whatever T it falls back on over the open wall and floor,
// where a slab of a guessed T is off.
TEST(Oracles, BackfaceAgreesWithTheReferenceBehindAClosedSlab) {
    const Scene scene = builtin("hard-thin-slab");
    const ReferenceSettings s = small(96, 256);
    const ImageChannels ref = test::render(scene, scene.views[0], s);
    const std::vector<double> thickness = {0.25, 1.0};
    const std::vector<ImageChannels> back = oracle(scene, s, "backface", thickness);
    const std::vector<ImageChannels> thick = oracle(scene, s, "thick", thickness);
    const auto behind = behind_thin_slab(ref);
    for (std::size_t k = 0; k < thickness.size(); ++k) {
        const MeanDifference e = mean_difference(back[k], ref, behind);
        ASSERT_GT(e.n, 200u);
        EXPECT_LT(std::abs(e.mean), 4 * e.se + 0.002) << "T = " << thickness[k] << ": " << e.mean;
        const MeanDifference guessed = mean_difference(thick[k], ref, behind);
        EXPECT_GT(std::abs(guessed.mean), std::abs(e.mean) + 10 * e.se)
            << "T = " << thickness[k] << ": thick " << guessed.mean << ", backface " << e.mean;
    }
}

// hard-box-under-table: the floor beside the table is shaded by the box
// under it, which the tabletop hides. One layer whose slab is the
// tabletop's own thickness (T = 0.25) misses the box (too bright); the
// second layer holds the box's top and mends part of it.
TEST(Oracles, TwoLayerRecoversTheBoxThatOneLayerLoses) {
    const Scene scene = builtin("hard-box-under-table");
    const ReferenceSettings s = small(96, 256);
    const ImageChannels ref = test::render(scene, scene.views[0], s);
    const std::vector<double> thickness = {0.25};
    const ImageChannels thick = oracle(scene, s, "thick", thickness).front();
    const ImageChannels two = oracle(scene, s, "two-layer", thickness).front();
    const auto& pz = ref.channel("P.Z");
    const auto& px = ref.channel("P.X");
    const auto& py = ref.channel("P.Y");
    const auto beside = [&](std::size_t i) {
        return ref.channel("mask")[i] > 0 && px[i] > 1.02 && px[i] < 1.4 && std::abs(pz[i]) < 0.7 &&
               py[i] < 0.01;
    };
    const MeanDifference one = mean_difference(thick, ref, beside);
    ASSERT_GT(one.n, 50u);
    EXPECT_GT(one.mean, 10 * one.se) << one.mean << " +- " << one.se; // misses the box
    const MeanDifference e = mean_difference(two, ref, beside);
    const MeanDifference gap = mean_difference(two, thick, beside);
    EXPECT_LT(std::abs(e.mean), one.mean - 10 * gap.se) << e.mean << " against " << one.mean;
    EXPECT_LT(gap.mean, -10 * gap.se) << gap.mean; // darker where the box is
}

// The renderer's depth layers against their CPU twins: the back-face layer
// and the second layer a layered method reads (drawn by the rasterizer),
// pixel by pixel against nearest_hit_behind traced from the reference's
// primary hits, on the scenes made for them. Both see the same surfaces at
// pixel centres, so all but a few pixels (where a sliver falls between the
// rasterizer's coverage rule and the tracer's) agree to float precision;
// and only a layered method pays for the pass "layers".
TEST(Oracles, TheRenderersDepthLayersMatchTheirCpuTwins) {
    if (!test::gl_context()) {
        GTEST_SKIP() << "no OpenGL 4.5 context (EGL or OSMesa) on this machine";
    }
    for (const auto& [scene_name, method, layer] :
         {std::tuple{"hard-thin-slab", "vbao-backface", "backface"},
          std::tuple{"hard-box-under-table", "vbao-two-layer", "second"}}) {
        const Scene scene = builtin(scene_name);
        const int size = 64;
        Renderer renderer(*test::gl_context(), scene);
        RenderSettings rs;
        rs.width = rs.height = size;
        rs.method = method;
        rs.samples = 16;
        rs.warmup_frames = 0;
        rs.timed_frames = 1;
        const RenderOutput out = renderer.render(scene.views[0], rs);
        EXPECT_TRUE(out.passes.count("layers")) << method;
        const std::vector<float>& gpu = out.image.channel(std::string("depth_") + layer);
        const EmbreeScene embree(scene, 0);
        const Camera cam(scene.views[0], size, size);
        const PrimaryHits hits = trace_primary_hits(embree, cam);
        const bool back = std::string(layer) == "backface";
        const double gap = (back ? kBackFaceGap : kTwoLayerSeparation) * scene.ao_radius_world;
        std::size_t both = 0, agree = 0, present = 0;
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * size + x;
                if (!hits.covered[i]) {
                    continue;
                }
                const auto cpu = nearest_hit_behind(embree, cam, x, y, hits.points[i].depth + gap,
                                                    back ? Facing::back : Facing::front);
                ++both;
                present += cpu.has_value();
                const double g = gpu[i];
                agree += cpu ? std::abs(g - cpu->depth) <= 1e-4 * cpu->depth : g == 0.0;
            }
        }
        ASSERT_GT(present, both / 10) << method << ": the layer holds too little to test";
        EXPECT_GE(agree, both - both / 100) << method << ": " << agree << " of " << both;
    }
    RenderSettings plain;
    plain.width = plain.height = 32;
    plain.method = "vbao";
    plain.samples = 16;
    plain.warmup_frames = 0;
    plain.timed_frames = 1;
    const Scene corner = builtin("corner");
    Renderer renderer(*test::gl_context(), corner);
    EXPECT_FALSE(renderer.render(corner.views[0], plain).passes.count("layers"));
    EXPECT_EQ(find_ssao_method("vbao-backface").layout(32, {}).fetches, 32); // 2 reads a step
}

// RMSE of a method's raw AO against an image's AO, over its covered pixels.
double render_rmse(const Scene& scene, const std::string& method, const MethodParams& params,
                   int samples, const ImageChannels& against) {
    Renderer renderer(*test::gl_context(), scene);
    RenderSettings rs;
    rs.width = against.width;
    rs.height = against.height;
    rs.method = method;
    rs.samples = samples;
    rs.params = params;
    rs.blur = false;
    rs.warmup_frames = 0;
    rs.timed_frames = 1;
    const ImageChannels img = renderer.render(scene.views[0], rs).image;
    double se = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < img.pixel_count(); ++i) {
        if (against.channel("mask")[i] > 0) {
            se += std::pow(double(img.channel("AO")[i]) - against.channel("AO")[i], 2);
            ++n;
        }
    }
    return std::sqrt(se / static_cast<double>(n));
}

// The marched methods test visibility with the thick oracle's model, so
// their converged limit (N = 1024, 8 steps) lies much nearer that oracle
// than the end-point test's limit does (measured: stairs 0.044 against
// 0.096, the thin slab 0.040 to 0.042 against 0.134 at 96 x 96; the rest is
// the march's steps, its 0.05 R bias and the texel-centre plane).
TEST(Oracles, MarchedMethodsConvergeTowardTheThickOracle) {
    if (!test::gl_context()) {
        GTEST_SKIP() << "no OpenGL 4.5 context here";
    }
    for (const char* name : {"stairs", "hard-thin-slab"}) {
        const Scene scene = builtin(name);
        ReferenceSettings s = small(96, 128);
        s.ao_radius_world = scene.ao_radius_world; // the renderer's radius (stairs: 0.5)
        const ImageChannels thick = oracle(scene, s, "thick", {1.0}).front();
        for (const char* marched : {"hemi-march", "mis-march"}) {
            const double march =
                render_rmse(scene, marched, {{"steps", "8"}, {"thickness", "1"}}, 1024, thick);
            const double endpoint =
                render_rmse(scene, std::string(marched) == "mis-march" ? "mis" : "hemi-cosine", {},
                            1024, thick);
            EXPECT_LT(march, 0.6 * endpoint)
                << name << " " << marched << ": " << march << " against " << endpoint;
        }
    }
}

// vbao with cosine-weighted sectors estimates the reference's AO: on the
// corner, where a heightfield hides nothing, it is far nearer the reference
// than gtao's horizons with their falloff (measured at 256 x 256 and 256
// samples: 0.015 against 0.048).
TEST(Oracles, VbaoCosineSectorsTrackTheReferenceOnTheCorner) {
    if (!test::gl_context()) {
        GTEST_SKIP() << "no OpenGL 4.5 context here";
    }
    const Scene scene = builtin("corner");
    const ImageChannels ref = test::render(scene, scene.views[0], small(96, 256));
    const double vbao = render_rmse(scene, "vbao", {{"weight", "cos"}}, 256, ref);
    const double gtao = render_rmse(scene, "gtao", {}, 256, ref);
    EXPECT_LT(vbao, 0.6 * gtao) << vbao << " against " << gtao;
}

TEST(Oracles, DeterministicAcrossThreadCounts) {
    const Scene scene = builtin("stairs");
    const ReferenceSettings s = small(48, 32);
    for (const char* name : {"onscreen", "heightfield", "thick", "backface", "two-layer"}) {
        const std::vector<double> t = find_oracle_info(name).takes_thickness
                                          ? std::vector<double>{0.5}
                                          : std::vector<double>{};
        std::vector<ImageChannels> one;
        std::vector<ImageChannels> two;
        {
            tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
            one = oracle(scene, s, name, t);
        }
        {
            tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
            two = oracle(scene, s, name, t);
        }
        for (const auto& [channel, values] : one.front().channels) {
            EXPECT_TRUE(same_bits(values, two.front().channel(channel))) << name << " " << channel;
        }
    }
}

// Oracles are traced cosine-weighted only (oracle_settings: every oracle row
// is scored on AO): half the rays, and the same AO bits as with both sets.
TEST(Oracles, CosineOnlyKeepsTheAoBitsAndDropsTheUniformDefinition) {
    const Scene scene = builtin("stairs");
    const ReferenceSettings s = small(32, 32);
    for (const char* name : {"onscreen", "heightfield"}) {
        const ImageChannels both = oracle(scene, s, name).front();
        const ImageChannels cosine = oracle(scene, oracle_settings(s), name).front();
        for (const char* c : {"AO", "AO_se", "depth", "mask", "Ng.X"}) {
            EXPECT_TRUE(same_bits(both.channel(c), cosine.channel(c))) << name << " " << c;
        }
        EXPECT_TRUE(both.channels.count("AO_uniform"));
        EXPECT_FALSE(cosine.channels.count("AO_uniform")) << name;
        EXPECT_FALSE(cosine.channels.count("AO_uniform_se")) << name;
    }
    EXPECT_NE(reference_cache_key(scene, scene.views[0], s),
              reference_cache_key(scene, scene.views[0], oracle_settings(s)));
}

// The sweep marches both depth-buffer oracles at once (the heightfield as
// an infinitely thick slab): every channel the same bits as each alone.
TEST(Oracles, PairedDepthMarchesGiveTheSameBitsAsEachAlone) {
    for (const char* name : {"stairs", "hard-thin-slab"}) {
        const Scene scene = builtin(name);
        const ReferenceSettings s = small(40, 32);
        const std::vector<double> t = {0.1, 0.5, 2.0};
        const std::vector<ImageChannels> heightfield = oracle(scene, s, "heightfield");
        const std::vector<ImageChannels> thick = oracle(scene, s, "thick", t);
        const EmbreeScene embree(scene, 0);
        ReferenceStats stats;
        const std::vector<ImageChannels> paired =
            render_depth_marches(embree, scene.views[0], s, t, 0, stats);
        ASSERT_EQ(paired.size(), 1 + t.size());
        for (std::size_t v = 0; v < paired.size(); ++v) {
            const ImageChannels& alone = v == 0 ? heightfield[0] : thick[v - 1];
            for (const auto& [channel, values] : alone.channels) {
                EXPECT_TRUE(same_bits(values, paired[v].channel(channel)))
                    << name << " variant " << v << " " << channel;
            }
        }
        // Not vacuous: the models differ on these scenes.
        EXPECT_FALSE(same_bits(paired[0].channel("AO"), paired[1].channel("AO"))) << name;
    }
}

TEST(Oracles, BadKindOrThicknessIsBadInput) {
    EXPECT_THROW(find_oracle("horizon"), InputError);
    EXPECT_THROW(find_oracle_info("horizon"), InputError);
    EXPECT_THROW(validate_thickness(find_oracle_info("thick"), {}), InputError);
    EXPECT_THROW(validate_thickness(find_oracle_info("thick"), {0.0}), InputError);
    EXPECT_THROW(validate_thickness(find_oracle_info("thick"), {NAN}), InputError);
    EXPECT_THROW(validate_thickness(find_oracle_info("heightfield"), {0.5}), InputError);
    EXPECT_NO_THROW(validate_thickness(find_oracle_info("thick"), {0.1, 2}));
}

} // namespace
} // namespace ssao
