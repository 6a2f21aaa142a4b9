// The hard-case suite: built-in procedural scenes that each stress one
// failure mode of SSAO or of the harness's own numbers (scenes/README.md
// lists what each tests). Their cards are built in like the others'.
#pragma once

#include <vector>

#include "scenes/builtin/builtin_scenes.h"

namespace ssao {

std::vector<BuiltinScene> hard_case_scenes();

} // namespace ssao
