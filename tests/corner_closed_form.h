// Closed forms of the 90-degree corner: a point on one plane at distance d
// from the crease sees the other plane within the AO radius R along a ray
// at polar angle theta (from its normal) and azimuth phi when cos(phi) <= -a,
// a = d / (R sin theta), at distance t = d / (sin(theta) |cos(phi)|). The
// inner integral over phi is closed: 2 acos(a) for visibility, and
// 2 acos(a) - 2 a sqrt(1 - a^2) for the falloff W(t) = 1 - t^2 / R^2 (the
// reference's obscurance); the outer one over theta is a midpoint rule.
#pragma once

#include <cmath>
#include <string>

namespace ssao::test {

// The reference channel's value at distance d from the crease: AO,
// AO_uniform, obscurance or obscurance_uniform (reference/ao_reference.h).
inline double corner_closed_form(const std::string& channel, double d, double radius) {
    const bool cosine = channel == "AO" || channel == "obscurance";
    const bool falloff = channel == "obscurance" || channel == "obscurance_uniform";
    const int steps = 20000;
    double occlusion = 0;
    for (int k = 0; k < steps; ++k) {
        const double theta = (k + 0.5) / steps * M_PI / 2;
        const double a = d / (radius * std::sin(theta));
        if (a >= 1) {
            continue;
        }
        const double weight =
            cosine ? std::cos(theta) * std::sin(theta) / M_PI : std::sin(theta) / (2 * M_PI);
        const double azimuths = 2 * std::acos(a) - (falloff ? 2 * a * std::sqrt(1 - a * a) : 0.0);
        occlusion += weight * azimuths;
    }
    return 1 - occlusion * (M_PI / 2) / steps;
}

} // namespace ssao::test
