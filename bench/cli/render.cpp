// `ssaobench render` draws one view of a scene with one SSAO method at N
// samples (depth fetches per pixel), headless, and writes DIR/render.exr,
// PNGs and DIR/render.json; `ssaobench methods` lists the registry.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "bench/cli/commands.h"
#include "bench/cli/method_options.h"
#include "bench/sweep/row_outputs.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "renderers/gl/gl_context.h"
#include "renderers/renderer.h"
#include "renderers/ssao/registry.h"
#include "scenes/scene_library.h"

namespace ssao {

namespace {

struct RenderOptions {
    MethodSources method_sources;
    std::string scene;
    std::string view = "0";
    std::string method;
    int samples = 0;
    std::string blur = "on";
    std::string gl = "auto";
    std::optional<int> width;
    std::optional<int> height;
    std::uint32_t seed = 0;
    std::vector<std::string> params;
    std::string ssao_normal = "geometric";
    std::string reference;
    int frames = 5;
    int warmup_frames = RenderSettings{}.warmup_frames;
    std::string out;
    std::string cards_dir = default_cards_dir().string();
    std::string scene_root = default_scene_root().string();
};

std::map<std::string, std::string> parse_params(const std::vector<std::string>& items) {
    std::map<std::string, std::string> out;
    for (const std::string& item : items) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0) {
            throw InputError("--param " + item + ": expected KEY=VALUE");
        }
        out[item.substr(0, eq)] = item.substr(eq + 1);
    }
    return out;
}

void run_render(const RenderOptions& o) {
    if (o.blur != "on" && o.blur != "off") {
        throw InputError("--blur " + o.blur + ": expected on or off");
    }
    if (o.ssao_normal != "geometric" && o.ssao_normal != "shading") {
        throw InputError("--ssao-normal " + o.ssao_normal + ": expected geometric or shading");
    }
    if (o.frames < 1) {
        throw InputError("--frames " + std::to_string(o.frames) + ": at least 1");
    }
    if (o.warmup_frames < 0) {
        throw InputError("--warmup-frames " + std::to_string(o.warmup_frames) + ": 0 or more");
    }
    const GLBackend backend = parse_gl_backend(o.gl);
    load_method_sources(o.method_sources);
    const SsaoMethod& method = find_ssao_method(o.method);
    RenderSettings s;
    s.method = method.name;
    s.samples = o.samples;
    s.params = parse_params(o.params);
    resolve_params(method, s.samples, s.params); // bad N or parameters: before any work
    s.blur = o.blur == "on";
    s.ssao_shading_normal = o.ssao_normal == "shading";
    s.seed = o.seed;
    s.timed_frames = o.frames;
    s.warmup_frames = o.warmup_frames;
    const SceneCard card = resolve_scene_card(o.scene, o.cards_dir, o.scene_root);
    s.width = o.width.value_or(card.resolution.x);
    s.height = o.height.value_or(card.resolution.y);
    for (const auto& [flag, value] : {std::pair{"--width", s.width}, {"--height", s.height}}) {
        if (value < 1 || value > 16384) {
            throw InputError(std::string(flag) + " " + std::to_string(value) +
                             ": expected 1 to 16384 pixels (default: the card's)");
        }
    }
    std::optional<ImageChannels> reference;
    if (!o.reference.empty()) {
        reference = read_exr(o.reference);
        if (reference->width != s.width || reference->height != s.height) {
            throw InputError(o.reference + ": reference is " + std::to_string(reference->width) +
                             "x" + std::to_string(reference->height) + ", the render " +
                             std::to_string(s.width) + "x" + std::to_string(s.height));
        }
        reference->channel("AO");
    }
    const Scene scene = load_scene(card);
    if (const std::string note = dropped_geometry_note(scene.name, scene.stats); !note.empty()) {
        std::cerr << note << "\n";
    }
    const View& view = select_view(scene, o.view);
    const auto context = GLContext::create(backend);
    Renderer renderer(*context, scene);
    const RenderOutput r =
        renderer.render(view, s, reference ? &reference->channel("AO") : nullptr);
    const nlohmann::json info = describe_render(s, r, *context, method, scene, view, o.reference);
    write_render_outputs(o.out, r, info);
    std::printf("render %s view %s, %s at %d samples (%d fetches), %dx%d on %s: frame %.2f ms "
                "median (%.1f FPS), ssao %.2f ms; timing: %s\nwrote %s\n",
                scene.name.c_str(), view.name.c_str(), method.name.c_str(), s.samples,
                r.layout.fetches, s.width, s.height, context->renderer().c_str(), r.frame.median_ms,
                r.frame.median_ms > 0 ? 1000.0 / r.frame.median_ms : 0.0,
                r.passes.at("ssao").median_ms, r.timing_mode.c_str(), o.out.c_str());
}

} // namespace

Subcommand add_render_command(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand("render", "Render one view with one SSAO method, headless "
                                                 "(EGL or OSMesa), and time its passes");
    sub->add_option("--scene", o->scene, "Built-in scene name, card name or card path")->required();
    sub->add_option("--view", o->view, "View index or name")->capture_default_str();
    sub->add_option("--method", o->method, "SSAO method (see `ssaobench methods`)")->required();
    add_method_source_options(sub, o->method_sources);
    sub->add_option("--samples", o->samples, "N: depth-buffer fetches per pixel")->required();
    sub->add_option("--blur", o->blur, "Bilateral blur: on or off")->capture_default_str();
    sub->add_option("--gl", o->gl, "GL platform: auto, egl or osmesa")->capture_default_str();
    sub->add_option("--width", o->width, "Image width (default: the card's)");
    sub->add_option("--height", o->height, "Image height (default: the card's)");
    sub->add_option("--seed", o->seed, "Seed of the per-pixel and per-sample random values")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    sub->add_option("--param", o->params, "Method parameter KEY=VALUE (repeatable)");
    sub->add_option("--ssao-normal", o->ssao_normal,
                    "Normal the SSAO pass reads: geometric or shading")
        ->capture_default_str();
    sub->add_option("--reference", o->reference, "A reference EXR whose AO is shaded too");
    sub->add_option("--frames", o->frames, "Timed frames, after the warm-up ones")
        ->capture_default_str();
    sub->add_option("--warmup-frames", o->warmup_frames, "Untimed frames before the timed ones")
        ->capture_default_str();
    sub->add_option("--cards", o->cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_option("--scene-root", o->scene_root, kSceneRootHelp)->capture_default_str();
    sub->add_option("--out", o->out, "Output folder")->required();
    return {sub, [o] { run_render(*o); }};
}

} // namespace ssao
