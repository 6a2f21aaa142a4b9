// `ssaobench scenes`: lists the built-in scenes and the project's cards with
// their triangle counts, views and AO radius.
#include <iomanip>
#include <iostream>
#include <memory>

#include "builtin/builtin_scenes.h"
#include "commands.h"
#include "error.h"
#include "scene_library.h"

namespace ssao {

namespace {

void print_row(const std::string& name, const std::string& kind, const std::string& triangles,
               const std::string& views, const std::string& radius, const std::string& note) {
    std::cout << std::left << std::setw(26) << name << " " << std::setw(10) << kind << std::right
              << std::setw(10) << triangles << std::setw(7) << views << std::setw(10) << radius
              << "  " << note << "\n";
}

void print_scene(const SceneCard& card, const std::string& kind) {
    std::ostringstream radius;
    radius << card.ao_radius_world;
    try {
        const Scene scene = load_scene(card);
        print_row(card.name, kind, std::to_string(scene.triangles.size()),
                  std::to_string(card.views.size()), radius.str(), card.description);
    } catch (const InputError& e) {
        print_row(card.name, kind, "-", std::to_string(card.views.size()), radius.str(),
                  std::string("unavailable: ") + e.what());
    }
}

} // namespace

Subcommand add_scenes_command(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("scenes", "List built-in scenes and scene cards with "
                                                 "their triangle counts");
    auto cards_dir = std::make_shared<std::string>(default_cards_dir().string());
    auto names_only = std::make_shared<bool>(false);
    sub->add_option("--cards", *cards_dir, "Folder of scene cards")->capture_default_str();
    sub->add_flag("--builtin-names", *names_only,
                  "Print only the built-in scenes' names, one per line (for scripts)");
    return {sub, [cards_dir, names_only] {
                if (*names_only) {
                    for (const BuiltinScene& b : builtin_scenes()) {
                        std::cout << b.name << "\n";
                    }
                    return;
                }
                print_row("name", "kind", "triangles", "views", "radius", "description");
                for (const BuiltinScene& b : builtin_scenes()) {
                    print_scene(resolve_scene_card(b.name, *cards_dir), "built-in");
                }
                for (const auto& path : list_cards(*cards_dir)) {
                    try {
                        print_scene(read_scene_card(path), "card");
                    } catch (const InputError& e) {
                        print_row(path.stem().string(), "card", "-", "-", "-",
                                  std::string("invalid: ") + e.what());
                    }
                }
            }};
}

} // namespace ssao
