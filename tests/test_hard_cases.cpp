// The hard-case suite: the harness's own numbers hold there. The reference
// is invariant under translation and scale of the scene (with the radius
// and views transformed alike), and the renderer's depth, reconstructed into
// positions, stays within 1% of the AO radius of the reference's.
#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "renderers/gl/gl_context.h"
#include "renderers/gl/gl_util.h"
#include "renderers/renderer.h"
#include "renderers/shader_library.h"
#include "renderers/ssao/registry.h"
#include "scenes/builtin/builtin_scenes.h"
#include "scenes/camera.h"
#include "scenes/scene_library.h"
#include "tests/test_util.h"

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
            const SampleLayout layout = m.layout(n, resolve_params(m, n, {}));
            EXPECT_LE(layout.fetches, n) << m.name;
            EXPECT_GE(layout.fetches, 1) << m.name;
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

namespace ssao {
namespace {

// Runs `body` (GLSL statements over xi[i], writing out[i]) for each input,
// in a compute shader built on a method's own GLSL.
std::vector<glm::vec4> run_glsl(const std::string& method, const std::vector<glm::vec2>& xi,
                                const std::string& body, std::uint32_t* zero_weights = nullptr) {
    const SsaoMethod& m = find_ssao_method(method);
    const std::map<std::string, std::string> params = resolve_params(m, 24, {});
    const std::string source = ssao_method_source(m, params) + R"(
layout(local_size_x = 1) in;
layout(std430, binding = 5) readonly buffer Inputs { vec2 xi[]; };
layout(std430, binding = 6) writeonly buffer Outputs { vec4 out_value[]; };
void main() {
    int i = int(gl_GlobalInvocationID.x);
    )" + body + "\n}\n";
    gl::Program program = gl::link_compute_program(source);
    set_param_uniforms(program.id(), m, params);
    gl::Buffer in = gl::make_buffer(xi.data(), xi.size() * sizeof(glm::vec2));
    gl::Buffer out = gl::make_buffer(nullptr, xi.size() * sizeof(glm::vec4));
    const std::uint32_t zero = 0;
    gl::Buffer counters = gl::make_buffer(&zero, 16, GL_DYNAMIC_STORAGE_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, counters.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, in.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, out.id());
    glUseProgram(program.id());
    glDispatchCompute(static_cast<GLuint>(xi.size()), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> result(xi.size());
    glGetNamedBufferSubData(out.id(), 0, static_cast<GLsizeiptr>(result.size() * sizeof(glm::vec4)),
                            result.data());
    if (zero_weights) {
        glGetNamedBufferSubData(counters.id(), 0, sizeof *zero_weights, zero_weights);
    }
    gl::check("sampler test");
    return result;
}

// The samplers at their limits (xi = 0, xi -> 1; theta = 0 and pi/2, where
// the paper's per-(theta, phi) densities vanish): finite unit directions in
// the hemisphere, the same as double-precision evaluations of their inverse
// CDFs to float accuracy (the largest relative error is printed), finite
// balance-heuristic weights, and mis-paper's guarded 0/0 counted.
TEST(HardCases, SamplersAtTheirLimits) {
    const auto context = try_context();
    if (!context) {
        GTEST_SKIP() << "no OpenGL 4.5 context here";
    }
    const float below_one = 1.0f - 0x1p-24f;
    std::vector<glm::vec2> xi;
    for (float a : {0.0f, 1e-7f, 0.25f, 0.5f, 0.999f, below_one}) {
        for (float b : {0.0f, 0.5f, below_one}) {
            xi.push_back({a, b});
        }
    }
    for (const bool cosine : {true, false}) {
        const auto dirs = run_glsl("mis", xi,
                                   cosine ? "out_value[i] = vec4(cosine_direction(xi[i]), 0.0);"
                                          : "out_value[i] = vec4(uniform_direction(xi[i]), 0.0);");
        double worst = 0;
        for (std::size_t i = 0; i < xi.size(); ++i) {
            const glm::vec3 d(dirs[i]);
            ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z));
            EXPECT_NEAR(glm::length(d), 1.0f, 2e-6f);
            EXPECT_GE(d.z, 0.0f);
            // The inverse CDFs in double: cos theta = sqrt(1 - xi1) (cosine) or 1 - xi1.
            const double x1 = xi[i].x;
            const double phi = 2 * M_PI * xi[i].y;
            const double z = cosine ? std::sqrt(1 - x1) : 1 - x1;
            const double r = std::sqrt(std::max(0.0, 1 - z * z));
            const glm::dvec3 exact(r * std::cos(phi), r * std::sin(phi), z);
            worst = std::max(worst, glm::length(glm::dvec3(d) - exact));
        }
        EXPECT_LT(worst, 1e-6) << (cosine ? "cosine" : "uniform");
        std::printf("%s mapping: largest float32 vs float64 error %.3g\n",
                    cosine ? "cosine" : "uniform", worst);
    }
    // mis's balance-heuristic weights 4c/(1+2c) and 2/(1+2c) at c in [0, 1].
    const auto weights = run_glsl("mis", xi, R"(vec3 d = uniform_direction(xi[i]);
    out_value[i] = vec4(4.0 * d.z / (1.0 + 2.0 * d.z), 2.0 / (1.0 + 2.0 * d.z), d.z, 0.0);)");
    for (const glm::vec4& w : weights) {
        EXPECT_TRUE(std::isfinite(w.x) && std::isfinite(w.y));
        EXPECT_LE(w.x, 4.0f / 3.0f + 1e-6f);
        EXPECT_LE(w.y, 2.0f + 1e-6f);
    }
    // mis-paper's printed weights: pdf1 = cos sin / pi at theta_a = asin(xi),
    // pdf2 = sin / (2 pi) at theta_b = acos(1 - xi'): 0/0 when both xi are 0.
    std::uint32_t zero_weights = 0;
    const auto paper = run_glsl("mis-paper", xi, R"(float sin_a = xi[i].x;
    float cos_a = sqrt(max(0.0, 1.0 - sin_a * sin_a));
    float cos_b = 1.0 - xi[i].x;
    float sin_b = sqrt(max(0.0, 1.0 - cos_b * cos_b));
    out_value[i] = vec4(balance(cos_a * sin_a / PI, sin_b / (2.0 * PI)), 0.0, 0.0, 0.0);
    flush_zero_weights();)",
                                &zero_weights);
    std::size_t expected_zero = 0;
    for (std::size_t i = 0; i < xi.size(); ++i) {
        EXPECT_TRUE(std::isfinite(paper[i].x) && paper[i].x >= 0.0f && paper[i].x <= 1.0f);
        expected_zero += xi[i].x == 0.0f;
    }
    EXPECT_EQ(zero_weights, expected_zero); // xi = 0: the guarded 0/0, counted
}

} // namespace
} // namespace ssao
