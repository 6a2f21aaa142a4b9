// SSIM (Wang, Bovik, Sheikh and Simoncelli 2004) on luminance, with its map.
#pragma once

#include <string>
#include <vector>

#include "bench/metrics/metric_image.h"

namespace ssao::metrics {

struct SsimResult {
    bool computed = false;           // false when the image is smaller than the 11x11 window
    std::string note;                // why it was not computed
    double mean = 0;                 // mean SSIM over pooled pixels
    std::vector<float> map;          // full size; 1 where the window does not fit (the border)
    std::size_t pooled = 0;          // covered pixels whose window fits
    std::size_t left_out_mask = 0;   // pixels outside the coverage mask
    std::size_t left_out_border = 0; // covered pixels within 5 of the border
    std::size_t nonfinite_test = 0;
};

// 11x11 Gaussian window (sigma 1.5, normalised to sum 1), K1 = 0.01,
// K2 = 0.03, dynamic range 1, evaluated where the window lies inside the
// image (Wang et al.'s "valid" filtering; no downsampling). The luminance is
// the grey value (AO), the luminance of the decoded sRGB values, or that of
// the Reinhard-tone-mapped HDR image. A non-finite test pixel is replaced by
// the value in [0, 1] farthest from the reference's (the worst error).
SsimResult ssim(const Pair& pair);

// SSIM of two luminance planes with the same window and constants; exposed for
// tests. `map` gets the full-size map (1 on the border).
double ssim_mean(const std::vector<float>& x, const std::vector<float>& y, int width, int height,
                 std::vector<float>* map = nullptr);

} // namespace ssao::metrics
