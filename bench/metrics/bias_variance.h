// Bias and variance of a variant (issue 4): its error against the reference,
// split against its own converged limit (the same variant at 4096 samples, or
// the largest count that fits) into the part more samples remove (variance)
// and the part they cannot (bias).
//
// Model, per covered pixel: a render at N samples is X = mu + e with
// Var(e) = s2 (mu: the variant's limit), the limit render at N_L samples is
// L = mu + e_L with Var(e_L) = s2 N / N_L (Monte Carlo variance falls as 1/N),
// and the reference is R = a + e_R with known variance v (its SE^2). Then
//   E[MSE(X, R)] = bias2 + var + mean v,  bias2 = mean (mu - a)^2, var = mean s2
//   E[MSE(X, L)] = var (1 + N / N_L)
//   E[MSE(L, R)] = bias2 + var N / N_L + mean v
// so var = MSE(X, L) / (1 + N / N_L) and bias2 = MSE(X, R) - mean v - var,
// and bias2 + var is the noise-corrected MSE. bias2_direct, from MSE(L, R),
// is an independent estimate of the same bias2 (they agree when the model
// holds). With several renders (independent seeds) each MSE is their mean.
#pragma once

#include <cstdint>
#include <vector>

namespace ssao::metrics {

struct BiasVarianceInput {
    std::vector<const std::vector<float>*> renders; // one or more renders at `samples`
    int samples = 1;
    const std::vector<float>* limit = nullptr; // the same variant at `limit_samples`
    int limit_samples = 0;                     // 0: take the limit as noise-free
    const std::vector<float>* reference = nullptr;
    const std::vector<float>* reference_variance = nullptr; // null: taken as 0
    const std::vector<std::uint8_t>* covered = nullptr;     // null: the whole frame
};

struct BiasVariance {
    double mse_total = 0;      // MSE(X, R) - mean v: bias2 + variance
    double variance = 0;       // removed by more samples
    double bias2 = 0;          // not removed: max(0, mse_total - variance)
    double bias2_direct = 0;   // MSE(L, R) - mean v - variance N / N_L
    double variance_share = 0; // variance / mse_total (0 when mse_total is 0)
    double mean_reference_variance = 0;
    std::size_t pooled = 0;             // covered pixels where every input is finite
    std::size_t excluded_nonfinite = 0; // covered pixels left out for a NaN/Inf input
};

// Throws InputError for missing inputs, different sizes or counts < 1.
BiasVariance split_bias_variance(const BiasVarianceInput& in);

} // namespace ssao::metrics
