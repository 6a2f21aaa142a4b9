#include "bench/tune/calibration.h"

#include <algorithm>
#include <cmath>

namespace ssao::tune {

float Calibration::apply(float ao) const {
    return std::clamp(static_cast<float>(scale) * ao + static_cast<float>(offset), 0.0f, 1.0f);
}

void CalibrationFit::add_view(const std::vector<float>& estimate,
                              const std::vector<float>& reference) {
    if (estimate.empty()) {
        return;
    }
    const double w = 1.0 / static_cast<double>(estimate.size());
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        const double x = estimate[i], y = reference[i];
        w_ += w;
        x_ += w * x;
        y_ += w * y;
        xx_ += w * x * x;
        xy_ += w * x * y;
    }
}

Calibration CalibrationFit::solve() const {
    if (w_ <= 0) {
        return {};
    }
    const double mx = x_ / w_, my = y_ / w_;
    const double var = xx_ / w_ - mx * mx;
    const double cov = xy_ / w_ - mx * my;
    if (!(var > 1e-12)) {
        return {1.0, my - mx};
    }
    const double scale = cov / var;
    return {scale, my - scale * mx};
}

Calibration CalibrationFit::solve_offset() const {
    return w_ > 0 ? Calibration{1.0, (y_ - x_) / w_} : Calibration{};
}

const std::vector<std::string>& calibration_names() {
    static const std::vector<std::string> names = {"affine", "offset", "none"};
    return names;
}

} // namespace ssao::tune
