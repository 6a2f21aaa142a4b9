// A CPU twin of the hemisphere kernel's visibility test (the end point of
// hemi-cosine and mis; renderers/shaders/hemi_family.glsl): the same kernel
// directions (read back from the method's own GLSL through the kernel dump),
// the same depth buffer and normals (read back from the G-buffer), the same
// tangent frame and test, in double. Per pixel the GL value and the twin's
// may differ only where float rounding turns a sample lying on a visibility
// boundary: by at most one sample's weight, on at least 99% of pixels. This
// is the independent check that the GLSL does what its comment says.
#include <cmath>

#include "renderers/gl/gl_context.h"
#include "renderers/kernel_dump.h"
#include "renderers/renderer.h"
#include "renderers/ssao/registry.h"
#include "scenes/camera.h"
#include "scenes/scene_library.h"
#include "tests/gl_test_context.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

constexpr int kSize = 96;

// The G-buffer as the SSAO pass reads it, in GL's window coordinates
// (y up, pixel centres at +0.5) and view space (x right, y up, -z forward).
class DepthBuffer {
  public:
    DepthBuffer(const ImageChannels& img, const Camera& cam, const View& view)
        : img_(img), cam_(cam), tan_half_(std::tan(view.fov_y_deg * M_PI / 360)) {}

    double depth_texel(int x, int y) const { // GL window texel
        x = std::clamp(x, 0, kSize - 1);
        y = std::clamp(y, 0, kSize - 1);
        const double z = img_.channel("depth")[static_cast<std::size_t>(kSize - 1 - y) * kSize + x];
        return z > 0 ? z : 1e30;
    }
    glm::dvec3 view_position(glm::dvec2 window, double z) const {
        const glm::dvec2 ndc = 2.0 * window / double(kSize) - 1.0;
        return {ndc.x * tan_half_ * z, ndc.y * tan_half_ * z, -z};
    }
    glm::dvec2 project(const glm::dvec3& q) const {
        const double z = -q.z;
        const glm::dvec2 ndc(q.x / (z * tan_half_), q.y / (z * tan_half_));
        return (ndc + 1.0) * 0.5 * double(kSize);
    }
    glm::dvec3 normal(int x, int y) const {
        const std::size_t i = static_cast<std::size_t>(kSize - 1 - y) * kSize + x;
        const glm::dvec3 world(img_.channel("Ng.X")[i], img_.channel("Ng.Y")[i],
                               img_.channel("Ng.Z")[i]);
        const glm::dvec3 c = cam_.rotate_to_camera(world);
        return glm::normalize(glm::dvec3(c.x, c.y, -c.z));
    }

  private:
    const ImageChannels& img_;
    const Camera& cam_;
    double tan_half_;
};

// Duff et al. 2017, as the prelude's tangent_frame with no turn.
void tangent_frame(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
    const double s = n.z >= 0 ? 1.0 : -1.0;
    const double a = -1.0 / (s + n.z);
    const double c = n.x * n.y * a;
    t = {1.0 + s * n.x * n.x * a, s * c, -s * n.x};
    b = glm::cross(n, t);
}

// The end-point test of hemi_visibility: hidden when more than 0.05 R
// behind the depth buffer and that surface within R of p in depth.
double visible(const DepthBuffer& db, const glm::dvec3& p, const glm::dvec3& w, double radius) {
    const glm::dvec3 q = p + radius * w;
    const glm::dvec2 at = db.project(q);
    const double z_b =
        db.depth_texel(static_cast<int>(std::floor(at.x)), static_cast<int>(std::floor(at.y)));
    const double delta = -q.z - z_b;
    return delta > 0.05 * radius && std::abs(z_b + p.z) <= radius ? 0.0 : 1.0;
}

struct TwinResult {
    std::size_t pixels = 0;
    std::size_t within = 0;
};

TwinResult compare_with_twin(const Scene& scene, const std::string& method, int samples) {
    const View& view = scene.views[0];
    Renderer renderer(*test::gl_context(), scene);
    RenderSettings s;
    s.width = s.height = kSize;
    s.method = method;
    s.samples = samples;
    s.seed = 3;
    s.blur = false;
    s.clamp_ao = false;
    s.warmup_frames = 0;
    s.timed_frames = 1;
    const RenderOutput out = renderer.render(view, s);
    const KernelDump dump(find_ssao_method(method), samples);
    const std::vector<glm::vec3> kernel = dump.directions(s.seed);
    const int count = dump.count();
    const Camera cam(view, kSize, kSize);
    const DepthBuffer db(out.image, cam, view);
    const double radius = scene.ao_radius_world;
    const bool mis = method == "mis";
    const double max_weight = (mis ? 4.0 / 3.0 : 1.0) / count;
    TwinResult r;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const double z = db.depth_texel(x, y);
            if (z >= 1e30) {
                continue;
            }
            const glm::dvec3 p = db.view_position({x + 0.5, y + 0.5}, z);
            const glm::dvec3 n = db.normal(x, y);
            glm::dvec3 t;
            glm::dvec3 b;
            tangent_frame(n, t, b);
            const int cell = (x & 3) | ((y & 3) << 2);
            double sum = 0;
            for (int i = 0; i < count; ++i) {
                const glm::dvec3 d(kernel[static_cast<std::size_t>(cell * count + i)]);
                const double v = visible(db, p, d.x * t + d.y * b + d.z * n, radius);
                sum += mis ? v * 4 * d.z / (1 + 2 * d.z) : v;
            }
            const double twin = sum / count;
            const double gl =
                out.image.channel("AO")[static_cast<std::size_t>(kSize - 1 - y) * kSize + x];
            ++r.pixels;
            r.within += std::abs(gl - twin) <= max_weight + 1e-5;
        }
    }
    return r;
}

bool has_gl() {
    return test::gl_context() != nullptr;
}

TEST(HemisphereTwin, GlMatchesTheCpuTwinOnBuiltinScenes) {
    if (!has_gl()) {
        GTEST_SKIP() << "no OpenGL 4.5 context here";
    }
    for (const char* name : {"sphere-on-plane", "stairs"}) {
        const Scene scene = load_scene(resolve_scene_card(name, "."));
        for (const char* method : {"hemi-cosine", "mis"}) {
            const TwinResult r = compare_with_twin(scene, method, 32);
            ASSERT_GT(r.pixels, 2000u) << name;
            EXPECT_GE(r.within, 0.99 * r.pixels)
                << name << " " << method << ": " << r.within << " of " << r.pixels;
        }
    }
}

TEST(HemisphereTwin, GlMatchesTheCpuTwinOnSibenik) {
    const SceneCard card = resolve_scene_card("sibenik", default_cards_dir());
    if (!card.model || !std::filesystem::exists(*card.model)) {
        GTEST_SKIP() << "shared scene not present: sibenik";
    }
    if (!has_gl()) {
        GTEST_SKIP() << "no OpenGL 4.5 context here";
    }
    const Scene scene = load_scene(card);
    for (const char* method : {"hemi-cosine", "mis"}) {
        const TwinResult r = compare_with_twin(scene, method, 32);
        ASSERT_GT(r.pixels, 2000u);
        EXPECT_GE(r.within, 0.99 * r.pixels) << method << ": " << r.within << " of " << r.pixels;
    }
}

} // namespace
} // namespace ssao
