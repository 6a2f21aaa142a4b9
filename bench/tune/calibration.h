// The calibration ao' = clamp(scale * ao + offset) that `ssaobench tune` fits
// beside a method's parameters, so that the error a constant gain and shift
// would remove (a method whose estimand is not AO, such as crytek's 0.5 on
// flat ground) is told apart from the error of its shape. Fitted in closed
// form: least squares over the training views, each view weighing the same.
// "affine" fits both; "offset" fixes the slope at 1 (a shift cannot buy a
// lower RMSE by flattening the image's contrast, as a slope below 1 can);
// "none" is the identity.
#pragma once

#include <string>
#include <vector>

namespace ssao::tune {

struct Calibration {
    double scale = 1;
    double offset = 0;
    // The shader's ao_scale and ao_offset (ssao_main.glsl), in float.
    float apply(float ao) const;
};

class CalibrationFit {
  public:
    // One view's covered pixels: the estimate and the reference.
    void add_view(const std::vector<float>& estimate, const std::vector<float>& reference);
    // The least-squares line (before the clamp); a pure shift when the
    // estimates do not vary, the identity without any pixel.
    Calibration solve() const;
    // The least-squares shift with the slope fixed at 1.
    Calibration solve_offset() const;

  private:
    double w_ = 0, x_ = 0, y_ = 0, xx_ = 0, xy_ = 0;
};

// The calibrations tune knows, in the order --calibration lists them.
const std::vector<std::string>& calibration_names();

} // namespace ssao::tune
