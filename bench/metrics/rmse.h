// RMSE, MAE and PSNR of a pair, and issue 4's reference-noise correction: the
// reference's noise floor (root mean of its per-pixel variances) and the
// corrected RMSE sqrt(max(0, MSE - mean variance)).
#pragma once

#include <string>

#include "bench/metrics/metric_image.h"

namespace ssao::metrics {

struct ErrorStats {
    double mse = 0;  // mean over covered pixels (and channels) of the squared error
    double rmse = 0; // "RMSE" in full: root mean square error
    double mae = 0;
    double psnr_db = 0;           // 10 log10(peak^2 / MSE'), +inf for identical images
    std::string psnr_on;          // what PSNR was computed on
    double worst_error = 1;       // the error a non-finite test pixel scores
    bool has_noise_floor = false; // the reference came with standard errors
    double mean_reference_variance = 0;
    double noise_floor = 0;    // sqrt(mean variance)
    double corrected_rmse = 0; // sqrt(max(0, MSE - mean variance))
    std::size_t pooled = 0;
    std::size_t left_out = 0;
    std::size_t nonfinite_test = 0;
};

// By encoding: grey AO on its values (peak 1, a non-finite pixel scores 1);
// sRGB files on their linear (decoded) values, likewise; HDR shaded images:
// RMSE and MAE on the linear RGB values (a non-finite pixel scores the
// reference's largest covered value), PSNR on the Reinhard-tone-mapped image
// (peak 1, a non-finite pixel scores 1).
ErrorStats error_stats(const Pair& pair);

} // namespace ssao::metrics
