// One OpenGL context for a test binary's suites, made on first use; null
// where none can be made (the tests that need it skip).
#pragma once

#include <memory>

#include "renderers/gl/gl_context.h"

namespace ssao::test {

inline GLContext* gl_context() {
    static const std::unique_ptr<GLContext> ctx = []() -> std::unique_ptr<GLContext> {
        try {
            return GLContext::create(GLBackend::Auto);
        } catch (const std::exception&) {
            return nullptr;
        }
    }();
    return ctx.get();
}

} // namespace ssao::test
