// LDR-FLIP and HDR-FLIP (Andersson et al. 2020, 2021), written from
// ../shared/metrics/flip.md alone, and their pooled statistics.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bench/metrics/metric_image.h"
#include "bench/metrics/reference_memo.h"

namespace ssao::metrics {

enum class ToneMapper { Aces, Hable, Reinhard };
const char* tone_mapper_name(ToneMapper t);

// flip.md section 1: ppd = d (N / W) pi / 180, in float32 as the tool.
double ppd_from_monitor(double distance_m, double width_m, int pixels);

struct FlipOptions {
    double ppd = kDefaultPpd;
    ToneMapper tone_mapper = ToneMapper::Aces; // HDR-FLIP only
    std::optional<float> start_exposure;       // HDR-FLIP: from the reference when unset
    std::optional<float> stop_exposure;
    int exposures = 0; // HDR-FLIP: 0 = max(2, ceil(stop - start))
};

// flip.md section 6, over the pooled values.
struct FlipStats {
    double mean = 0; // accumulated in double
    double weighted_median = 0;
    double q1 = 0;
    double q3 = 0;
    double min = 0;
    double max = 0;
    std::array<double, 100> histogram{}; // error-weighted counts per 1024^2 pixels
    std::size_t pooled = 0;
};
// Pools the values where `covered` is 1 (all of them when it is empty).
FlipStats pool_flip(const std::vector<float>& map, const std::vector<std::uint8_t>& covered);

// The LDR-FLIP map of two sRGB-encoded RGB images (flip.md sections 2-4).
std::vector<float> ldr_flip(const Planes& reference, const Planes& test, double ppd);

struct HdrFlipMaps {
    std::vector<float> error;
    std::vector<float> exposure; // i / (n - 1) of the exposure that gave the maximum
    float start = 0;
    float stop = 0;
    int exposures = 0;
    std::array<std::size_t, 2> replaced_nonfinite{}; // reference, test: NaN -> 0, +Inf -> 65504
    std::array<std::size_t, 2> clamped_negative{};   // reference, test: values < 0 -> 0
    std::vector<std::string> rules;                  // flip.md section 7 [rule]s applied, in words
};
// HDR-FLIP of two linear RGB images (flip.md section 5 with section 7's
// rules). The exposure statistics use the reference's covered pixels (all
// of them when `covered` is empty). Throws InputError when start > stop.
HdrFlipMaps hdr_flip(const Planes& reference, const Planes& test, const FlipOptions& options,
                     const std::vector<std::uint8_t>& covered = {});

struct FlipResult {
    std::string mode; // "LDR-FLIP" or "HDR-FLIP"
    double ppd = kDefaultPpd;
    std::vector<float> error;
    std::vector<float> exposure; // HDR-FLIP only
    FlipStats stats;
    std::size_t left_out = 0;
    std::size_t nonfinite_test = 0;
    std::optional<HdrFlipMaps> hdr; // exposures, counts and rules (its maps moved out)
    ToneMapper tone_mapper = ToneMapper::Aces;
};

// Grey AO: LDR-FLIP of the sRGB-encoded grey in all three channels; sRGB
// files: LDR-FLIP; shaded HDR: HDR-FLIP. Pools the covered pixels.
FlipResult flip(const Pair& pair, const FlipOptions& options);

// What FLIP keeps of each reference (its filtered Hunt-Lab and features, per
// exposure for HDR-FLIP) for the next pair against it: found by the exact
// planes and kernels, so a map never depends on what was scored before
// (reference_memo.h).
MemoControl& flip_reference_memo();

} // namespace ssao::metrics
