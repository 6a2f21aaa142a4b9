// Runs the built ssaobench (SSAOBENCH_BINARY) with arguments, or any command
// line, and returns its exit code and its stdout and stderr together, for
// the command-line tests.
#pragma once

#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace ssao::test {

struct CommandResult {
    int exit_code;
    std::string output;
};

// Runs a shell command line.
inline CommandResult run_command(const std::string& command) {
    const std::string cmd = command + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    CommandResult r{-1, ""};
    std::array<char, 512> buf{};
    while (pipe && std::fgets(buf.data(), buf.size(), pipe)) {
        r.output += buf.data();
    }
    const int status = pipe ? pclose(pipe) : -1;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline CommandResult ssaobench(const std::string& args) {
    return run_command(std::string(SSAOBENCH_BINARY) + " " + args);
}

} // namespace ssao::test
