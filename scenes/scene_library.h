// Turns what the user names with --scene into a Scene: a built-in name, a
// path to a card, or the name of a card in the project's cards folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenes/scene_card.h"

namespace ssao {

// The project's cards folder (scenes/cards), or $SSAOBENCH_CARDS when set.
// (The scene root of "scenes:" models is default_scene_root(), scene_card.h.)
std::filesystem::path default_cards_dir();

// Cards found in `cards_dir`, sorted by file name.
std::vector<std::filesystem::path> list_cards(const std::filesystem::path& cards_dir);

// Throws InputError listing the known names when nothing matches.
SceneCard resolve_scene_card(const std::string& name_or_path,
                             const std::filesystem::path& cards_dir,
                             const std::filesystem::path& scene_root = default_scene_root());

// How to get the model of a "scenes:" card when it is absent, from the
// project's scenes/manifest.json: `scripts/scenes.py fetch FOLDER`, or for a
// converted scene its source and that no download reproduces it. "" for a
// card whose model is a path relative to the card, or a built-in.
std::string absent_model_advice(const SceneCard& card);

// A view by name or index; InputError naming the valid range otherwise.
const View& select_view(const Scene& scene, const std::string& which);

// Builds or loads the geometry and applies the card. An absent "scenes:"
// model is an InputError naming the scene root and absent_model_advice.
Scene load_scene(const SceneCard& card);

} // namespace ssao
