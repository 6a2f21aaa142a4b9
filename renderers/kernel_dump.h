// The tangent-space kernel directions (+z = n) a method draws for one seed,
// for every sample of every cell of its 4x4 tile, written by a compute
// shader from the method's own GLSL, so that tests check the directions the
// pass really uses. Needs a current context and a method that defines
// kernel_direction (the hemisphere-kernel family).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderers/ssao/registry.h"

namespace ssao {

class KernelDump {
  public:
    KernelDump(const SsaoMethod& method, int samples,
               const std::map<std::string, std::string>& params = {});
    ~KernelDump();
    KernelDump(const KernelDump&) = delete;
    KernelDump& operator=(const KernelDump&) = delete;

    int count() const { return count_; } // samples per cell
    // 16 * count() directions, cell-major.
    std::vector<glm::vec3> directions(std::uint32_t seed) const;

  private:
    struct Impl;
    Impl* impl_;
    int count_;
};

} // namespace ssao
