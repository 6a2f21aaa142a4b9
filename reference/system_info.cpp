#include "reference/system_info.h"

#include <fstream>

#include "version.h" // generated at build time

namespace ssao {

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(colon + 2);
        }
    }
    return "unknown";
}

std::string cpu_instruction_set() {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) {
        return "AVX-512";
    }
    if (__builtin_cpu_supports("avx2")) {
        return "AVX2";
    }
    if (__builtin_cpu_supports("avx")) {
        return "AVX";
    }
    if (__builtin_cpu_supports("sse4.2")) {
        return "SSE4.2";
    }
    return "SSE2";
}

std::string code_version() {
    return SSAOBENCH_GIT_DESCRIBE;
}

} // namespace ssao
