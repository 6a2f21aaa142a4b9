// libFuzzer harness for compare's EXR input: the input is both the reference
// and the test of `ssaobench compare` (load_pair: read_exr, the channel and
// mask choice, the size check), scored with every metric at the default ppd
// when it has at most 256 x 256 pixels.
// Every figure compare would print must be finite: a NaN in its JSON is a
// failure, as the silent `LDR-FLIP mean nan` was.
#include <cmath>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "bench/metrics/compare.h"
#include "common/image.h"
#include "fuzz/fuzz_input.h"

namespace {

constexpr std::size_t kMaxScoredPixels = 256 * 256;
constexpr std::int64_t kMaxReadValues = std::int64_t(1) << 20;

void require_finite_figures(const nlohmann::json& j, const std::string& where) {
    if (j.is_object()) {
        for (const auto& [key, value] : j.items()) {
            require_finite_figures(value, where + "." + key);
        }
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) {
            require_finite_figures(j[i], where + "[" + std::to_string(i) + "]");
        }
    } else if (j.is_number_float()) {
        ssao::fuzz::require(std::isfinite(j.get<double>()),
                            "compare prints " + where + " = " + std::to_string(j.get<double>()));
    }
}

} // namespace

// Inputs whose header declares more values than this are not read: reading
// garbage into a window of up to 2^26 values (what read_exr allows a 64 KB
// file) takes seconds under ASan and starves the search. read_exr's budget for
// such windows is the unit test ExrReader.AnEmptyOrHugeDataWindowOrASubsampledChannelIsAClearError.
bool declares_few_values(const std::filesystem::path& path) {
    try {
        return ssao::check_exr_header(path) <= kMaxReadValues;
    } catch (const ssao::InputError&) {
        return true; // read_exr meets the same error
    }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // One thread: the metrics' row loops would otherwise spin up a TBB pool
    // per core, and scripts/fuzz.sh runs one harness per core.
    static const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    const auto path = ssao::fuzz::write_input(data, size, "input.exr");
    if (!declares_few_values(path)) {
        return 0;
    }
    ssao::fuzz::expect_result_or_input_error([&] {
        ssao::metrics::CompareOptions options;
        const ssao::metrics::LoadedPair loaded = ssao::metrics::load_pair(path, path, options);
        // The readers are fuzzed, not the metrics' memory: a large image that
        // reads would take seconds and
        // gigabytes under ASan to score, as it would for a user.
        if (loaded.pair.reference.pixel_count() > kMaxScoredPixels) {
            return;
        }
        const ssao::metrics::CompareResult result = ssao::metrics::score(loaded.pair, options);
        require_finite_figures(ssao::metrics::to_json(loaded, result, options), "json");
    });
    return 0;
}
