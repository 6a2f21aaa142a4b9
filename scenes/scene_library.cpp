#include "scenes/scene_library.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "common/error.h"
#include "scenes/builtin/builtin_scenes.h"
#include "scenes/loaders/model_loader.h"

#ifndef SSAOBENCH_SOURCE_DIR
#define SSAOBENCH_SOURCE_DIR "."
#endif

namespace ssao {

namespace {

// Positions are double in world space and float about a local origin (the
// reference's scene centre, the rasterizer's eye): each must resolve a
// small fraction of the AO radius, or the AO of a surface is noise of
// rounding (far beyond that, Embree rejects the rays outright).
constexpr double kWorldResolution = 1e-4; // of the AO radius, in double
constexpr double kLocalResolution = 0.1;  // of the AO radius, in float

std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", x);
    return text;
}

void check_precision(const Scene& scene, const std::string& source) {
    if (scene.triangles.empty()) {
        return;
    }
    const Bounds b = scene.bounds();
    const double r = scene.ao_radius_world;
    double world = std::max(glm::length(b.min), glm::length(b.max));
    std::string where = "the geometry";
    for (const View& v : scene.views) {
        if (glm::length(v.eye) > world) {
            world = glm::length(v.eye);
            where = "view '" + v.name + "''s eye";
        }
    }
    const double world_spacing = world * std::ldexp(1.0, -52);
    if (!(world_spacing <= kWorldResolution * r)) {
        throw InputError(source + ": coordinates reach " + number(world) + " (" + where +
                         "), where double spacing (" + number(world_spacing) + ") exceeds " +
                         number(kWorldResolution) + " of ao_radius " + number(r) + "; " +
                         (where == "the geometry"
                              ? "translate the scene nearer the origin (field transform.translate)"
                              : "move the eye nearer the geometry"));
    }
    const double half_diagonal = 0.5 * glm::length(b.max - b.min);
    for (const View& v : scene.views) {
        const double local = std::max(half_diagonal, glm::length(v.eye - b.center()));
        const double spacing = local * std::ldexp(1.0, -23);
        if (!(spacing <= kLocalResolution * r)) {
            throw InputError(source + ": view '" + v.name + "': the eye and geometry lie " +
                             number(local) + " from the scene's centre, where float spacing (" +
                             number(spacing) + ") exceeds " + number(kLocalResolution) +
                             " of ao_radius " + number(r) +
                             "; move the eye nearer the geometry or raise ao_radius");
        }
    }
}

} // namespace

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
                             const std::filesystem::path& cards_dir,
                             const std::filesystem::path& scene_root) {
    if (const BuiltinScene* b = find_builtin_scene(name_or_path)) {
        return parse_scene_card(nlohmann::json::parse(b->card_json), "built-in:" + b->name, {},
                                scene_root);
    }
    const std::filesystem::path as_path(name_or_path);
    if (as_path.extension() == ".json" || std::filesystem::exists(as_path)) {
        return read_scene_card(as_path, scene_root);
    }
    const std::filesystem::path in_cards = cards_dir / (name_or_path + ".json");
    if (std::filesystem::exists(in_cards)) {
        return read_scene_card(in_cards, scene_root);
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

std::string absent_model_advice(const SceneCard& card) {
    if (card.scene_path.empty()) {
        return "";
    }
    const std::string folder = std::filesystem::path(card.scene_path).begin()->string();
    const std::filesystem::path manifest =
        std::filesystem::path(SSAOBENCH_SOURCE_DIR) / "scenes" / "manifest.json";
    const std::string fallback = "see scripts/scenes.py and " + manifest.string();
    std::ifstream in(manifest);
    if (!in) {
        return fallback;
    }
    const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
    if (m.is_discarded() || !m.is_object() || !m.contains("scenes") || !m["scenes"].is_array()) {
        return fallback;
    }
    // scripts/scenes.py finds the same default root; another one it is told.
    const std::string root =
        card.scene_root == default_scene_root() ? "" : "--root '" + card.scene_root.string() + "' ";
    const auto text = [](const nlohmann::json& s, const char* key, const std::string& otherwise) {
        return s.contains(key) && s[key].is_string() ? s[key].get<std::string>() : otherwise;
    };
    for (const nlohmann::json& s : m["scenes"]) {
        if (!s.is_object() || text(s, "folder", "") != folder) {
            continue;
        }
        const std::string changes = text(s, "changes", "");
        const std::string source = text(s, "source", "its source");
        if (changes == "none") {
            return "get it with `scripts/scenes.py fetch " + root + folder + "` (from " + source +
                   ")";
        }
        return "no download reproduces its files (" +
               std::string(changes == "renames" ? "renamed files of " : "a conversion of ") +
               source + "): copy the folder " + folder +
               "/ from a scene root that has it and verify it with `scripts/scenes.py check " +
               root + folder + "` (" + manifest.string() + ")";
    }
    return "the manifest has no scene folder '" + folder + "'; " + fallback;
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
        std::error_code ec;
        if (!card.scene_path.empty() && !std::filesystem::exists(*card.model, ec)) {
            throw InputError(
                card.source + ": field 'model': " + card.model->string() +
                " is absent from the scene root " + card.scene_root.string() +
                " (--scene-root DIR, else $SSAOBENCH_SCENES, else ../shared/scenes); " +
                absent_model_advice(card));
        }
        scene = load_model(*card.model);
    }
    if (card.scale != 1.0 || card.translate != glm::dvec3(0.0)) {
        transform_geometry(scene, card.scale, card.translate);
    }
    if (card.ground) {
        const Bounds b = scene.bounds();
        const double half = card.ground->half_size.value_or(
            5.0 * 0.5 * std::max(b.max.x - b.min.x, b.max.z - b.min.z));
        add_ground_plane(scene, card.ground->y, half, {b.center().x, b.center().z},
                         card.ground->color);
    }
    scene.name = card.name;
    scene.views = card.views;
    scene.ao_radius_world = card.ao_radius_world;
    scene.resolution = card.resolution;
    scene.light = card.light;
    check_precision(scene, card.source);
    return scene;
}

} // namespace ssao
