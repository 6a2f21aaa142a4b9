#include "bench/metrics/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>

namespace ssao::metrics {

BlockErrors block_errors(const Pair& pair, int block, double nonfinite_error) {
    if (pair.encoding == Encoding::SrgbRgb) {
        throw std::invalid_argument("block_errors takes linear values (grey AO or HDR RGB)");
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
            const std::size_t b = static_cast<std::size_t>(y / block) * bw + x / block;
            // As error_stats: a pixel with any non-finite channel scores the worst on all.
            bool nonfinite = false;
            for (const auto& plane : pair.test.c) {
                nonfinite = nonfinite || !std::isfinite(plane[i]);
            }
            for (std::size_t k = 0; k < pair.reference.c.size(); ++k) {
                const double d =
                    nonfinite ? nonfinite_error
                              : static_cast<double>(pair.test.c[k][i]) - pair.reference.c[k][i];
                e.squared[b] += d * d;
                e.pixels[b] += 1;
            }
        }
    }
    return e;
}

namespace {

// The 2.5% and 97.5% quantiles of the resampled values.
Interval central_95(std::vector<double>& values) {
    std::sort(values.begin(), values.end());
    const auto at = [&](double q) {
        return values[std::min(values.size() - 1,
                               static_cast<std::size_t>(q * static_cast<double>(values.size())))];
    };
    return {at(0.025), at(0.975)};
}

// The drawn block indices of every resample (resample r's at r * blocks),
// the same for every image of one block count, so drawn once per process:
// a sweep row bootstraps five columns, and drawing took most of it. A few
// tables are kept (one per image size in use); a caller shares ownership.
std::shared_ptr<const std::vector<std::uint32_t>> drawn_blocks(std::size_t blocks,
                                                               const BootstrapOptions& o) {
    struct Key {
        std::size_t blocks;
        std::uint64_t seed;
        int resamples;
        bool operator==(const Key&) const = default;
    };
    static std::mutex mutex;
    static std::vector<std::pair<Key, std::shared_ptr<const std::vector<std::uint32_t>>>> tables;
    const std::lock_guard<std::mutex> lock(mutex);
    const Key key{blocks, o.seed, o.resamples};
    for (const auto& [k, table] : tables) {
        if (k == key) {
            return table;
        }
    }
    auto table = std::make_shared<std::vector<std::uint32_t>>(
        static_cast<std::size_t>(o.resamples) * blocks);
    std::mt19937_64 rng(o.seed);
    std::uniform_int_distribution<std::size_t> pick(0, blocks - 1);
    for (std::uint32_t& d : *table) {
        d = static_cast<std::uint32_t>(pick(rng));
    }
    if (tables.size() >= 4) {
        tables.erase(tables.begin());
    }
    tables.emplace_back(key, table);
    return table;
}

// Resampled statistic, `stat` over the drawn blocks' indices.
template <typename Stat>
Interval bootstrap(std::size_t blocks, const BootstrapOptions& o, Stat stat) {
    if (o.resamples < 1) {
        throw std::invalid_argument("bootstrap: at least one resample");
    }
    const auto table = drawn_blocks(blocks, o);
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(o.resamples));
    for (std::size_t r = 0; r < static_cast<std::size_t>(o.resamples); ++r) {
        values.push_back(stat(&(*table)[r * blocks], blocks));
    }
    return central_95(values);
}

double rmse_of(const BlockErrors& e, const std::uint32_t* drawn, std::size_t count) {
    double sq = 0;
    double n = 0;
    for (std::size_t i = 0; i < count; ++i) {
        sq += e.squared[drawn[i]];
        n += e.pixels[drawn[i]];
    }
    return n > 0 ? std::sqrt(sq / n) : 0.0;
}

} // namespace

Interval rmse_interval(const BlockErrors& e, const BootstrapOptions& o) {
    if (e.squared.empty()) {
        return {};
    }
    return bootstrap(e.squared.size(), o, [&](const std::uint32_t* drawn, std::size_t count) {
        return rmse_of(e, drawn, count);
    });
}

Interval paired_difference_interval(const BlockErrors& a, const BlockErrors& b,
                                    const BootstrapOptions& o) {
    if (a.squared.size() != b.squared.size()) {
        throw std::invalid_argument("paired bootstrap of images with different blocks");
    }
    if (a.squared.empty()) {
        return {};
    }
    return bootstrap(a.squared.size(), o, [&](const std::uint32_t* drawn, std::size_t count) {
        return rmse_of(a, drawn, count) - rmse_of(b, drawn, count);
    });
}

namespace {

// A drawn (view, block) list per resample.
using Draw = std::vector<std::pair<std::size_t, std::size_t>>;

template <typename Stat>
Interval bootstrap_views(const std::vector<BlockErrors>& views, const BootstrapOptions& o,
                         Stat stat) {
    std::mt19937_64 rng(o.seed);
    std::uniform_int_distribution<std::size_t> pick_view(0, views.size() - 1);
    std::vector<double> values;
    Draw drawn;
    for (int r = 0; r < o.resamples; ++r) {
        drawn.clear();
        for (std::size_t v = 0; v < views.size(); ++v) {
            const std::size_t view = pick_view(rng);
            const std::size_t blocks = views[view].squared.size();
            std::uniform_int_distribution<std::size_t> pick_block(0, blocks - 1);
            for (std::size_t b = 0; b < blocks; ++b) {
                drawn.emplace_back(view, pick_block(rng));
            }
        }
        values.push_back(stat(drawn));
    }
    return central_95(values);
}

double rmse_of(const std::vector<BlockErrors>& views, const Draw& drawn) {
    double sq = 0;
    double n = 0;
    for (const auto& [v, b] : drawn) {
        sq += views[v].squared[b];
        n += views[v].pixels[b];
    }
    return n > 0 ? std::sqrt(sq / n) : 0.0;
}

void check_views(const std::vector<BlockErrors>& views) {
    for (const BlockErrors& v : views) {
        if (v.squared.empty()) {
            throw std::invalid_argument("bootstrap over views: a view has no blocks");
        }
    }
}

} // namespace

Interval rmse_interval(const std::vector<BlockErrors>& views, const BootstrapOptions& o) {
    if (views.size() == 1) {
        return rmse_interval(views[0], o);
    }
    if (views.empty()) {
        return {};
    }
    check_views(views);
    return bootstrap_views(views, o, [&](const Draw& d) { return rmse_of(views, d); });
}

Interval paired_difference_interval(const std::vector<BlockErrors>& a,
                                    const std::vector<BlockErrors>& b, const BootstrapOptions& o) {
    if (a.size() != b.size()) {
        throw std::invalid_argument("paired bootstrap over different numbers of views");
    }
    if (a.size() == 1) {
        return paired_difference_interval(a[0], b[0], o);
    }
    if (a.empty()) {
        return {};
    }
    check_views(a);
    for (std::size_t v = 0; v < a.size(); ++v) {
        if (a[v].squared.size() != b[v].squared.size()) {
            throw std::invalid_argument("paired bootstrap of images with different blocks");
        }
    }
    return bootstrap_views(a, o, [&](const Draw& d) { return rmse_of(a, d) - rmse_of(b, d); });
}

double pooled_rmse(const std::vector<BlockErrors>& views) {
    double sq = 0;
    double n = 0;
    for (const BlockErrors& v : views) {
        for (std::size_t b = 0; b < v.squared.size(); ++b) {
            sq += v.squared[b];
            n += v.pixels[b];
        }
    }
    return n > 0 ? std::sqrt(sq / n) : 0.0;
}

} // namespace ssao::metrics
