#include "renderers/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "common/depth_layers.h"
#include "common/error.h"
#include "common/stage_profile.h"
#include "renderers/gl/gl_util.h"
#include "renderers/gpu_scene.h"
#include "renderers/shader_library.h"
#include "scenes/camera.h"

namespace ssao {

namespace {

// Per-pass times: GL_TIME_ELAPSED where the driver's queries are
// trustworthy, else a wall clock after glFinish (llvmpipe).
class PassTimer {
  public:
    explicit PassTimer(bool gpu) : gpu_(gpu) {
        if (gpu_) {
            GLuint q = 0;
            glCreateQueries(GL_TIME_ELAPSED, 1, &q);
            query_ = gl::Query(q);
        }
    }
    double time(const std::function<void()>& pass) {
        if (gpu_) {
            glBeginQuery(GL_TIME_ELAPSED, query_.id());
            pass();
            glEndQuery(GL_TIME_ELAPSED);
            GLuint64 ns = 0;
            glGetQueryObjectui64v(query_.id(), GL_QUERY_RESULT, &ns);
            return static_cast<double>(ns) * 1e-6;
        }
        glFinish();
        const auto start = std::chrono::steady_clock::now();
        pass();
        glFinish();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    }

  private:
    bool gpu_;
    gl::Query query_;
};

PassTime summarize(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms.front(), ms.back()};
}

void set(GLuint program, const char* name, int v) {
    glProgramUniform1i(program, glGetUniformLocation(program, name), v);
}
void set(GLuint program, const char* name, unsigned v) {
    glProgramUniform1ui(program, glGetUniformLocation(program, name), v);
}
void set(GLuint program, const char* name, float v) {
    glProgramUniform1f(program, glGetUniformLocation(program, name), v);
}
void set(GLuint program, const char* name, glm::ivec2 v) {
    glProgramUniform2i(program, glGetUniformLocation(program, name), v.x, v.y);
}
void set(GLuint program, const char* name, glm::vec3 v) {
    glProgramUniform3f(program, glGetUniformLocation(program, name), v.x, v.y, v.z);
}
void set(GLuint program, const char* name, const glm::mat3& m) {
    glProgramUniformMatrix3fv(program, glGetUniformLocation(program, name), 1, GL_FALSE, &m[0][0]);
}
void set(GLuint program, const char* name, const glm::mat4& m) {
    glProgramUniformMatrix4fv(program, glGetUniformLocation(program, name), 1, GL_FALSE, &m[0][0]);
}

struct Targets {
    Targets(int w, int h)
        : depth_buffer(gl::make_texture(GL_DEPTH_COMPONENT32F, w, h)),
          linear_depth(gl::make_texture(GL_R32F, w, h)),
          geometric_normal(gl::make_texture(GL_RGBA32F, w, h)),
          shading_normal(gl::make_texture(GL_RGBA32F, w, h)),
          base_color(gl::make_texture(GL_RGBA8, w, h)), ao_raw(gl::make_texture(GL_R32F, w, h)),
          ao_half(gl::make_texture(GL_R32F, w, h)), ao_blurred(gl::make_texture(GL_R32F, w, h)),
          ao_input(gl::make_texture(GL_R32F, w, h)), shaded(gl::make_texture(GL_RGBA32F, w, h)),
          back_depth(gl::make_texture(GL_R32F, w, h)),
          back_depth_buffer(gl::make_texture(GL_DEPTH_COMPONENT32F, w, h)),
          second_depth(gl::make_texture(GL_R32F, w, h)),
          second_depth_buffer(gl::make_texture(GL_DEPTH_COMPONENT32F, w, h)),
          gbuffer(gl::make_framebuffer(
              {linear_depth.id(), geometric_normal.id(), shading_normal.id(), base_color.id()},
              depth_buffer.id())),
          raw_fbo(gl::make_framebuffer({ao_raw.id()})),
          half_fbo(gl::make_framebuffer({ao_half.id()})),
          blurred_fbo(gl::make_framebuffer({ao_blurred.id()})),
          shaded_fbo(gl::make_framebuffer({shaded.id()})),
          back_fbo(gl::make_framebuffer({back_depth.id()}, back_depth_buffer.id())),
          second_fbo(gl::make_framebuffer({second_depth.id()}, second_depth_buffer.id())) {}
    gl::Texture depth_buffer, linear_depth, geometric_normal, shading_normal, base_color;
    gl::Texture ao_raw, ao_half, ao_blurred, ao_input, shaded;
    // The optional depth layers (SsaoMethod::layers), linear depth, 0 = none.
    gl::Texture back_depth, back_depth_buffer, second_depth, second_depth_buffer;
    gl::Framebuffer gbuffer, raw_fbo, half_fbo, blurred_fbo, shaded_fbo, back_fbo, second_fbo;
};

// A fresh image of the G-buffer's linear depth and its coverage mask.
void read_depth_and_mask(const Targets& t, int width, int height, ImageChannels& img) {
    img = ImageChannels(width, height);
    img.channels["depth"] = gl::read_texture(t.linear_depth.id(), width, height, 1);
    std::vector<float>& mask = img.add_channel("mask");
    for (std::size_t i = 0; i < mask.size(); ++i) {
        mask[i] = img.channels["depth"][i] > 0 ? 1.0f : 0.0f;
    }
}

bool same_view(const View& a, const View& b) {
    return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fov_y_deg == b.fov_y_deg &&
           a.near == b.near && a.far == b.far;
}

} // namespace

struct Renderer::Impl {
    Impl(const GLContext& c, const Scene& s)
        : context(c), scene(s), gpu(s),
          gbuffer_program(
              gl::link_program(shader_text("gbuffer.vert.glsl"), shader_text("gbuffer.frag.glsl"))),
          blur_program(
              gl::link_program(shader_text("fullscreen.vert.glsl"), shader_text("blur.frag.glsl"))),
          shade_program(gl::link_program(shader_text("fullscreen.vert.glsl"),
                                         shader_text("shade.frag.glsl"))),
          counters(gl::make_buffer(nullptr, 16, GL_DYNAMIC_STORAGE_BIT)) {
        GLuint vao = 0;
        glCreateVertexArrays(1, &vao);
        empty_vao = gl::VertexArray(vao);
    }

    void draw_fullscreen(GLuint program, GLuint framebuffer, glm::ivec2 size) const {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glViewport(0, 0, size.x, size.y);
        glDisable(GL_DEPTH_TEST);
        glUseProgram(program);
        glBindVertexArray(empty_vao.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

    void gbuffer_pass(const Camera& cam, const Targets& t) const {
        glBindFramebuffer(GL_FRAMEBUFFER, t.gbuffer.id());
        glViewport(0, 0, cam.width(), cam.height());
        glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GREATER); // reversed Z: near is 1
        glDisable(GL_CULL_FACE);
        const float zero[4] = {0, 0, 0, 0};
        for (int i = 0; i < 4; ++i) {
            glClearBufferfv(GL_COLOR, i, zero);
        }
        glClearBufferfv(GL_DEPTH, 0, zero);
        glUseProgram(gbuffer_program.id());
        gpu.bind_buffers();
        gpu.draw();
    }

    // One depth layer behind the G-buffer's (gbuffer.frag.glsl's u_layer).
    void layer_pass(const Targets& t, const std::string& layer, glm::ivec2 size) const {
        const bool back = layer == "backface";
        glBindFramebuffer(GL_FRAMEBUFFER, back ? t.back_fbo.id() : t.second_fbo.id());
        glViewport(0, 0, size.x, size.y);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GREATER); // reversed Z: the nearest kept
        glDisable(GL_CULL_FACE);
        const float zero[4] = {0, 0, 0, 0};
        glClearBufferfv(GL_COLOR, 0, zero);
        glClearBufferfv(GL_DEPTH, 0, zero);
        const GLuint p = gbuffer_program.id();
        glUseProgram(p);
        set(p, "u_layer", back ? 1 : 2);
        set(p, "u_layer_gap",
            static_cast<float>((back ? kBackFaceGap : kTwoLayerSeparation) * layer_radius));
        glBindTextureUnit(4, t.linear_depth.id());
        gpu.bind_buffers();
        gpu.draw();
        set(p, "u_layer", 0);
    }

    // The layers the method being rendered reads (none for most).
    void layers_pass(const Targets& t, glm::ivec2 size) const {
        for (const std::string& layer : layers) {
            layer_pass(t, layer, size);
        }
    }

    void blur_pass(const Targets& t, glm::ivec2 size, const BlurSettings& b) const {
        const GLuint p = blur_program.id();
        set(p, "u_size", size);
        set(p, "u_radius_px", b.radius_px);
        set(p, "u_sigma_px", b.sigma_px);
        set(p, "u_depth_scale", b.depth_scale);
        glBindTextureUnit(1, t.linear_depth.id());
        set(p, "u_direction", glm::ivec2(1, 0));
        glBindTextureUnit(0, t.ao_raw.id());
        draw_fullscreen(p, t.half_fbo.id(), size);
        set(p, "u_direction", glm::ivec2(0, 1));
        glBindTextureUnit(0, t.ao_half.id());
        draw_fullscreen(p, t.blurred_fbo.id(), size);
    }

    void shade_pass(const Targets& t, GLuint ao, bool uniform_ambient, glm::ivec2 size) const {
        set(shade_program.id(), "u_uniform_ambient", uniform_ambient ? 1 : 0);
        glBindTextureUnit(0, ao);
        glBindTextureUnit(1, t.linear_depth.id());
        glBindTextureUnit(2, t.shading_normal.id());
        glBindTextureUnit(3, t.base_color.id());
        draw_fullscreen(shade_program.id(), t.shaded_fbo.id(), size);
    }

    void ssao_pass(const Targets& t, GLuint program, bool shading_normal, glm::ivec2 size) const {
        glBindTextureUnit(0, t.linear_depth.id());
        glBindTextureUnit(1, shading_normal ? t.shading_normal.id() : t.geometric_normal.id());
        glBindTextureUnit(2, t.back_depth.id());
        glBindTextureUnit(3, t.second_depth.id());
        draw_fullscreen(program, t.raw_fbo.id(), size);
    }

    RenderOutput render(const View& view, const RenderSettings& s,
                        const std::vector<float>* reference_ao);
    GLuint prepare_ssao(const SsaoMethod& method, const View& view, const RenderSettings& s,
                        const RenderOutput& out);
    void prepare_shading(const View& view, const RenderSettings& s,
                         const glm::mat3& view_rotation) const;
    void time_frames(const Camera& cam, const Targets& t, GLuint ssao, const RenderSettings& s,
                     RenderOutput& out);
    void read_back(const Targets& t, const RenderSettings& s, const glm::mat3& view_rotation,
                   const std::vector<float>* reference_ao, ImageChannels& img) const;
    void shade_view_channels(const Targets& t, const RenderSettings& s,
                             const std::vector<float>* reference_ao, ImageChannels& img) const;
    ImageChannels shade_view(const View& view, const RenderSettings& s,
                             const std::vector<float>& reference_ao);
    void draw_ao_only(const Camera& cam, const View& view, const Targets& t, GLuint ssao,
                      const RenderSettings& s, RenderOutput& out);
    glm::mat3 prepare_view(const Camera& cam, const View& view, const RenderSettings& s);
    void ensure_gbuffer(const Camera& cam, const View& view, const Targets& t);

    // The render targets at this size, kept between renders of one size.
    const Targets& targets(int width, int height) {
        if (!cached_targets || cached_size != glm::ivec2(width, height)) {
            cached_targets.reset();
            cached_targets = std::make_unique<Targets>(width, height);
            cached_size = glm::ivec2(width, height);
            gbuffer_view.reset();
        }
        return *cached_targets;
    }

    const GLContext& context;
    const Scene& scene;
    GpuScene gpu;
    gl::Program gbuffer_program, blur_program, shade_program;
    gl::VertexArray empty_vao;
    gl::Buffer counters;
    std::unique_ptr<Targets> cached_targets;
    glm::ivec2 cached_size{0, 0};
    std::optional<View> gbuffer_view; // what the cached targets' G-buffer shows
    std::shared_ptr<SsaoPrograms> ssao_programs;
    std::vector<std::string> layers;       // the depth layers of the method being rendered
    double layer_radius = 0;               // R of this render, view units
    std::vector<std::string> layers_drawn; // those the cached targets hold for gbuffer_view
    double layers_radius_drawn = 0;        // and the R they were drawn for
};

struct SsaoPrograms::Impl {
    std::map<std::string, gl::Program> programs;
};

namespace {

// The method's SSAO program; a GLSL error names the method and its file,
// whose line numbers the log's "1:LINE" are (the file is source string 1).
GLuint ssao_program(SsaoPrograms& programs, const SsaoMethod& method,
                    const std::map<std::string, std::string>& params) {
    try {
        return programs.get(ssao_fragment_source(method, params));
    } catch (const std::runtime_error& e) {
        const std::string file =
            method.shader.rfind("file:", 0) == 0 ? method.shader.substr(5) : method.shader;
        throw InputError("method " + method.name + " (" + file +
                         "): its shader does not compile; in the log, 1:LINE is the file's "
                         "line LINE and 0:LINE the common library's:\n" +
                         std::string(e.what()).substr(0, 4000));
    }
}

} // namespace

SsaoPrograms::SsaoPrograms() : impl_(std::make_unique<Impl>()) {}
SsaoPrograms::~SsaoPrograms() = default;

unsigned SsaoPrograms::get(const std::string& fragment_source) {
    auto it = impl_->programs.find(fragment_source);
    if (it == impl_->programs.end()) {
        it = impl_->programs
                 .emplace(fragment_source,
                          gl::link_program(shader_text("fullscreen.vert.glsl"), fragment_source))
                 .first;
    }
    return it->second.id();
}

namespace {

void store_rgb(ImageChannels& img, const std::string& name, const std::vector<float>& rgba) {
    const char* axes[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        std::vector<float>& out = img.add_channel(name + "." + axes[c]);
        for (std::size_t i = 0; i < out.size(); ++i) {
            out[i] = rgba[4 * i + static_cast<std::size_t>(c)];
        }
    }
}

// View-space normals back to world space, as the reference writes them.
void store_normals(ImageChannels& img, const std::string& name, const std::vector<float>& rgba,
                   const glm::mat3& view_rotation) {
    const glm::mat3 to_world = glm::transpose(view_rotation);
    const char* axes[3] = {"X", "Y", "Z"};
    std::vector<float>* out[3];
    for (int c = 0; c < 3; ++c) {
        out[c] = &img.add_channel(name + "." + axes[c]);
    }
    for (std::size_t i = 0; i < img.pixel_count(); ++i) {
        const glm::vec3 n = to_world * glm::vec3(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]);
        for (int c = 0; c < 3; ++c) {
            (*out[c])[i] = n[c];
        }
    }
}

std::vector<float> flipped_rows(const std::vector<float>& top_first, int width, int height) {
    std::vector<float> out(top_first.size());
    for (int y = 0; y < height; ++y) {
        std::copy_n(top_first.begin() + static_cast<std::ptrdiff_t>(y) * width, width,
                    out.begin() + static_cast<std::ptrdiff_t>(height - 1 - y) * width);
    }
    return out;
}

} // namespace

// The SSAO program of the method with its uniforms for this render.
GLuint Renderer::Impl::prepare_ssao(const SsaoMethod& method, const View& view,
                                    const RenderSettings& s, const RenderOutput& out) {
    const GLuint sp = ssao_program(*ssao_programs, method, out.params);
    const double tan_half = std::tan(0.5 * view.fov_y_deg * M_PI / 180.0);
    set(sp, "u_size", glm::ivec2(s.width, s.height));
    set(sp, "u_tan_half_fov_y", static_cast<float>(tan_half));
    set(sp, "u_aspect", static_cast<float>(s.width) / static_cast<float>(s.height));
    set(sp, "u_radius",
        static_cast<float>(scene.ao_radius_world * s.radius_scale *
                           common_param_value(out.params, kRadiusParam)));
    set(sp, "u_proj_scale", static_cast<float>(s.height / (2.0 * tan_half)));
    set_layout_uniforms(sp, out.layout, s.samples);
    set(sp, "u_seed", static_cast<unsigned>(s.seed));
    set(sp, "u_clamp", s.clamp_ao ? 1 : 0);
    set(sp, "u_ao_scale", static_cast<float>(common_param_value(out.params, kAoScaleParam)));
    set(sp, "u_ao_offset", static_cast<float>(common_param_value(out.params, kAoOffsetParam)));
    set_param_uniforms(sp, method, out.params);
    return sp;
}

void Renderer::Impl::prepare_shading(const View& view, const RenderSettings& s,
                                     const glm::mat3& view_rotation) const {
    const GLuint shp = shade_program.id();
    const double tan_half = std::tan(0.5 * view.fov_y_deg * M_PI / 180.0);
    set(shp, "u_size", glm::ivec2(s.width, s.height));
    set(shp, "u_tan_half_fov_y", static_cast<float>(tan_half));
    set(shp, "u_aspect", static_cast<float>(s.width) / static_cast<float>(s.height));
    set(shp, "u_light_direction_view", view_rotation * scene.light.direction);
    set(shp, "u_light_color", scene.light.color);
    set(shp, "u_ambient", s.ambient);
}

// The warm-up frames, then the timed ones: each pass timed on its own, the
// median, min and max of the timed frames kept, and every frame's times.
void Renderer::Impl::time_frames(const Camera& cam, const Targets& t, GLuint ssao,
                                 const RenderSettings& s, RenderOutput& out) {
    const glm::ivec2 size(s.width, s.height);
    PassTimer timer(context.timer_queries_trustworthy());
    out.timing_mode = context.timer_queries_trustworthy()
                          ? "GL_TIME_ELAPSED queries"
                          : "wall clock after glFinish (GL_TIME_ELAPSED is unreliable on " +
                                context.renderer() + ")";
    const std::uint32_t zero = 0;
    for (int frame = 0; frame < s.warmup_frames + s.timed_frames; ++frame) {
        glNamedBufferSubData(counters.id(), 0, sizeof zero, &zero);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, counters.id());
        std::map<std::string, double> pass;
        pass["gbuffer"] = timer.time([&] { gbuffer_pass(cam, t); });
        if (!layers.empty()) {
            pass["layers"] = timer.time([&] { layers_pass(t, size); });
        }
        pass["ssao"] = timer.time([&] { ssao_pass(t, ssao, s.ssao_shading_normal, size); });
        if (s.blur) {
            pass["blur"] = timer.time([&] { blur_pass(t, size, s.blur_settings); });
        }
        pass["shading"] = timer.time(
            [&] { shade_pass(t, s.blur ? t.ao_blurred.id() : t.ao_raw.id(), false, size); });
        double total = 0;
        for (const auto& [name, value] : pass) {
            out.each_frame_ms[name].push_back(value);
            total += value;
        }
        out.each_frame_ms["frame"].push_back(total);
    }
    gl::check("frame");
    for (const auto& [name, values] : out.each_frame_ms) {
        const PassTime timed =
            summarize(std::vector<double>(values.begin() + s.warmup_frames, values.end()));
        if (name == "frame") {
            out.frame = timed;
        } else {
            out.passes[name] = timed;
        }
    }
    glGetNamedBufferSubData(counters.id(), 0, sizeof out.zero_weight_samples,
                            &out.zero_weight_samples);
}

// The G-buffer, the raw and blurred AO and the shaded images (with the
// reference's AO too, when given) read back into `img`.
void Renderer::Impl::read_back(const Targets& t, const RenderSettings& s,
                               const glm::mat3& view_rotation,
                               const std::vector<float>* reference_ao, ImageChannels& img) const {
    const glm::ivec2 size(s.width, s.height);
    read_depth_and_mask(t, s.width, s.height, img);
    if (s.view_channels) {
        store_normals(img, "Ng", gl::read_texture(t.geometric_normal.id(), s.width, s.height, 4),
                      view_rotation);
        store_normals(img, "Ns", gl::read_texture(t.shading_normal.id(), s.width, s.height, 4),
                      view_rotation);
    } else {
        img.channels.erase("depth");
    }
    img.channels["AO"] = gl::read_texture(t.ao_raw.id(), s.width, s.height, 1);
    for (const std::string& layer : layers) { // what the method read, for its CPU twin's tests
        img.channels["depth_" + layer] = gl::read_texture(
            (layer == "backface" ? t.back_depth : t.second_depth).id(), s.width, s.height, 1);
    }
    auto shade_into = [&](const std::string& name, GLuint ao, bool uniform_ambient) {
        shade_pass(t, ao, uniform_ambient, size);
        store_rgb(img, name, gl::read_texture(t.shaded.id(), s.width, s.height, 4));
    };
    shade_into("shaded", t.ao_raw.id(), false);
    if (s.blur) {
        img.channels["AO_blurred"] = gl::read_texture(t.ao_blurred.id(), s.width, s.height, 1);
        shade_into("shaded_blurred", t.ao_blurred.id(), false);
    }
    if (s.view_channels) {
        shade_view_channels(t, s, reference_ao, img);
    }
    gl::check("read-back");
}

// shaded_uniform and, with a reference AO, shaded_reference, from the
// G-buffer in `t`.
void Renderer::Impl::shade_view_channels(const Targets& t, const RenderSettings& s,
                                         const std::vector<float>* reference_ao,
                                         ImageChannels& img) const {
    const glm::ivec2 size(s.width, s.height);
    shade_pass(t, t.ao_raw.id(), true, size);
    store_rgb(img, "shaded_uniform", gl::read_texture(t.shaded.id(), s.width, s.height, 4));
    if (reference_ao) {
        const std::vector<float> gl_rows = flipped_rows(*reference_ao, s.width, s.height);
        glTextureSubImage2D(t.ao_input.id(), 0, 0, 0, s.width, s.height, GL_RED, GL_FLOAT,
                            gl_rows.data());
        shade_pass(t, t.ao_input.id(), false, size);
        store_rgb(img, "shaded_reference", gl::read_texture(t.shaded.id(), s.width, s.height, 4));
    }
}

// The camera's uniforms of the G-buffer and shading programs; returns the
// view rotation.
glm::mat3 Renderer::Impl::prepare_view(const Camera& cam, const View& view,
                                       const RenderSettings& s) {
    gpu.set_eye(cam.eye());
    const glm::mat3 view_rotation(glm::mat3(cam.view_rotation()));
    set(gbuffer_program.id(), "u_view_rotation", view_rotation);
    set(gbuffer_program.id(), "u_projection", glm::mat4(cam.projection_reversed_z()));
    prepare_shading(view, s, view_rotation);
    return view_rotation;
}

// The G-buffer of `view`, drawn unless the cached targets already show it.
void Renderer::Impl::ensure_gbuffer(const Camera& cam, const View& view, const Targets& t) {
    if (!gbuffer_view || !same_view(*gbuffer_view, view)) {
        gbuffer_pass(cam, t);
        gbuffer_view = view;
        layers_drawn.clear();
    }
    if (!layers.empty() && (layers_drawn != layers || layers_radius_drawn != layer_radius)) {
        layers_pass(t, glm::ivec2(cam.width(), cam.height()));
        layers_drawn = layers;
        layers_radius_drawn = layer_radius;
    }
}

void Renderer::Impl::draw_ao_only(const Camera& cam, const View& view, const Targets& t,
                                  GLuint ssao, const RenderSettings& s, RenderOutput& out) {
    const glm::ivec2 size(s.width, s.height);
    ensure_gbuffer(cam, view, t);
    ssao_pass(t, ssao, s.ssao_shading_normal, size);
    ImageChannels& img = out.image;
    read_depth_and_mask(t, s.width, s.height, img);
    img.channels["AO"] = gl::read_texture(t.ao_raw.id(), s.width, s.height, 1);
    if (s.blur) {
        blur_pass(t, size, s.blur_settings);
        img.channels["AO_blurred"] = gl::read_texture(t.ao_blurred.id(), s.width, s.height, 1);
    }
    gl::check("AO-only frame");
}

RenderOutput Renderer::Impl::render(const View& view, const RenderSettings& s,
                                    const std::vector<float>* reference_ao) {
    const SsaoMethod& method =
        s.method_definition ? *s.method_definition : find_ssao_method(s.method);
    RenderOutput out;
    out.params = resolve_params(method, s.samples, s.params);
    out.layout = method.layout(s.samples, out.params);
    layers = method.layers;
    layer_radius = scene.ao_radius_world * s.radius_scale;
    const Camera cam(view, s.width, s.height);
    profile::Sequence stage("render: targets and SSAO program");
    const Targets& t = targets(s.width, s.height);
    const glm::mat3 view_rotation = prepare_view(cam, view, s);
    const GLuint ssao = prepare_ssao(method, view, s, out);
    if (s.ao_only) {
        stage.next("render: AO only");
        draw_ao_only(cam, view, t, ssao, s, out);
        return out;
    }
    stage.next("render: frames (warm-up and timed)");
    time_frames(cam, t, ssao, s, out);
    gbuffer_view = view;
    layers_drawn = layers;
    layers_radius_drawn = layer_radius;
    stage.next("render: read-back and extra shading");
    read_back(t, s, view_rotation, reference_ao, out.image);
    return out;
}

ImageChannels Renderer::Impl::shade_view(const View& view, const RenderSettings& s,
                                         const std::vector<float>& reference_ao) {
    const Camera cam(view, s.width, s.height);
    const Targets& t = targets(s.width, s.height);
    prepare_view(cam, view, s);
    ensure_gbuffer(cam, view, t);
    ImageChannels img;
    read_depth_and_mask(t, s.width, s.height, img);
    img.channels.erase("depth");
    shade_view_channels(t, s, &reference_ao, img);
    gl::check("view shading");
    return img;
}

Renderer::Renderer(const GLContext& context, const Scene& scene,
                   std::shared_ptr<SsaoPrograms> programs)
    : impl_(std::make_unique<Impl>(context, scene)) {
    impl_->ssao_programs = programs ? std::move(programs) : std::make_shared<SsaoPrograms>();
}
Renderer::~Renderer() = default;

RenderOutput Renderer::render(const View& view, const RenderSettings& settings,
                              const std::vector<float>* reference_ao) {
    return impl_->render(view, settings, reference_ao);
}

ImageChannels Renderer::shade_view(const View& view, const RenderSettings& settings,
                                   const std::vector<float>& reference_ao) {
    return impl_->shade_view(view, settings, reference_ao);
}

RenderOutput render_accumulated(Renderer& renderer, const View& view,
                                const RenderSettings& settings, int frames,
                                const std::vector<float>* reference_ao) {
    if (frames < 1) {
        throw InputError("--accumulate " + std::to_string(frames) + ": expected at least 1 frame");
    }
    if (frames == 1) {
        return renderer.render(view, settings, reference_ao);
    }
    RenderSettings s = settings;
    const auto k = static_cast<std::uint32_t>(frames);
    s.seed = settings.seed * k;
    RenderOutput out = renderer.render(view, s, reference_ao);
    std::map<std::string, std::vector<double>> sums;
    for (const auto& [name, values] : out.image.channels) {
        sums[name].assign(values.begin(), values.end());
    }
    s.warmup_frames = 0;
    s.timed_frames = 1;
    for (std::uint32_t i = 1; i < k; ++i) {
        s.seed = settings.seed * k + i;
        const RenderOutput frame = renderer.render(view, s, reference_ao);
        for (auto& [name, sum] : sums) {
            const std::vector<float>& values = frame.image.channel(name);
            for (std::size_t p = 0; p < sum.size(); ++p) {
                sum[p] += values[p];
            }
        }
    }
    for (auto& [name, values] : out.image.channels) {
        const std::vector<double>& sum = sums.at(name);
        for (std::size_t p = 0; p < values.size(); ++p) {
            values[p] = static_cast<float>(sum[p] / frames);
        }
    }
    out.accumulated_frames = frames;
    return out;
}

} // namespace ssao
