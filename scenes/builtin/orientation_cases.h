// The orientation suite: an unoccluded plane and a 90-degree corner under
// cameras that look up, level, down, grazing and rolled, with the surface at
// the image's centre, edges and corners. They belong to the tests (group
// "orientation"), not to the default workload.
#pragma once

#include <vector>

#include "scenes/builtin/builtin_scenes.h"

namespace ssao {

std::vector<BuiltinScene> orientation_scenes();

} // namespace ssao
