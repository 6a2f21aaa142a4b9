// The input every metric takes: a reference and a test image of one size, in
// planes of float, with what their values mean, the reference's coverage mask
// and per-pixel variance. make_pair applies issue 4's coverage rule: pixels
// outside the mask get the reference's value in both images before any filter
// runs, and every statistic pools the covered pixels only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ssao::metrics {

// The default viewing condition of FLIP and VDP-style: a 3840-pixel-wide
// 0.7 m monitor seen from 0.7 m (flip.md section 1).
inline constexpr double kDefaultPpd = 67.0206451;

// What the values of an image mean; it selects each metric's mode.
enum class Encoding {
    LinearGrey, // AO-like: one plane, display-referred linear grey in [0, 1]
    SrgbRgb,    // an 8/16-bit file (PNG): sRGB-encoded RGB in [0, 1]
    LinearHdr,  // a shaded image: scene-referred linear RGB (Rec.709), unbounded
};
const char* encoding_name(Encoding e);

// One plane (grey) or three (R, G, B); pixel (x, y) at y * width + x.
struct Planes {
    int width = 0;
    int height = 0;
    std::vector<std::vector<float>> c;

    std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }
};

struct Pair {
    Encoding encoding = Encoding::LinearGrey;
    Planes reference;
    Planes test;                           // may hold NaN/Inf; each metric treats them its way
    std::vector<std::uint8_t> covered;     // 1 = covered; empty = the whole frame
    std::vector<float> reference_variance; // per-pixel variance of the reference; empty = unknown
    std::size_t left_out = 0;              // pixels outside the coverage mask
    std::size_t nonfinite_test = 0;        // covered test pixels with a NaN or Inf value
    std::vector<std::uint8_t> test_nonfinite; // per pixel, 1 where counted above

    bool is_covered(std::size_t i) const { return covered.empty() || covered[i] != 0; }
    std::size_t pooled() const { return reference.pixel_count() - left_out; }
};

// Builds a pair and checks it, throwing InputError with the names given:
// equal sizes and plane counts, at least one pixel, a finite reference on
// covered pixels (non-finite reference values outside the mask become 0 in
// both images), finite non-negative standard errors. `mask` (> 0: covered)
// and `reference_se` (standard errors; their squares become the variance)
// may be null.
Pair make_pair(Encoding encoding, Planes reference, Planes test, const std::vector<float>* mask,
               const std::vector<float>* reference_se, const std::string& reference_name,
               const std::string& test_name);

// Rec.709 / sRGB luminance of linear RGB.
inline float luminance(float r, float g, float b) {
    return 0.2126f * r + 0.7152f * g + 0.0722f * b;
}
// The sRGB transfer functions, exactly as flip.md step 2.1 writes the decode.
float srgb_decode(float c);
float srgb_encode(float linear);
// Reinhard, per channel v / (1 + v) with negatives at 0: the display form of
// a shaded image, the same as the renderer's PNGs (write_png_rgb_reinhard in
// scenes/). NaN stays NaN; +Inf gives 1.
Planes reinhard(const Planes& linear_rgb);

} // namespace ssao::metrics
