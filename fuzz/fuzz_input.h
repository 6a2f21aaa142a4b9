// What every harness shares: the fuzz input written as the file a user would
// name (the readers take paths, as the CLI does), and the two outcomes a
// reader may have on any input: a result that passes the harness's checks, or
// an InputError (the clear message and exit 2 of the CLI). Anything else (a
// std::exception the CLI reports as "failure" with exit 1, a failed check, a
// sanitizer report, a timeout or a leak) stops the fuzzer with the input.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.h"

namespace ssao::fuzz {

// Writes the input to NAME in a folder of this process's own (one per pid, so
// that parallel fuzzers do not share files); returns its path.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size,
                                         const std::string& name) {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("ssaobench-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    const std::filesystem::path path = dir / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) {
        std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
        std::abort();
    }
    return path;
}

[[noreturn]] inline void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz harness: %s\n", what.c_str());
    std::abort();
}

inline void require(bool ok, const std::string& what) {
    if (!ok) {
        fail(what);
    }
}

inline bool finite(double x) {
    return std::isfinite(x);
}

// Runs `read` and accepts its result or an InputError; any other exception
// is reported as what the CLI would call a "failure".
template <class Read> void expect_result_or_input_error(Read&& read) {
    try {
        read();
    } catch (const InputError&) {
    } catch (const std::exception& e) {
        fail(std::string("not an InputError (the CLI would exit 1, 'failure'): ") + e.what());
    }
}

} // namespace ssao::fuzz
