// Scene cards: the JSON files that describe a scene to measure (see
// scenes/README.md for the format). A card names its geometry (a model file
// relative to the card, or with "scenes:" relative to the scene root, or a
// built-in generator) and gives the AO radius,
// resolution, views and light. Unknown fields and wrong types are errors
// naming the field.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "scenes/scene.h"

namespace ssao {

// A square ground quad the card adds under a model that has none (y is up):
// at height y, centred under the model's bounds, facing +y.
struct GroundPlane {
    double y = 0;
    std::optional<double> half_size; // default: 5 x the model's larger horizontal half-extent
    glm::vec3 color{0.8f};
};

struct SceneCard {
    std::string name;
    std::string source;                         // the card's path, or "built-in"
    std::optional<std::filesystem::path> model; // resolved against the card's folder
    // For a model given as "scenes:PATH": PATH, and the scene root the model
    // was resolved against ("" and empty for a path relative to the card).
    std::string scene_path;
    std::filesystem::path scene_root;
    std::optional<std::string> builtin;
    std::string description;
    std::string paper_scene; // the paper's name for this scene, when it has one
    double ao_radius_world = 1.0;
    glm::ivec2 resolution{512, 512};
    std::vector<View> views;
    DirectionalLight light;
    double scale = 1.0;
    glm::dvec3 translate{0.0};
    std::optional<GroundPlane> ground; // in the transformed units
    nlohmann::json json;               // the card as read, recorded in outputs
};

// A card's model "scenes:sibenik/sibenik.obj" names sibenik/sibenik.obj in
// the scene root: a folder of scene folders, given by --scene-root, else
// $SSAOBENCH_SCENES (when set and not empty), else the project's
// ../shared/scenes (scenes/manifest.json lists what it holds).
inline constexpr std::string_view kSceneRootPrefix = "scenes:";
std::filesystem::path default_scene_root();

// `source` names the card in messages; `base_dir` resolves a plain `model`
// and `scene_root` a "scenes:" one (an empty root makes such a card an
// InputError naming the field).
SceneCard parse_scene_card(const nlohmann::json& json, const std::string& source,
                           const std::filesystem::path& base_dir,
                           const std::filesystem::path& scene_root = default_scene_root());
SceneCard read_scene_card(const std::filesystem::path& path,
                          const std::filesystem::path& scene_root = default_scene_root());

} // namespace ssao
