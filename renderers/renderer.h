// The frame: G-buffer, SSAO of one method at N samples, the separable
// bilateral blur, and Phong shading of the raw, blurred and uniform AO (and
// of a given reference AO). Times each pass over K frames after warm-up.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/image.h"
#include "renderers/gl/gl_context.h"
#include "renderers/ssao/registry.h"
#include "scenes/scene.h"

namespace ssao {

struct BlurSettings {
    int radius_px = 4;         // taps per side (9 per direction)
    float sigma_px = 2.0f;     // spatial Gaussian
    float depth_scale = 0.05f; // depth weight exp(-(dz / (k z))^2)
};

struct RenderSettings {
    int width = 512;
    int height = 512;
    std::string method = "mis";
    int samples = 24; // depth fetches per pixel
    std::map<std::string, std::string> params;
    bool blur = true;
    bool ssao_shading_normal = false; // default: the geometric normal, as the reference
    std::uint32_t seed = 0;
    // One untimed frame first: paired against two in each of 882 rows of the
    // quick study's sweep, the timed frame's median moved by a factor of
    // 1.0001 (standard error 0.0014); with none, by 1.0050 (0.0021), since
    // a row's first frame, after the CPU work between rows, is slower
    // (results/perf/warmup_frames.txt).
    int warmup_frames = 1;
    int timed_frames = 5;
    BlurSettings blur_settings;
    float ambient = 0.4f;
    bool clamp_ao = true;      // false: the raw estimate (tests of an estimator's mean)
    double radius_scale = 1.0; // the AO radius is the scene's times this
    // Only what a search's objective reads (ssaobench tune): AO, AO_blurred
    // with the blur, mask and depth, one untimed frame, and the G-buffer
    // drawn again only when the view or size differs from the last render's.
    bool ao_only = false;
    // false: the image leaves out what is the same in every row of a sweep's
    // view: depth, Ng.* and Ns.* (the G-buffer; the reference holds the path
    // tracer's, `render` writes the raster's), shaded_uniform.* and
    // shaded_reference.* (Renderer::shade_view draws those once a view).
    bool view_channels = true;
    // When set, used instead of looking `method` up in the registry (the
    // benchmarks' bare fetch loop, which is not an SSAO method).
    const SsaoMethod* method_definition = nullptr;
};

struct PassTime {
    double median_ms = 0;
    double min_ms = 0;
    double max_ms = 0;
};

struct RenderOutput {
    // AO, AO_blurred, shaded.R/G/B (raw AO), shaded_blurred.*, mask, and with
    // view_channels depth, Ng.*, Ns.* (world), shaded_uniform.* and
    // shaded_reference.* (with a reference AO).
    ImageChannels image;
    std::map<std::string, PassTime> passes; // gbuffer, ssao, blur, shading
    PassTime frame;
    // Every frame's times in order, the warm-up frames first: per pass and
    // "frame" (their sum); what `passes` and `frame` summarise.
    std::map<std::string, std::vector<double>> each_frame_ms;
    std::string timing_mode;
    SampleLayout layout;
    std::map<std::string, std::string> params; // with defaults
    std::uint32_t zero_weight_samples = 0;     // per frame (mis-paper's guarded 0/0)
    int accumulated_frames = 1;                // render_accumulated's K
};

// The SSAO programs compiled in one GL context, by fragment source; shared
// by the renderers of a sweep's scenes, so that each method is compiled (and
// JIT-compiled by a software driver at its first draw) once per run rather
// than once per scene. Compiling is outside what is timed either way.
class SsaoPrograms {
  public:
    SsaoPrograms();
    ~SsaoPrograms();
    SsaoPrograms(const SsaoPrograms&) = delete;
    SsaoPrograms& operator=(const SsaoPrograms&) = delete;
    unsigned get(const std::string& fragment_source); // the GL program name

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

class Renderer {
  public:
    // Without `programs`, the renderer keeps its own.
    Renderer(const GLContext& context, const Scene& scene,
             std::shared_ptr<SsaoPrograms> programs = nullptr);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // `reference_ao` (width x height, row 0 at the top) adds its shading.
    RenderOutput render(const View& view, const RenderSettings& settings,
                        const std::vector<float>* reference_ao = nullptr);

    // The channels that every render of the view at this size shares:
    // mask, shaded_uniform.* (uniform ambient) and shaded_reference.* (the
    // shading of `reference_ao`), the same bits as render() gives them; no
    // SSAO pass, nothing timed.
    ImageChannels shade_view(const View& view, const RenderSettings& settings,
                             const std::vector<float>& reference_ao);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The steady state of temporal accumulation with a static camera (TAA's
// running mean): the mean of K = `frames` renders with the seeds
// seed K, ..., seed K + K - 1, so that the rows of two seeds share no frame.
// Every channel is averaged in double, so the channels that do not change
// between frames (G-buffer, reference shading) keep their bits; each frame
// is clamped before the mean, as TAA averages what was displayed. Pass times
// are the first frame's: the per-frame cost that accumulation amortises.
RenderOutput render_accumulated(Renderer& renderer, const View& view,
                                const RenderSettings& settings, int frames,
                                const std::vector<float>* reference_ao = nullptr);

} // namespace ssao
