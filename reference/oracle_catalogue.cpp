#include "reference/oracle_catalogue.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/error.h"

namespace ssao {

namespace {

std::deque<OracleInfo>& catalogue() {
    static std::deque<OracleInfo> entries = {
        {"onscreen",
         "the triangles seen by at least one pixel of the view, traced exactly (any visibility "
         "test a screen-space method could make, with perfect precision)",
         "geometry the camera never sees: hidden behind other surfaces or outside the image",
         false,
         {},
         false},
        {"two-layer",
         "the view's depth buffer and a second layer (a deep G-buffer's: per texel the first "
         "front-facing surface at least 0.25 R behind the first hit), each texel of each layer a "
         "slab of thickness T R; the same exact march, a ray blocked within either slab",
         "what lies behind both layers or between their slabs, and outside the image",
         true,
         {"onscreen"},
         true},
        {"backface",
         "the view's depth buffer and a back-face depth pass keeping per texel the nearest back "
         "face behind its first hit: each texel solid down to that back face (the true thickness "
         "of closed geometry), a slab of T R where no back face lies behind (open geometry)",
         "what lies behind the first surface's back face or behind open geometry's slab, and "
         "outside the image",
         true,
         {"onscreen"},
         true},
        {"heightfield",
         "the view's depth buffer, each texel its primary hit's tangent plane, with everything "
         "behind the first surface solid (the horizon-based methods' model); rays marched through "
         "every texel they cross, up to R",
         "what lies behind the first surface (it is taken as solid), and outside the image "
         "(nothing occludes there)",
         false,
         {"backface", "two-layer", "onscreen"},
         true},
        {"thick",
         "the view's depth buffer with each texel a slab of thickness T R along the view ray's "
         "depth (the thickness-aware methods' model); the same exact march",
         "everything deeper than T R behind a visible surface, and outside the image",
         true,
         {"backface", "two-layer", "onscreen"},
         true},
    };
    return entries;
}

} // namespace

const std::deque<OracleInfo>& oracle_catalogue() {
    return catalogue();
}

const OracleInfo& register_oracle_info(OracleInfo info) {
    for (const OracleInfo& o : catalogue()) {
        if (o.name == info.name) {
            throw std::logic_error("oracle '" + info.name + "' registered twice");
        }
    }
    catalogue().push_back(std::move(info));
    return catalogue().back();
}

const OracleInfo& find_oracle_info(const std::string& name) {
    std::string valid;
    for (const OracleInfo& o : oracle_catalogue()) {
        if (o.name == name) {
            return o;
        }
        valid += (valid.empty() ? "" : ", ") + o.name;
    }
    throw InputError("oracle '" + name + "': expected one of " + valid);
}

namespace {

std::string short_number(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

} // namespace

void validate_thickness(const OracleInfo& oracle, const std::vector<double>& thickness) {
    if (!oracle.takes_thickness) {
        if (!thickness.empty()) {
            throw InputError("--thickness: the " + oracle.name +
                             " oracle takes no thickness (thick, backface and two-layer do)");
        }
        return;
    }
    if (thickness.empty() || thickness.size() > kMaxOracleVariants) {
        throw InputError("--thickness: the " + oracle.name + " oracle needs 1 to " +
                         std::to_string(kMaxOracleVariants) + " thicknesses (in units of R)");
    }
    for (double t : thickness) {
        if (!std::isfinite(t) || t <= 0) {
            throw InputError("--thickness " + short_number(t) +
                             ": expected a finite thickness > 0, in units of the AO radius");
        }
    }
}

std::string oracle_label(const std::string& oracle, double thickness) {
    return thickness > 0 ? oracle + "-" + short_number(thickness) : oracle;
}

std::string oracle_row_method(const std::string& label) {
    return "oracle-" + label;
}

bool is_oracle_row_method(const std::string& method) {
    return method.rfind("oracle-", 0) == 0;
}

const OracleInfo* oracle_of_row_method(const std::string& method) {
    for (const OracleInfo& o : oracle_catalogue()) {
        const std::string own = oracle_row_method(o.name);
        if (method == own || (o.takes_thickness && method.rfind(own + "-", 0) == 0)) {
            return &o;
        }
    }
    return nullptr;
}

} // namespace ssao
