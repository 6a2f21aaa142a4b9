// metrics_speed: times each metric of issue 4 on a 512x512 pair, as
// `ssaobench compare` computes them: an AO pair (grey, with a coverage mask
// and standard errors: RMSE with the noise correction, SSIM, LDR-FLIP,
// VDP-style) and a shaded HDR pair (RMSE, SSIM, HDR-FLIP, VDP-style).
// Prints the best and median of --repeats runs of each. FLIP and VDP-style
// are timed twice: against a new reference (their memos emptied before each
// run, untimed), as `compare` scores one pair, and against a reference seen
// before, as a sweep scores every row of a view but the first
// (bench/metrics/reference_memo.h). Not a test.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/metrics/flip.h"
#include "bench/metrics/metric_image.h"
#include "bench/metrics/rmse.h"
#include "bench/metrics/ssim.h"
#include "bench/metrics/vdp_style.h"
#include "common/memory_reuse.h"

namespace ssao::metrics {
namespace {

struct Timing {
    double best = 1e30;
    double median = 0;
};

// The two cases FLIP and VDP-style are timed in, as bits of report()'s
// `cases`: against a new reference, against one seen before.
enum Case : unsigned { kNew = 1u << 0, kSeen = 1u << 1, kBoth = kNew | kSeen };

// `setup` runs before each run, untimed.
Timing time_it(
    int repeats, const std::function<void()>& f, const std::function<void()>& setup = [] {}) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        setup();
        const auto start = std::chrono::steady_clock::now();
        f();
        t.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(t.begin(), t.end());
    return {t.front(), t[t.size() / 2]};
}

// A synthetic AO reference (a disc of covered pixels on a background),
// with a per-pixel SE, and a test with bias and noise.
Pair ao_pair(int size, std::mt19937_64& rng) {
    std::normal_distribution<float> normal(0.0f, 1.0f);
    const std::size_t n = static_cast<std::size_t>(size) * size;
    std::vector<float> ref(n), test(n), mask(n), se(n);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * size + x;
            const float dx = x - size / 2.0f, dy = y - size / 2.0f;
            mask[i] = dx * dx + dy * dy < 0.2f * size * size ? 1.0f : 0.0f;
            ref[i] = mask[i] > 0 ? 0.6f + 0.3f * std::sin(x * 0.05f) * std::cos(y * 0.03f) : 1.0f;
            se[i] = mask[i] > 0 ? 0.015f : 0.0f;
            test[i] = ref[i] + 0.02f * std::sin(x * 0.2f) + 0.03f * normal(rng);
        }
    }
    Planes r, t;
    r.width = t.width = r.height = t.height = size;
    r.c = {ref};
    t.c = {test};
    return make_pair(Encoding::LinearGrey, r, t, &mask, &se, "reference", "test");
}

// A shaded HDR pair: albedo times the AO-lit ambient plus a bright light.
Pair shaded_pair(const Pair& ao, std::mt19937_64& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const std::size_t n = ao.reference.pixel_count();
    Planes r, t;
    r.width = t.width = ao.reference.width;
    r.height = t.height = ao.reference.height;
    r.c.assign(3, std::vector<float>(n));
    t.c.assign(3, std::vector<float>(n));
    const float albedo[3] = {0.8f, 0.6f, 0.4f};
    for (std::size_t i = 0; i < n; ++i) {
        const float light = 3.0f * u(rng) * u(rng);
        for (int c = 0; c < 3; ++c) {
            r.c[c][i] = albedo[c] * (0.4f * ao.reference.c[0][i] + light);
            t.c[c][i] = albedo[c] * (0.4f * ao.test.c[0][i] + light);
        }
    }
    std::vector<float> mask(n);
    for (std::size_t i = 0; i < n; ++i) {
        mask[i] = ao.is_covered(i) ? 1.0f : 0.0f;
    }
    return make_pair(Encoding::LinearHdr, r, t, &mask, nullptr, "reference", "test");
}

void run(int size, int repeats) {
    std::mt19937_64 rng(1);
    const Pair ao = ao_pair(size, rng);
    const Pair shaded = shaded_pair(ao, rng);
    std::printf("metrics_speed: %dx%d pair, %u hardware threads, best and median of %d runs (s)\n",
                size, size, std::thread::hardware_concurrency(), repeats);
    std::printf("%-8s %-40s %9s %9s\n", "pair", "metric", "best", "median");
    const auto empty_memos = [] {
        flip_reference_memo().clear();
        vdp_reference_memo().clear();
    };
    for (const auto* p : {&ao, &shaded}) {
        const char* name = p == &ao ? "AO" : "shaded";
        double best[2] = {0, 0}, median[2] = {0, 0}; // [bit of Case]: new, seen
        // `cases`: the "all four" totals the timing counts in (a bit per Case).
        auto report = [&](const std::string& metric, const Timing& t, unsigned cases) {
            std::printf("%-8s %-40s %9.4f %9.4f\n", name, metric.c_str(), t.best, t.median);
            for (int i = 0; i < 2; ++i) {
                if (cases & (1u << i)) {
                    best[i] += t.best;
                    median[i] += t.median;
                }
            }
        };
        double sink = 0;
        report("RMSE, MAE, PSNR, noise floor",
               time_it(repeats, [&] { sink += error_stats(*p).rmse; }), kBoth);
        report("SSIM", time_it(repeats, [&] { sink += ssim(*p).mean; }), kBoth);
        FlipResult f;
        const std::string flip_name = p == &ao ? "LDR-FLIP (67 ppd)" : "HDR-FLIP (67 ppd, ACES)";
        const auto run_flip = [&] { f = flip(*p, {}); };
        const auto run_vdp = [&] { sink += vdp_style(*p).mean; };
        report(flip_name + ", new reference", time_it(repeats, run_flip, empty_memos), kNew);
        run_flip(); // untimed: puts the reference into the memo
        report(flip_name + ", reference seen", time_it(repeats, run_flip), kSeen);
        report("VDP-style, new reference", time_it(repeats, run_vdp, empty_memos), kNew);
        run_vdp();
        report("VDP-style, reference seen", time_it(repeats, run_vdp), kSeen);
        std::printf("%-8s %-40s %9.4f %9.4f\n", name, "all four, new reference", best[0],
                    median[0]);
        std::printf("%-8s %-40s %9.4f %9.4f\n", name, "all four, reference seen", best[1],
                    median[1]);
        if (f.hdr) {
            std::printf("%-8s (HDR-FLIP ran %d exposures; FLIP mean %.6f)\n", name,
                        f.hdr->exposures, f.stats.mean);
        }
        if (sink < 0) {
            std::printf("%f\n", sink);
        }
    }
}

} // namespace
} // namespace ssao::metrics

int main(int argc, char** argv) {
    CLI::App app{"Times each image metric on a 512x512 pair"};
    int size = 512, repeats = 5;
    bool default_malloc = false;
    app.add_option("--size", size, "Image width and height")->capture_default_str();
    app.add_option("--repeats", repeats, "Runs of each metric")->capture_default_str();
    app.add_flag("--default-malloc", default_malloc,
                 "Leave glibc's allocator as it is, instead of keeping freed memory for reuse as "
                 "ssaobench does (common/memory_reuse.h)");
    CLI11_PARSE(app, argc, argv);
    if (!default_malloc) {
        ssao::keep_freed_memory();
    }
    ssao::metrics::run(size, std::max(1, repeats));
    return 0;
}
