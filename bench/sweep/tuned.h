// The tuned variants of a sweep (`sweep --tuned DIR/tuned.json`, from
// `ssaobench tune`): for each method tuned, the parameters of each scene's
// fold (tuned on the other scenes), or of the fit on all training scenes for
// a scene outside the folds (a test scene, a built-in), at the row's sample
// count: the tune's fit at that N, else at the nearest N it has (on a log
// scale; the sweep says so once per method). The variant used is the
// objective and calibration named by --tuned-variant (rmse_ao/affine by
// default). Their rows are the method's name suffixed "+tuned", row_kind
// "tuned", scored against AO (what the tune fitted).
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace ssao {

inline constexpr const char* kTunedSuffix = "+tuned";

struct TunedParams {
    std::filesystem::path file;
    std::string variant = "rmse_ao/affine"; // OBJECTIVE/CALIBRATION
    // METHOD -> N -> scene held out ("*": the fit on all) -> KEY -> VALUE,
    // with the parameters the tune kept fixed; the chosen variant's only.
    std::map<std::string, std::map<int, std::map<std::string, std::map<std::string, std::string>>>>
        methods;
};

// InputError naming the file and what is wrong (unreadable, not a tuned.json,
// a method or parameter the registry does not have, no fit of `variant`).
TunedParams read_tuned(const std::filesystem::path& file,
                       const std::string& variant = "rmse_ao/affine");

// The tune's sample count used for rows of N: N itself, else the nearest
// (log scale; the smaller on a tie); 0 when `method` was not tuned.
int tuned_samples_for(const TunedParams& tuned, const std::string& method, int samples);

// The parameters of `method` for `scene` at N samples, or null when it was
// not tuned.
const std::map<std::string, std::string>* tuned_params_for(const TunedParams& tuned,
                                                           const std::string& method,
                                                           const std::string& scene, int samples);

} // namespace ssao
