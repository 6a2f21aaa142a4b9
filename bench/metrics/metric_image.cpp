// The pair every metric takes, its checks and the coverage rule (issue 4),
// and the colour helpers the metrics share.
#include "bench/metrics/metric_image.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ssao::metrics {

namespace {

std::string size_text(const Planes& p) {
    return std::to_string(p.width) + "x" + std::to_string(p.height);
}

std::string pixel_text(std::size_t i, int width) {
    std::string s = "("; // built step by step: GCC 12 warns falsely on "(" + string
    s += std::to_string(i % static_cast<std::size_t>(width));
    s += ", ";
    s += std::to_string(i / static_cast<std::size_t>(width));
    s += ")";
    return s;
}

void check_planes(const Planes& p, const std::string& name) {
    if (p.width <= 0 || p.height <= 0) {
        throw InputError(name + ": the image has no pixels (" + size_text(p) + ")");
    }
    if (p.c.size() != 1 && p.c.size() != 3) {
        throw InputError(name + ": expected 1 (grey) or 3 (RGB) channels, got " +
                         std::to_string(p.c.size()));
    }
    for (const auto& plane : p.c) {
        if (plane.size() != p.pixel_count()) {
            throw InputError(name + ": a channel holds " + std::to_string(plane.size()) +
                             " values for " + size_text(p) + " pixels");
        }
    }
}

} // namespace

const char* encoding_name(Encoding e) {
    switch (e) {
    case Encoding::LinearGrey:
        return "linear grey (display-referred AO, [0,1])";
    case Encoding::SrgbRgb:
        return "sRGB-encoded RGB (display-referred, [0,1])";
    case Encoding::LinearHdr:
        return "linear HDR RGB (scene-referred)";
    }
    return "?";
}

Pair make_pair(Encoding encoding, Planes reference, Planes test, const std::vector<float>* mask,
               const std::vector<float>* reference_se, const std::string& reference_name,
               const std::string& test_name) {
    check_planes(reference, reference_name);
    check_planes(test, test_name);
    if (reference.width != test.width || reference.height != test.height) {
        throw InputError("images of different sizes: " + reference_name + " is " +
                         size_text(reference) + ", " + test_name + " is " + size_text(test) +
                         " (metrics never resample)");
    }
    if (reference.c.size() != test.c.size()) {
        throw InputError("different channel counts: " + reference_name + " has " +
                         std::to_string(reference.c.size()) + ", " + test_name + " has " +
                         std::to_string(test.c.size()));
    }
    if (encoding == Encoding::LinearGrey && reference.c.size() != 1) {
        throw InputError(reference_name + ": a grey (AO) comparison needs one channel");
    }
    if (encoding != Encoding::LinearGrey && reference.c.size() != 3) {
        throw InputError(reference_name + ": an RGB comparison needs three channels");
    }
    const std::size_t n = reference.pixel_count();
    Pair pair;
    pair.encoding = encoding;
    if (mask) {
        if (mask->size() != n) {
            throw InputError(reference_name + ": the mask channel has " +
                             std::to_string(mask->size()) + " values for " + std::to_string(n) +
                             " pixels");
        }
        pair.covered.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            pair.covered[i] = (*mask)[i] > 0 ? 1 : 0; // NaN: not covered
            pair.left_out += pair.covered[i] ? 0 : 1;
        }
    }
    pair.test_nonfinite.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const bool covered = pair.is_covered(i);
        for (std::size_t k = 0; k < reference.c.size(); ++k) {
            float& r = reference.c[k][i];
            if (!std::isfinite(r)) {
                if (covered) {
                    throw InputError(reference_name + ": non-finite reference value " +
                                     std::to_string(r) + " at pixel " +
                                     pixel_text(i, reference.width) +
                                     " (a reference must be finite where it is covered)");
                }
                r = 0.0f;
            }
            if (!covered) {
                test.c[k][i] = r;
            } else if (!std::isfinite(test.c[k][i])) {
                pair.test_nonfinite[i] = 1;
            }
        }
        pair.nonfinite_test += pair.test_nonfinite[i];
    }
    if (pair.left_out == n) {
        throw InputError(reference_name + ": the coverage mask covers no pixel");
    }
    if (reference_se) {
        if (reference_se->size() != n) {
            throw InputError(reference_name + ": the standard-error channel has " +
                             std::to_string(reference_se->size()) + " values for " +
                             std::to_string(n) + " pixels");
        }
        pair.reference_variance.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const float se = (*reference_se)[i];
            if (pair.is_covered(i) && !(se >= 0.0f && std::isfinite(se * se))) {
                throw InputError(reference_name + ": standard error " + std::to_string(se) +
                                 " at pixel " + pixel_text(i, reference.width) +
                                 " (expected a finite value >= 0 whose square, the variance, is "
                                 "a finite float: at most about 1.8e19)");
            }
            pair.reference_variance[i] = pair.is_covered(i) ? se * se : 0.0f;
        }
    }
    pair.reference = std::move(reference);
    pair.test = std::move(test);
    return pair;
}

float srgb_decode(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float srgb_encode(float linear) {
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

Planes reinhard(const Planes& in) {
    Planes out = in;
    for (auto& plane : out.c) {
        for (float& v : plane) {
            if (std::isnan(v)) {
                continue;
            }
            v = v > 0.0f ? (std::isinf(v) ? 1.0f : v / (1.0f + v)) : 0.0f;
        }
    }
    return out;
}

} // namespace ssao::metrics
