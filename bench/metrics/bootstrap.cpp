#include "bootstrap.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace ssao::metrics {

BlockErrors block_errors(const Pair& pair, int block) {
    if (pair.reference.c.size() != 1) {
        throw std::invalid_argument("block_errors takes a grey pair");
    }
    const int bw = (pair.reference.width + block - 1) / block;
    const int bh = (pair.reference.height + block - 1) / block;
    BlockErrors e{std::vector<double>(static_cast<std::size_t>(bw) * bh, 0.0),
                  std::vector<double>(static_cast<std::size_t>(bw) * bh, 0.0)};
    for (int y = 0; y < pair.reference.height; ++y) {
        for (int x = 0; x < pair.reference.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * pair.reference.width + x;
            if (!pair.is_covered(i)) {
                continue;
            }
            const double t = pair.test.c[0][i];
            const double d = std::isfinite(t) ? t - pair.reference.c[0][i] : 1.0;
            const std::size_t b = static_cast<std::size_t>(y / block) * bw + x / block;
            e.squared[b] += d * d;
            e.pixels[b] += 1;
        }
    }
    return e;
}

namespace {

// Resampled statistic, `stat` over the drawn blocks' indices.
template <typename Stat>
Interval bootstrap(std::size_t blocks, const BootstrapOptions& o, Stat stat) {
    std::mt19937_64 rng(o.seed);
    std::uniform_int_distribution<std::size_t> pick(0, blocks - 1);
    std::vector<double> values;
    std::vector<std::size_t> drawn(blocks);
    for (int r = 0; r < o.resamples; ++r) {
        for (std::size_t& d : drawn) {
            d = pick(rng);
        }
        values.push_back(stat(drawn));
    }
    std::sort(values.begin(), values.end());
    const auto at = [&](double q) {
        return values[std::min(values.size() - 1,
                               static_cast<std::size_t>(q * static_cast<double>(values.size())))];
    };
    return {at(0.025), at(0.975)};
}

double rmse_of(const BlockErrors& e, const std::vector<std::size_t>& drawn) {
    double sq = 0;
    double n = 0;
    for (std::size_t b : drawn) {
        sq += e.squared[b];
        n += e.pixels[b];
    }
    return n > 0 ? std::sqrt(sq / n) : 0.0;
}

} // namespace

Interval rmse_interval(const BlockErrors& e, const BootstrapOptions& o) {
    if (e.squared.empty()) {
        return {};
    }
    return bootstrap(e.squared.size(), o, [&](const auto& drawn) { return rmse_of(e, drawn); });
}

Interval paired_difference_interval(const BlockErrors& a, const BlockErrors& b,
                                    const BootstrapOptions& o) {
    if (a.squared.size() != b.squared.size()) {
        throw std::invalid_argument("paired bootstrap of images with different blocks");
    }
    if (a.squared.empty()) {
        return {};
    }
    return bootstrap(a.squared.size(), o,
                     [&](const auto& drawn) { return rmse_of(a, drawn) - rmse_of(b, drawn); });
}

} // namespace ssao::metrics
