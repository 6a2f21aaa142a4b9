// The VDP-style detection map of ../shared/metrics/vdp-style.md: a visual
// difference predictor in the style of HDR-VDP, built from published models
// (Burt-Adelson pyramid, Peli contrast, Daly CSF and masking). It is called
// "VDP-style" everywhere, never HDR-VDP-2.
#pragma once

#include <string>
#include <vector>

#include "bench/metrics/metric_image.h"
#include "bench/metrics/reference_memo.h"

namespace ssao::metrics {

// Every parameter, with vdp-style.md's defaults; all are recorded with a result.
struct VdpOptions {
    double ppd = kDefaultPpd;
    double adaptation_cd_m2 = 100;   // scene-referred: the reference's geometric mean maps here
    double display_peak_cd_m2 = 100; // luma-display model L = (peak - black) V^2.2 + black
    double display_black_cd_m2 = 1;
    double masking_slope = 0.7;    // s of Daly's threshold elevation
    double beta = 3.5;             // psychometric slope
    double peak_sensitivity = 250; // P of Daly's CSF
};

struct VdpResult {
    std::vector<float> probability;     // P in [0, 1]; 0 where invalid
    std::vector<std::uint8_t> valid;    // pixels in the statistics
    double mean = 0;                    // mean P over valid pixels
    double share_075 = 0;               // share of valid pixels with P >= 0.75
    double max = 0;                     // max P over valid pixels
    std::size_t pooled = 0;             // valid pixels
    std::size_t left_out_mask = 0;      // outside the coverage mask
    std::size_t left_out_nonfinite = 0; // covered, but NaN/Inf in the test image
    std::size_t clamped_luminance = 0;  // L clamped to 1e-5 cd/m^2 (both images)
    std::size_t clamped_display = 0;    // display-referred values outside [0, 1] (both images)
    int bands = 0;
    double scale_k = 0; // scene-referred: L = k Y
    std::string luminance_model;
    std::vector<std::string> notes;
};

// Throws InputError when the image is smaller than 8x8 pixels (no band).
VdpResult vdp_style(const Pair& pair, const VdpOptions& options = {});

// What vdp_style keeps of each reference (its luminance pyramid and CSF) for
// the next pair against it: found by the exact reference and options, so a
// result never depends on what was scored before (reference_memo.h).
MemoControl& vdp_reference_memo();

// The luminance (cd/m^2) the model sees, per pixel, before clamping; exposed
// for tests. Grey and sRGB inputs use the display model with V the sRGB
// encoding of the linear luminance clamped to [0, 1] (pixels outside are
// counted in `clamped_display`, which may be null); HDR inputs L = k Y.
std::vector<float> vdp_luminance(const Planes& image, Encoding encoding, const VdpOptions& o,
                                 double k, std::size_t* clamped_display);

// The picture: the reference's display luminance as grey, overlaid in
// colour by probability band (none below 0.25, blue, green, yellow, red from
// 0.95), with a legend below. Returns 8-bit RGB, `picture_width` x
// `picture_height`.
std::vector<std::uint8_t> vdp_style_picture(const Pair& pair, const VdpResult& result,
                                            int& picture_width, int& picture_height);

} // namespace ssao::metrics
