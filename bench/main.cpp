// ssaobench: measures how well screen-space ambient occlusion methods
// approximate path-traced ambient occlusion, and at what cost.
//
// Exit codes: 0 success, 2 bad input (a file, field or value; the message
// names it), 1 any other failure.
#include <iostream>

#include "commands.h"
#include "error.h"

int main(int argc, char** argv) {
    CLI::App app{"ssaobench: screen-space ambient occlusion against path-traced references.\n"
                 "Exit codes: 0 success, 2 bad input, 1 any other failure."};
    app.require_subcommand(1);
    std::vector<ssao::Subcommand> commands = {ssao::add_scenes_command(app)};
#ifndef SSAOBENCH_RENDERER_ONLY
    commands.push_back(ssao::add_reference_command(app));
    commands.push_back(ssao::add_oracle_command(app));
#endif
    commands.push_back(ssao::add_render_command(app));
    commands.push_back(ssao::add_methods_command(app));
    commands.push_back(ssao::add_sweep_command(app));
#ifndef SSAOBENCH_RENDERER_ONLY
    commands.push_back(ssao::add_score_command(app));
    commands.push_back(ssao::add_compare_command(app));
    commands.push_back(ssao::add_check_command(app));
    commands.push_back(ssao::add_analyze_command(app));
    commands.push_back(ssao::add_reproduce_command(app));
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    }
    try {
        for (const ssao::Subcommand& command : commands) {
            if (command.app->parsed()) {
                command.run();
            }
        }
    } catch (const ssao::InputError& e) {
        std::cerr << "ssaobench: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "ssaobench: failure: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
