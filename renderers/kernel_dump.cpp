#include "renderers/kernel_dump.h"

#include <algorithm>
#include <cmath>

#include "renderers/gl/gl_util.h"
#include "renderers/shader_library.h"

namespace ssao {

struct KernelDump::Impl {
    gl::Program program;
    gl::Buffer output;
};

KernelDump::KernelDump(const SsaoMethod& method, int samples,
                       const std::map<std::string, std::string>& params)
    : impl_(new Impl),
      count_(method.layout(samples, resolve_params(method, samples, params)).kernel_directions()) {
    const std::map<std::string, std::string> resolved = resolve_params(method, samples, params);
    impl_->program = gl::link_compute_program(kernel_dump_source(method, resolved));
    const SampleLayout layout = method.layout(samples, resolved);
    const GLuint p = impl_->program.id();
    set_param_uniforms(p, method, resolved);
    set_layout_uniforms(p, layout, samples);
    glProgramUniform1i(p, glGetUniformLocation(p, "u_count"), count_);
    impl_->output =
        gl::make_buffer(nullptr, 16u * static_cast<std::size_t>(count_) * sizeof(glm::vec4));
}

KernelDump::~KernelDump() {
    delete impl_;
}

std::vector<glm::vec3> KernelDump::directions(std::uint32_t seed) const {
    const GLuint p = impl_->program.id();
    glProgramUniform1ui(p, glGetUniformLocation(p, "u_seed"), seed);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, impl_->output.id());
    glUseProgram(p);
    const int invocations = 16 * count_;
    glDispatchCompute(static_cast<GLuint>((invocations + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> raw(static_cast<std::size_t>(invocations));
    glGetNamedBufferSubData(impl_->output.id(), 0,
                            static_cast<GLsizeiptr>(raw.size() * sizeof(glm::vec4)), raw.data());
    gl::check("kernel dump");
    std::vector<glm::vec3> out(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        out[i] = glm::vec3(raw[i]);
    }
    return out;
}

} // namespace ssao
