// The built-in procedural scenes: no files needed, each with its own default
// card. They are the analytic scenes of the tests and the default workload.
#pragma once

#include <string>
#include <vector>

#include "scenes/scene.h"

namespace ssao {

struct BuiltinScene {
    std::string name;
    std::string card_json; // the default card, parsed like any card file
    void (*generate)(Scene&);
    // "analytic", "hard" (the hard-case suite) or "orientation" (the
    // orientation suite, for the tests only).
    std::string group;
};

// Every built-in scene, in the listing's order.
const std::vector<BuiltinScene>& builtin_scenes();
// The built-ins of the default workload (run.sh, reproduce): every group but
// the tests' own.
std::vector<const BuiltinScene*> workload_builtin_scenes();
const BuiltinScene* find_builtin_scene(const std::string& name);

} // namespace ssao
