#include "common/stage_profile.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace ssao::profile {

namespace {

struct Stage {
    std::string name;
    long calls = 0;
    double seconds = 0;
};

std::atomic<bool> g_enabled{false};
std::mutex g_mutex;
std::vector<Stage> g_stages; // in order of first use; few, so a linear search

} // namespace

void enable(bool on) {
    g_enabled = on;
}

bool enabled() {
    return g_enabled.load(std::memory_order_relaxed);
}

void add(const char* stage, double seconds) {
    const std::lock_guard<std::mutex> lock(g_mutex);
    for (Stage& s : g_stages) {
        if (s.name == stage) {
            ++s.calls;
            s.seconds += seconds;
            return;
        }
    }
    g_stages.push_back({stage, 1, seconds});
}

void print(std::ostream& out, double wall_s) {
    const std::lock_guard<std::mutex> lock(g_mutex);
    char line[160];
    std::snprintf(line, sizeof line, "%-42s %8s %10s %11s %7s\n", "stage", "calls", "total_s",
                  "per_call_ms", "share");
    out << line;
    for (const Stage& s : g_stages) {
        std::snprintf(line, sizeof line, "%-42s %8ld %10.3f %11.3f %6.1f%%\n", s.name.c_str(),
                      s.calls, s.seconds, 1e3 * s.seconds / static_cast<double>(s.calls),
                      wall_s > 0 ? 100.0 * s.seconds / wall_s : 0.0);
        out << line;
    }
    std::snprintf(line, sizeof line, "%-42s %8s %10.3f\n", "whole run (wall clock)", "", wall_s);
    out << line;
}

} // namespace ssao::profile
