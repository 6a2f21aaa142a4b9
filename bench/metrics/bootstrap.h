// Confidence intervals for RMSE by a block bootstrap: the image is cut into
// blocks (16 x 16 pixels by default, so that neighbouring pixels' correlated
// errors, from the 4x4 noise tile and the blur, stay together), blocks are
// drawn with replacement, and RMSE is recomputed from their summed squared
// errors; the 2.5% and 97.5% quantiles of 1000 resamples (fixed seed) give
// the 95% interval. The paired form draws the same blocks for two tests
// against one reference and bootstraps the difference of their RMSEs.
// Over several views of a scene, views are drawn first (see below).
#pragma once

#include <cstdint>
#include <vector>

#include "bench/metrics/metric_image.h"

namespace ssao::metrics {

// The block side, in pixels, of every bootstrap in the sweep and analysis.
inline constexpr int kBootstrapBlock = 16;

struct BootstrapOptions {
    int block = kBootstrapBlock;
    int resamples = 1000;
    std::uint64_t seed = 1;
};

struct Interval {
    double low = 0;
    double high = 0;
};

// Per-block sums of squared error and pooled-value counts (pixels times
// channels) of a grey AO or HDR RGB pair; a non-finite test value scores
// `nonfinite_error`, as in error_stats (1 for AO; for HDR pass its
// worst_error). sRGB pairs are refused (their RMSE is on decoded values).
struct BlockErrors {
    std::vector<double> squared;
    std::vector<double> pixels;
};
BlockErrors block_errors(const Pair& pair, int block, double nonfinite_error = 1.0);

Interval rmse_interval(const BlockErrors& e, const BootstrapOptions& o = {});

// The 95% interval of RMSE(a) - RMSE(b) over the same resampled blocks;
// the difference is significant at 5% when the interval excludes 0.
Interval paired_difference_interval(const BlockErrors& a, const BlockErrors& b,
                                    const BootstrapOptions& o = {});

// Several views of one scene: a two-stage bootstrap draws views with
// replacement, then blocks within each drawn view, and pools the drawn
// blocks into one RMSE, so that the interval covers the spread between views
// as well as within them. It is conservative: the within-view spread enters
// through both stages, so for alike views the interval is up to sqrt(2)
// wider than the blocks alone make it (Davison and Hinkley 1997, sec. 3.8);
// we keep it because a sweep has few views (often 2), too few to resample
// views alone. With one view these equal the functions above.
Interval rmse_interval(const std::vector<BlockErrors>& views, const BootstrapOptions& o = {});
Interval paired_difference_interval(const std::vector<BlockErrors>& a,
                                    const std::vector<BlockErrors>& b,
                                    const BootstrapOptions& o = {});

// The RMSE pooled over every block of every view.
double pooled_rmse(const std::vector<BlockErrors>& views);

} // namespace ssao::metrics
