// Scene cards: the JSON files that describe a scene to measure (see
// scenes/README.md for the format). A card names its geometry (a model file
// relative to the card, or a built-in generator) and gives the AO radius,
// resolution, views and light. Unknown fields and wrong types are errors
// naming the field.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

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

// `source` names the card in messages; `base_dir` resolves `model`.
SceneCard parse_scene_card(const nlohmann::json& json, const std::string& source,
                           const std::filesystem::path& base_dir);
SceneCard read_scene_card(const std::filesystem::path& path);

} // namespace ssao
