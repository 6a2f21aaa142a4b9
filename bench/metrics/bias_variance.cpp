// The bias/variance split of bias_variance.h (issue 4).
#include "bench/metrics/bias_variance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace ssao::metrics {

BiasVariance split_bias_variance(const BiasVarianceInput& in) {
    if (in.renders.empty() || !in.limit || !in.reference) {
        throw InputError("bias/variance split: needs at least one render, the limit and the "
                         "reference");
    }
    if (in.samples < 1 || in.limit_samples < 0) {
        throw InputError("bias/variance split: sample counts must be >= 1 (render: " +
                         std::to_string(in.samples) +
                         ", limit: " + std::to_string(in.limit_samples) + ")");
    }
    const std::size_t n = in.reference->size();
    auto check = [&](const std::vector<float>* v, const char* what) {
        if (v && v->size() != n) {
            throw InputError(std::string("bias/variance split: ") + what + " has " +
                             std::to_string(v->size()) + " pixels, the reference " +
                             std::to_string(n));
        }
    };
    for (const auto* r : in.renders) {
        if (!r) {
            throw InputError("bias/variance split: a render is missing");
        }
        check(r, "a render");
    }
    check(in.limit, "the limit");
    check(in.reference_variance, "the reference variance");
    if (in.covered && in.covered->size() != n) {
        throw InputError("bias/variance split: the mask does not match the reference's size");
    }
    BiasVariance out;
    double xr = 0, xl = 0, lr = 0, v = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (in.covered && !(*in.covered)[i]) {
            continue;
        }
        const double r = (*in.reference)[i];
        const double l = (*in.limit)[i];
        const double var = in.reference_variance ? (*in.reference_variance)[i] : 0.0;
        bool finite = std::isfinite(r) && std::isfinite(l) && std::isfinite(var);
        for (const auto* x : in.renders) {
            finite = finite && std::isfinite((*x)[i]);
        }
        if (!finite) {
            ++out.excluded_nonfinite;
            continue;
        }
        ++out.pooled;
        for (const auto* x : in.renders) {
            const double xi = (*x)[i];
            xr += (xi - r) * (xi - r);
            xl += (xi - l) * (xi - l);
        }
        lr += (l - r) * (l - r);
        v += var;
    }
    if (out.pooled == 0) {
        throw InputError("bias/variance split: no covered pixel with finite values");
    }
    const double pixels = static_cast<double>(out.pooled);
    const double renders = static_cast<double>(in.renders.size());
    const double ratio =
        in.limit_samples > 0 ? static_cast<double>(in.samples) / in.limit_samples : 0.0;
    out.mean_reference_variance = v / pixels;
    out.mse_total = xr / (pixels * renders) - out.mean_reference_variance;
    out.variance = xl / (pixels * renders) / (1.0 + ratio);
    out.bias2 = std::max(0.0, out.mse_total - out.variance);
    out.bias2_direct = lr / pixels - out.mean_reference_variance - out.variance * ratio;
    out.variance_share = out.mse_total > 0 ? std::min(1.0, out.variance / out.mse_total) : 0.0;
    return out;
}

} // namespace ssao::metrics
