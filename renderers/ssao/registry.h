// The SSAO method registry. One method is one GLSL file in renderers/ssao/
// plus one entry in registry.cpp that states its citation, the quantity it
// estimates, how the sample count N (depth-buffer fetches per pixel) maps onto
// its loops, the smallest N it accepts, and the parameters its source
// defines. Adding a method touches nothing else.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

namespace ssao {

// How a method spends N fetches: `outer` x `inner` loop counts, the
// fetches it really makes (the largest count <= N its loops allow), and its
// kernel's directions where they are fewer than its fetches (a marched
// direction fetches once per step; 0: one direction per fetch). A marched
// step also reads its texel's normal: normal_fetches counts those reads.
struct SampleLayout {
    int outer = 0;
    int inner = 0;
    int fetches = 0;
    int directions = 0;
    int normal_fetches = 0;
    int kernel_directions() const { return directions > 0 ? directions : fetches; }
};

using MethodParams = std::map<std::string, std::string>;

struct MethodParam {
    std::string name;
    std::string default_value;
    std::vector<std::string> choices; // empty: a number
    std::string help;
    // A number's valid range: the values the shader stays finite for.
    double lowest = -1e30;
    double highest = 1e30;
    // The range `ssaobench tune` searches (the source's where it gives one);
    // tunable when tune_lowest < tune_highest. A scale (a radius, a
    // thickness) is searched on a log scale.
    double tune_lowest = 0;
    double tune_highest = 0;
    bool tune_log = false;
    bool tunable() const { return tune_lowest < tune_highest; }
};

// The parameters every method has, applied by the renderer around the
// method's shader: the method's AO radius in units of the scene's R (the
// reference keeps R), and the calibration ao' = clamp(ao_scale * ao +
// ao_offset) of its clamped estimate. A row names them only when they are
// set, so a sweep at the defaults names the same rows as before they existed.
inline constexpr const char* kRadiusParam = "radius";
inline constexpr const char* kAoScaleParam = "ao_scale";
inline constexpr const char* kAoOffsetParam = "ao_offset";
const std::vector<MethodParam>& common_params();

// A method's own tolerances in the orientation suite (tests/test_orientation.cpp),
// from what it estimates: its value on an unoccluded plane, the mean error
// allowed of a region there, and against the corner's closed form.
struct OrientationTolerance {
    double unoccluded = 1.0;
    double below = 0.07, above = 0.02;
    double band_below = 0.05, band_above = 0.05;
    bool darkens_crease = true; // with no closed form: the band is darker
    std::string why = "hemisphere taps (the default for a method that states none)";
};

using LayoutFunction = SampleLayout (*)(int samples, const MethodParams& params);

struct SsaoMethod {
    std::string name;
    std::string shader; // its GLSL file: a name in renderers/ssao/, or a registered one
    std::string citation;
    std::string estimates;         // the quantity, in words
    std::string reference_channel; // the reference channel holding that quantity, or ""
    std::string samples;           // how N maps onto the loops, in words
    int min_samples = 1;
    // From N and the resolved parameters (a marched method's steps): one of
    // the layout menu (find_layout), by name.
    std::string layout_name;
    LayoutFunction layout = nullptr;
    std::vector<MethodParam> params;
    // What the study's tables take from a method (method_file.h): tags
    // (paper, thickness), the methods the significance tests pair it with,
    // the oracle its limit is compared with (heightfield, thick: at its
    // thickness parameter), its orientation tolerances; and where the
    // built-ins list it.
    std::vector<std::string> tags;
    std::vector<std::string> compare_with;
    std::string oracle;
    // The G-buffer's extra depth layers it reads (renderer.h: kDepthLayers):
    // "backface", the nearest back face behind each texel's first hit;
    // "second", the first front face kTwoLayerSeparation R behind it. Drawn
    // only for a method that names them, timed as the pass "layers".
    std::vector<std::string> layers;
    OrientationTolerance orientation;
    int order = 1000;
    bool has_tag(const std::string& tag) const;
};

// The layout menu: how N is split over a method's loops (taps, halves, hbao,
// gtao, hemi-march, mis-march); null for another name.
LayoutFunction find_layout(const std::string& name);
const std::vector<std::string>& layout_names();

inline constexpr int kMaxSamples = 1024;

// The built-in methods, then those registered (a deque: a registration keeps
// every reference to the others valid).
const std::deque<SsaoMethod>& ssao_methods();
// Adds a method after the built-in ones (std::logic_error when its name is
// taken); its shader is an embedded file or one given to register_shader
// (shader_library.h).
const SsaoMethod& register_ssao_method(SsaoMethod method);
// InputError listing the valid names when there is none called `name`.
const SsaoMethod& find_ssao_method(const std::string& name);

// What `ssaobench tune` searches for a method: the common radius, then the
// method's own tunable numbers (its choices and loop counts are kept).
std::vector<const MethodParam*> tunable_params(const SsaoMethod& method);
// The names of the method's parameters and the common ones, comma-separated
// (for messages).
std::string parameter_names(const SsaoMethod& method);
// The method's parameter or common parameter called `name`, or null.
const MethodParam* find_param(const SsaoMethod& method, const std::string& name);
// A common parameter's value in resolved parameters (its default when unset).
double common_param_value(const std::map<std::string, std::string>& params,
                          const std::string& name);

// One --param flag, METHOD.KEY=VALUE, split into its parts (checked later by
// resolve_params); InputError naming the flag when it has another form.
struct MethodParamFlag {
    std::string method, key, value;
};
MethodParamFlag parse_method_param_flag(const std::string& flag);

// Checks N against the method's range and KEY=VALUE settings against its
// parameters and the common ones (InputError naming what is wrong); returns
// every parameter of the method with its value, defaults filled in, and the
// common parameters that were given.
std::map<std::string, std::string> resolve_params(const SsaoMethod& method, int samples,
                                                  const std::map<std::string, std::string>& given);

// The reference channel a method with these parameters estimates.
std::string estimated_channel(const SsaoMethod& method,
                              const std::map<std::string, std::string>& params);

} // namespace ssao
