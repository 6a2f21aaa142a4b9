// Facts about the machine and libraries that every output records.
#pragma once

#include <string>

namespace ssao {

std::string cpu_model();           // from /proc/cpuinfo
std::string cpu_instruction_set(); // the widest SIMD level the CPU offers
std::string embree_version();      // the linked Embree library's version
std::string code_version();        // git describe of the build

} // namespace ssao
