// The reference against analytic AO values. Statistical checks use the
// per-pixel standard error the reference writes; tolerances are stated in
// standard errors (with a floor of 1/N where all N rays of a pixel agree).
#include <cmath>
#include <cstring>

#include <tbb/global_control.h>

#include "common/error.h"
#include "reference/reference_cache.h"
#include "scenes/builtin/builtin_scenes.h"
#include "scenes/scene_library.h"
#include "tests/corner_closed_form.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

using test::look_down;
using test::render;

Scene builtin(const std::string& name) {
    return load_scene(resolve_scene_card(name, "."));
}

// The statistical tests hold each pixel to 4 max(SE, 1/N) with fewer than
// 0.1% outside. An SE from B batches has B - 1 degrees of freedom, and
// P(|t| > 4) is 0.12% for t with 15 (the default 16 batches) and still 0.04%
// for 31, which leaves no margin; so these tests use 64 batches of 16 rays
// (P = 0.017%), where the bound tests the estimate rather than the tails of
// its error estimate.
constexpr int kStatRays = 1024;
constexpr int kStatBatches = 64;

ReferenceSettings settings(int size, int rays, double radius, int batches = 16) {
    ReferenceSettings s;
    s.width = s.height = size;
    s.rays = rays;
    s.batches = batches;
    s.ao_radius_world = radius;
    return s;
}

// Compares one channel with exact values on the pixels `exact` selects
// (it returns NaN for pixels to skip).
struct Agreement {
    std::size_t pixels = 0;
    double mean_error = 0;    // signed
    double outlier_share = 0; // |error| > 4 max(SE, 1/N)
    double z2_mean = 0;       // mean (error / SE)^2 over pixels with SE > 0
};

Agreement compare(const ImageChannels& img, const std::string& channel, int rays,
                  const std::function<double(std::size_t)>& exact) {
    const auto& value = img.channel(channel);
    const auto& se = img.channel(channel + "_se");
    Agreement a;
    std::size_t outliers = 0;
    std::size_t with_se = 0;
    for (std::size_t i = 0; i < value.size(); ++i) {
        const double e = exact(i);
        if (std::isnan(e)) {
            continue;
        }
        const double err = value[i] - e;
        ++a.pixels;
        a.mean_error += err;
        if (std::abs(err) > 4 * std::max<double>(se[i], 1.0 / rays)) {
            ++outliers;
        }
        if (se[i] > 0) {
            a.z2_mean += err * err / (double(se[i]) * se[i]);
            ++with_se;
        }
    }
    a.mean_error /= static_cast<double>(a.pixels);
    a.outlier_share = static_cast<double>(outliers) / static_cast<double>(a.pixels);
    a.z2_mean /= static_cast<double>(std::max<std::size_t>(with_se, 1));
    return a;
}

TEST(Reference, UnoccludedPlaneIsExactlyOne) {
    ReferenceSettings s = settings(48, 64, 1.0, 8);
    s.obscurance = true;
    const ImageChannels img = render(builtin("plane"), look_down(3), s);
    const auto& mask = img.channel("mask");
    for (const char* ch : {"AO", "AO_uniform", "obscurance", "obscurance_uniform"}) {
        const auto& v = img.channel(ch);
        const auto& se = img.channel(std::string(ch) + "_se");
        for (std::size_t i = 0; i < v.size(); ++i) {
            ASSERT_EQ(mask[i], 1.0f);
            ASSERT_EQ(v[i], 1.0f) << ch << " pixel " << i;
            ASSERT_EQ(se[i], 0.0f) << ch << " pixel " << i;
        }
    }
}

TEST(Reference, ClosedBoxSeenFromInsideIsBlack) {
    const Scene scene = builtin("closed-box"); // AO radius 10 > the box's diagonal
    const ImageChannels img = render(scene, scene.views[0], settings(40, 64, 10.0, 8));
    for (const char* ch : {"AO", "AO_uniform"}) {
        for (float v : img.channel(ch)) {
            ASSERT_LE(v, 1e-6f) << ch;
        }
    }
}

// Plane pixels of the sphere-on-plane scene, seen from above: with the unit
// sphere resting on the plane, a plane point at distance d from the contact
// point sees the centre at D = sqrt(d^2 + 1), so sin(alpha) = cos(beta) = 1/D:
// AO_cos = 1 - cos(beta) sin^2(alpha) = 1 - 1/D^3 and AO_uni = cos(alpha) =
// d / D. Every ray that meets the sphere does so within d (the tangent
// length), so the formulas hold where d < R.
//
// The pixels compared keep at least ~30 of the 1024 rays blocked in
// expectation (d < 3). Where only a handful are, the batch standard error
// is about sqrt(k)/N for k blocked rays, so a pixel that drew 1 where 5 were
// expected is a "4 sigma" outlier by construction; that tail is a property of
// rare events, not of the estimate, and would swamp the 0.1% bound.
TEST(Reference, SphereOnPlaneMatchesClosedForm) {
    const double radius = 4.0;
    const double largest_d = 3.0;
    const int rays = kStatRays;
    const ImageChannels img =
        render(builtin("sphere-on-plane"), look_down(5), settings(160, rays, radius, kStatBatches));
    const auto& px = img.channel("P.X");
    const auto& py = img.channel("P.Y");
    const auto& pz = img.channel("P.Z");
    const auto& mask = img.channel("mask");
    auto plane_d = [&](std::size_t i) {
        const double d = std::hypot(px[i], pz[i]);
        return mask[i] > 0 && std::abs(py[i]) < 1e-6 && d > 1.0 && d < largest_d ? d : NAN;
    };
    const Agreement cos = compare(img, "AO", rays, [&](std::size_t i) {
        const double d = plane_d(i);
        return 1 - std::pow(d * d + 1, -1.5);
    });
    const Agreement uni = compare(img, "AO_uniform", rays, [&](std::size_t i) {
        const double d = plane_d(i);
        return d / std::sqrt(d * d + 1);
    });
    for (const Agreement& a : {cos, uni}) {
        EXPECT_GT(a.pixels, 5000u);
        EXPECT_LT(std::abs(a.mean_error), 1e-3);
        EXPECT_LT(a.outlier_share, 1e-3);
    }
}

TEST(Reference, CornerMatchesNumericalIntegral) {
    const Scene scene = builtin("corner");
    View view;
    view.eye = {2.0, 2.0, 0.0};
    view.target = {0.4, 0.0, 0.0};
    view.fov_y_deg = 50;
    const int rays = kStatRays;
    ReferenceSettings s = settings(128, rays, 1.0, kStatBatches);
    s.obscurance = true;
    const ImageChannels img = render(scene, view, s);
    const auto& px = img.channel("P.X");
    const auto& py = img.channel("P.Y");
    const auto& mask = img.channel("mask");
    // Floor pixels are at distance P.X from the wall; as in the sphere test,
    // only where at least ~50 of the 1024 rays are blocked in expectation.
    auto floor_d = [&](std::size_t i) {
        return mask[i] > 0 && std::abs(py[i]) < 1e-6 && px[i] > 0.02 && px[i] < 0.8 ? double(px[i])
                                                                                    : NAN;
    };
    for (const char* channel : {"AO", "AO_uniform", "obscurance", "obscurance_uniform"}) {
        // Tabulate the integral on a fine grid of d and interpolate.
        std::vector<double> table(801);
        for (std::size_t k = 0; k < table.size(); ++k) {
            table[k] = test::corner_closed_form(channel, k * 1e-3, 1.0);
        }
        const Agreement a = compare(img, channel, rays, [&](std::size_t i) {
            const double d = floor_d(i);
            if (std::isnan(d)) {
                return d;
            }
            const double f = d * 1e3;
            const std::size_t k =
                std::min<std::size_t>(static_cast<std::size_t>(f), table.size() - 2);
            return table[k] + (f - k) * (table[k + 1] - table[k]);
        });
        EXPECT_GT(a.pixels, 3000u);
        EXPECT_LT(std::abs(a.mean_error), 1e-3) << channel;
        EXPECT_LT(a.outlier_share, 1e-3) << channel;
    }
}

// A plane whose vertex normals lean alpha from its face: with --normal
// shading the hemisphere leans with them, and the rays below the surface
// count as blocked, so an open plane's AO is the share of the leaning
// hemisphere above it: (1 + cos alpha) / 2 cosine-weighted, 1 - alpha / pi
// uniform. With the geometric normal it is 1, and the key tells them apart.
TEST(Reference, ShadingNormalHemisphereMatchesItsClosedForm) {
    Scene s;
    MeshBuilder b(s);
    b.quad({-50, 0, 50}, {50, 0, 50}, {50, 0, -50}, {-50, 0, -50},
           b.material("m", glm::vec3(0.8f)));
    const double alpha = 30.0 * M_PI / 180.0;
    for (glm::vec3& n : s.normals) {
        n = glm::vec3(std::sin(alpha), std::cos(alpha), 0.0);
    }
    finalize_geometry(s, "leaning normals");
    ReferenceSettings st = settings(32, kStatRays, 1.0, kStatBatches);
    const ImageChannels geometric = render(s, look_down(0.4), st);
    EXPECT_NEAR(geometric.covered_mean("AO"), 1.0, 1e-6);
    st.shading_normal = true;
    const ImageChannels shading = render(s, look_down(0.4), st);
    const std::pair<const char*, double> expected[] = {{"AO", (1 + std::cos(alpha)) / 2},
                                                       {"AO_uniform", 1 - alpha / M_PI}};
    for (const auto& [channel, value] : expected) {
        const Agreement a = compare(shading, channel, kStatRays, [&](std::size_t i) {
            return shading.channel("mask")[i] > 0 ? value : NAN;
        });
        EXPECT_GT(a.pixels, 500u);
        EXPECT_LT(std::abs(a.mean_error), 1e-3) << channel;
        EXPECT_LT(a.outlier_share, 1e-3) << channel;
    }
    ReferenceSettings g = st;
    g.shading_normal = false;
    EXPECT_NE(reference_cache_key(s, look_down(0.4), st),
              reference_cache_key(s, look_down(0.4), g));
}

// Floor y = 0 under a ceiling at height h (a = h / R): cosine AO = a^2,
// uniform AO = a; obscurance with W = 1 - t^2/R^2: cosine form
// a^2 - 2 a^2 ln a, uniform form 1 - (1 - a)^2.
Scene parallel_planes(double h, std::optional<AlphaMask> ceiling_mask = std::nullopt) {
    Scene s;
    MeshBuilder b(s);
    const std::uint32_t floor = b.material("floor", glm::vec3(0.8f));
    const std::uint32_t ceiling = b.material("ceiling", glm::vec3(0.8f));
    s.materials[ceiling].alpha_mask = ceiling_mask;
    b.quad({-50, 0, 50}, {50, 0, 50}, {50, 0, -50}, {-50, 0, -50}, floor);
    b.quad({-50, h, -50}, {50, h, -50}, {50, h, 50}, {-50, h, 50}, ceiling);
    if (ceiling_mask) {
        s.uvs.assign(s.positions.size(), glm::vec2(0.5f));
    }
    finalize_geometry(s, "parallel planes");
    return s;
}

TEST(Reference, ParallelPlanesMatchAnalyticAOAndObscurance) {
    const double a = 0.45; // not dyadic: 0.5 would make the nets exact (SE = 0)
    const int rays = kStatRays;
    ReferenceSettings s = settings(64, rays, 1.0, kStatBatches);
    s.obscurance = true;
    const ImageChannels img = render(parallel_planes(a), look_down(0.4), s);
    const std::pair<const char*, double> expected[] = {
        {"AO", a * a},
        {"AO_uniform", a},
        {"obscurance", a * a - 2 * a * a * std::log(a)},
        {"obscurance_uniform", 1 - (1 - a) * (1 - a)}};
    for (const auto& [channel, value] : expected) {
        const Agreement ag = compare(img, channel, rays, [&](std::size_t) { return value; });
        EXPECT_EQ(ag.pixels, 64u * 64u);
        EXPECT_LT(std::abs(ag.mean_error), 1e-3) << channel;
        EXPECT_LT(ag.outlier_share, 1e-3) << channel;
        // The standard error is calibrated: the mean squared z-score is near
        // that of t with 63 degrees of freedom, 63/61 = 1.03 (over 4096
        // pixels its own spread is about 0.03).
        EXPECT_GT(ag.z2_mean, 0.9) << channel;
        EXPECT_LT(ag.z2_mean, 1.2) << channel;
    }
}

TEST(Reference, AlphaMaskCutsHolesForPrimaryAndAORays) {
    AlphaMask clear{1, 1, {0}, 0.5f};
    AlphaMask solid{1, 1, {255}, 0.5f};
    const ReferenceSettings s = settings(32, 64, 1.0, 8);
    // Under a fully transparent ceiling the floor is unoccluded.
    const ImageChannels open = render(parallel_planes(0.5, clear), look_down(0.4), s);
    for (float v : open.channel("AO")) {
        ASSERT_EQ(v, 1.0f);
    }
    // An opaque mask changes nothing.
    const ImageChannels masked = render(parallel_planes(0.5, solid), look_down(0.4), s);
    const ImageChannels plain = render(parallel_planes(0.5), look_down(0.4), s);
    EXPECT_EQ(masked.channel("AO"), plain.channel("AO"));
    // Seen from above the ceiling, primary rays pass through the holes.
    const ImageChannels above = render(parallel_planes(0.5, clear), look_down(2.0), s);
    for (float depth : above.channel("depth")) {
        ASSERT_NEAR(depth, 2.0, 1e-4);
    }
}

TEST(Reference, SameBitsAtOneAndTwoThreads) {
    const Scene scene = builtin("cornell-like");
    ReferenceSettings s = settings(48, 64, 0.5, 8);
    s.obscurance = true;
    ImageChannels one;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = render(scene, scene.views[0], s, 1);
    }
    ImageChannels two;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
        two = render(scene, scene.views[0], s, 2);
    }
    ASSERT_EQ(one.channels.size(), two.channels.size());
    for (const auto& [name, data] : one.channels) {
        const auto& other = two.channel(name);
        ASSERT_EQ(data.size(), other.size());
        EXPECT_EQ(std::memcmp(data.data(), other.data(), data.size() * sizeof(float)), 0) << name;
    }
}

// Positions are double and traced about the scene's centre, so a scene moved
// 1e8 from the origin (with its camera) gives the AO it gives at the origin.
TEST(Reference, SceneFarFromTheOriginGivesTheSameAO) {
    const Scene near = builtin("corner");
    Scene far = near;
    const glm::dvec3 offset{1e8, -3e7, 5e7};
    for (glm::dvec3& p : far.positions) {
        p += offset;
    }
    View view = near.views.at(0);
    View far_view = view;
    far_view.eye += offset;
    far_view.target += offset;
    const ReferenceSettings s = settings(48, 64, near.ao_radius_world);
    const ImageChannels a = render(near, view, s);
    const ImageChannels b = render(far, far_view, s);
    EXPECT_EQ(a.channel("mask"), b.channel("mask"));
    double difference = 0;
    for (std::size_t i = 0; i < a.pixel_count(); ++i) {
        difference += std::abs(a.channel("AO")[i] - b.channel("AO")[i]) / a.pixel_count();
    }
    EXPECT_GT(a.covered_mean("AO"), 0.0);
    EXPECT_LT(difference, 1e-3); // rounding may turn a grazing ray or two
}

TEST(Reference, RejectsBadSettings) {
    const Scene scene = builtin("plane");
    const EmbreeScene embree(scene, 0);
    ReferenceStats stats;
    for (auto change : std::vector<std::function<void(ReferenceSettings&)>>{
             [](ReferenceSettings& s) { s.rays = 0; },
             [](ReferenceSettings& s) { s.ao_radius_world = 0; },
             [](ReferenceSettings& s) { s.ao_radius_world = -1; },
             [](ReferenceSettings& s) { s.ao_radius_world = NAN; },
             [](ReferenceSettings& s) { s.batches = 4; },
             [](ReferenceSettings& s) { s.width = 0; }}) {
        ReferenceSettings s = settings(8, 64, 1.0, 8);
        change(s);
        EXPECT_THROW(render_reference(embree, scene.views[0], s, stats), InputError);
    }
}

} // namespace
} // namespace ssao
