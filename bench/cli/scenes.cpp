// `ssaobench scenes`: lists the built-in scenes and the project's cards (or
// the cards named) with their group, triangle counts, views and AO radius.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "bench/cli/commands.h"
#include "common/error.h"
#include "scenes/builtin/builtin_scenes.h"
#include "scenes/scene_library.h"

namespace ssao {

namespace {

void print_row(const std::string& name, const std::string& kind, const std::string& triangles,
               const std::string& views, const std::string& radius, const std::string& note) {
    std::cout << std::left << std::setw(26) << name << " " << std::setw(12) << kind << std::right
              << std::setw(10) << triangles << std::setw(7) << views << std::setw(10) << radius
              << "  " << note << "\n";
}

void print_scene(const SceneCard& card, const std::string& kind) {
    std::ostringstream radius;
    radius << card.ao_radius_world;
    try {
        const Scene scene = load_scene(card);
        const std::string dropped = scene.stats.dropped_degenerate == 0
                                        ? ""
                                        : " (" + std::to_string(scene.stats.dropped_degenerate) +
                                              " degenerate triangles dropped on load)";
        print_row(card.name, kind, std::to_string(scene.triangles.size()),
                  std::to_string(card.views.size()), radius.str(), card.description + dropped);
    } catch (const InputError& e) {
        print_row(card.name, kind, "-", std::to_string(card.views.size()), radius.str(),
                  std::string("unavailable: ") + e.what());
    }
}

void print_card_file(const std::filesystem::path& path, const std::string& scene_root) {
    try {
        print_scene(read_scene_card(path, scene_root), "card");
    } catch (const InputError& e) {
        print_row(path.stem().string(), "card", "-", "-", "-", std::string("invalid: ") + e.what());
    }
}

// --cards must name a folder that exists: a file or a typo is bad input, not
// an empty list.
void check_cards_dir(const std::string& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        throw InputError("--cards " + dir + ": expected a folder of scene cards (*.json), " +
                         (std::filesystem::exists(dir, ec) ? "got a file" : "no such folder") +
                         " (to list one card, give its path: ssaobench scenes CARD.json)");
    }
}

} // namespace

Subcommand add_scenes_command(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("scenes", "List built-in scenes and scene cards with "
                                                 "their triangle counts");
    auto cards_dir = std::make_shared<std::string>(default_cards_dir().string());
    auto scene_root = std::make_shared<std::string>(default_scene_root().string());
    auto names_only = std::make_shared<bool>(false);
    auto card_files = std::make_shared<std::vector<std::string>>();
    sub->add_option("CARDS", *card_files,
                    "Card files (*.json) to list instead of the built-ins and the cards folder");
    sub->add_option("--cards", *cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_option("--scene-root", *scene_root, kSceneRootHelp)->capture_default_str();
    sub->add_flag("--builtin-names", *names_only,
                  "Print only the names of the built-in scenes of the default workload (not the "
                  "tests' orientation suite), one per line (for scripts)");
    return {sub, [cards_dir, scene_root, names_only, card_files] {
                if (*names_only) {
                    for (const BuiltinScene* b : workload_builtin_scenes()) {
                        std::cout << b->name << "\n";
                    }
                    return;
                }
                if (!card_files->empty()) {
                    print_row("name", "kind", "triangles", "views", "radius", "description");
                    for (const std::string& f : *card_files) {
                        // read_scene_card names the file when it is absent or malformed.
                        print_scene(read_scene_card(f, *scene_root), "card");
                    }
                    return;
                }
                check_cards_dir(*cards_dir);
                print_row("name", "kind", "triangles", "views", "radius", "description");
                for (const BuiltinScene& b : builtin_scenes()) {
                    print_scene(resolve_scene_card(b.name, *cards_dir, *scene_root), b.group);
                }
                for (const auto& path : list_cards(*cards_dir)) {
                    print_card_file(path, *scene_root);
                }
            }};
}

} // namespace ssao
