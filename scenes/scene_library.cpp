#include "scene_library.h"

#include <algorithm>
#include <cstdlib>

#include "builtin/builtin_scenes.h"
#include "error.h"
#include "loaders/model_loader.h"

#ifndef SSAOBENCH_SOURCE_DIR
#define SSAOBENCH_SOURCE_DIR "."
#endif

namespace ssao {

std::filesystem::path default_cards_dir() {
    if (const char* env = std::getenv("SSAOBENCH_CARDS")) {
        return env;
    }
    return std::filesystem::path(SSAOBENCH_SOURCE_DIR) / "scenes" / "cards";
}

std::vector<std::filesystem::path> list_cards(const std::filesystem::path& cards_dir) {
    std::vector<std::filesystem::path> cards;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(cards_dir, ec)) {
        if (entry.is_regular_file() && entry.path().extension() == ".json") {
            cards.push_back(entry.path());
        }
    }
    std::sort(cards.begin(), cards.end());
    return cards;
}

SceneCard resolve_scene_card(const std::string& name_or_path,
                             const std::filesystem::path& cards_dir) {
    if (const BuiltinScene* b = find_builtin_scene(name_or_path)) {
        return parse_scene_card(nlohmann::json::parse(b->card_json), "built-in:" + b->name, {});
    }
    const std::filesystem::path as_path(name_or_path);
    if (as_path.extension() == ".json" || std::filesystem::exists(as_path)) {
        return read_scene_card(as_path);
    }
    const std::filesystem::path in_cards = cards_dir / (name_or_path + ".json");
    if (std::filesystem::exists(in_cards)) {
        return read_scene_card(in_cards);
    }
    std::string known;
    for (const BuiltinScene& b : builtin_scenes()) {
        known.append(" ").append(b.name);
    }
    for (const auto& c : list_cards(cards_dir)) {
        known.append(" ").append(c.stem().string());
    }
    throw InputError("unknown scene '" + name_or_path +
                     "': expected a card file (.json) or one of:" + known);
}

const View& select_view(const Scene& scene, const std::string& which) {
    for (const View& v : scene.views) {
        if (v.name == which) {
            return v;
        }
    }
    try {
        std::size_t used = 0;
        const long index = std::stol(which, &used);
        if (used == which.size() && index >= 0 &&
            static_cast<std::size_t>(index) < scene.views.size()) {
            return scene.views[static_cast<std::size_t>(index)];
        }
    } catch (const std::exception&) {
    }
    throw InputError("--view " + which + ": scene '" + scene.name + "' has " +
                     std::to_string(scene.views.size()) + " view(s), indices 0.." +
                     std::to_string(scene.views.size() - 1));
}

Scene load_scene(const SceneCard& card) {
    Scene scene;
    if (card.builtin) {
        const BuiltinScene* b = find_builtin_scene(*card.builtin);
        if (!b) {
            throw InputError(card.source + ": field 'builtin': no built-in scene named '" +
                             *card.builtin + "'");
        }
        b->generate(scene);
        finalize_geometry(scene, card.source);
    } else {
        scene = load_model(*card.model);
    }
    if (card.scale != 1.0 || card.translate != glm::dvec3(0.0)) {
        transform_geometry(scene, card.scale, card.translate);
    }
    scene.name = card.name;
    scene.views = card.views;
    scene.ao_radius_world = card.ao_radius_world;
    scene.resolution = card.resolution;
    scene.light = card.light;
    return scene;
}

} // namespace ssao
