// The oracles' names and what each models, without the tracer (so that the
// renderer-only build can name and check them; the oracles themselves are
// reference/oracles/, which need Embree).
#pragma once

#include <string>
#include <vector>

namespace ssao {

struct OracleInfo {
    std::string name;
    std::string knows; // the model: what a screen-space method is taken to know
    std::string loses; // what that model loses against the reference
    bool takes_thickness = false;
};

inline constexpr int kMaxOracleVariants = 16;

const std::vector<OracleInfo>& oracle_catalogue();
// InputError naming the value and the valid names.
const OracleInfo& find_oracle_info(const std::string& name);
// InputError unless the thicknesses suit the oracle: 1 to kMaxOracleVariants,
// each finite and > 0, for the thick oracle; none for the others.
void validate_thickness(const OracleInfo& oracle, const std::vector<double>& thickness);

// An oracle row of a sweep: "oracle-" and the oracle's label (the name, and
// for thick its thickness: oracle-thick-0.25); its samples are 0.
std::string oracle_label(const std::string& oracle, double thickness);
std::string oracle_row_method(const std::string& label);
bool is_oracle_row_method(const std::string& method);

} // namespace ssao
