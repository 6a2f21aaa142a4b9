// Model loaders: glTF 2.0 (.gltf, .glb) and Wavefront OBJ + MTL. Each returns
// a Scene holding geometry and materials only (no views), already passed
// through finalize_geometry(); errors are InputErrors that name the file.
#pragma once

#include <filesystem>

#include "scenes/scene.h"

namespace ssao {

Scene load_model(const std::filesystem::path& path); // dispatches on the extension
Scene load_gltf(const std::filesystem::path& path);
Scene load_obj(const std::filesystem::path& path);

} // namespace ssao
