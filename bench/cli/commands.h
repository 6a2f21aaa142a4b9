// The ssaobench subcommands. Each registers its options on a CLI11 app and
// returns a function that runs it; errors are thrown (see main.cpp for the
// exit codes).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace ssao {

// The help of --scene-root, which every command with --cards takes.
inline constexpr const char* kSceneRootHelp =
    "Scene root: the folder a card's \"scenes:PATH\" model is found in (default: "
    "$SSAOBENCH_SCENES, else the project's ../shared/scenes)";

struct Subcommand {
    CLI::App* app;
    std::function<void()> run;
};

Subcommand add_scenes_command(CLI::App& app);
Subcommand add_reference_command(CLI::App& app);
Subcommand add_oracle_command(CLI::App& app);
Subcommand add_compare_command(CLI::App& app);
Subcommand add_sweep_command(CLI::App& app);
Subcommand add_score_command(CLI::App& app);
Subcommand add_analyze_command(CLI::App& app);
Subcommand add_check_command(CLI::App& app);
Subcommand add_reproduce_command(CLI::App& app);
Subcommand add_render_command(CLI::App& app);
Subcommand add_methods_command(CLI::App& app);
Subcommand add_tune_command(CLI::App& app);
Subcommand add_merge_command(CLI::App& app);
Subcommand add_evaluate_command(CLI::App& app);

} // namespace ssao
