// What a render writes (shared by `render` and `sweep`): DIR/render.exr with
// every channel and the settings as an attribute, PNG pictures (Reinhard for
// the shaded images) and DIR/render.json, each through a temporary name.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "gl/gl_context.h"
#include "renderer.h"

namespace ssao {

// Settings, method, pass times (median, min, max), timing mode and GL
// renderer of one render, as recorded beside it.
nlohmann::json describe_render(const RenderSettings& s, const RenderOutput& r, const GLContext& ctx,
                               const SsaoMethod& m, const Scene& scene, const View& view,
                               const std::string& reference);

void write_render_outputs(const std::filesystem::path& dir, const RenderOutput& r,
                          const nlohmann::json& info);

} // namespace ssao
