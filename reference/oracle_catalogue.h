// The oracles' names and what each models, without the tracer (so that the
// renderer-only build can name and check them; the oracles themselves are
// reference/oracles/, which need Embree).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "common/depth_layers.h"

namespace ssao {

struct OracleInfo {
    std::string name;
    std::string knows; // the model: what a screen-space method is taken to know
    std::string loses; // what that model loses against the reference
    bool takes_thickness = false;
    // Its place in the error budget (the analysis' chain reference -> the
    // oracles in catalogue order -> a method's limit -> the method): the
    // stages its step is taken from, the nearest present one (else the stage
    // before it), and whether it models the depth buffer a method reads (a
    // method's limit steps from the nearest such model).
    std::vector<std::string> budget_after;
    bool depth_model = false;
};

inline constexpr int kMaxOracleVariants = 16;


// In the error budget's order; a deque, so that a registered oracle leaves
// every reference to the others valid.
const std::deque<OracleInfo>& oracle_catalogue();
// Adds an oracle's description after the built-in ones (std::logic_error
// when its name is taken); its implementation is registered beside it
// (reference/oracles/oracle.h: register_oracle).
const OracleInfo& register_oracle_info(OracleInfo info);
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
// The oracle an oracle row's method names (oracle-thick-0.25: thick), or
// null when it names none in the catalogue.
const OracleInfo* oracle_of_row_method(const std::string& method);

} // namespace ssao
