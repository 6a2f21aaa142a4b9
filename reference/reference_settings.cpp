#include "reference/reference_settings.h"

#include <cmath>
#include <string>

#include "common/error.h"

namespace ssao {

void validate(const ReferenceSettings& s) {
    if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384) {
        throw InputError("resolution " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                         " is out of range (1..16384 each)");
    }
    if (!(s.ao_radius_world > 0) || !std::isfinite(s.ao_radius_world)) {
        throw InputError("AO radius " + std::to_string(s.ao_radius_world) +
                         " must be a positive finite number");
    }
    if (s.batches < 8) {
        throw InputError("batches " + std::to_string(s.batches) +
                         ": at least 8 independently scrambled batches are needed");
    }
    if (s.rays < s.batches) {
        throw InputError("rays " + std::to_string(s.rays) + ": at least one ray per batch (" +
                         std::to_string(s.batches) + ") is needed");
    }
    if (s.rays > (1 << 20)) {
        throw InputError("rays " + std::to_string(s.rays) + ": at most 1048576 per pixel");
    }
}

} // namespace ssao
