// The built-in procedural scenes: no files needed, each with its own default
// card. They are the analytic scenes of the tests and the default workload.
#pragma once

#include <string>
#include <vector>

#include "scene.h"

namespace ssao {

struct BuiltinScene {
    std::string name;
    std::string card_json; // the default card, parsed like any card file
    void (*generate)(Scene&);
};

const std::vector<BuiltinScene>& builtin_scenes();
const BuiltinScene* find_builtin_scene(const std::string& name);

} // namespace ssao
