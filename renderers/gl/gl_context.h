// A headless OpenGL 4.5 core context: EGL first (the device platform, which
// finds an NVIDIA GPU where there is one, then Mesa's surfaceless platform),
// OSMesa as fallback. Libraries are loaded at run time, so a machine without
// one of them still runs with the others; with none, the error lists what
// was tried and why each failed.
#pragma once

#include <memory>
#include <string>

namespace ssao {

enum class GLBackend { Auto, EGL, OSMesa };

// "auto", "egl" or "osmesa"; InputError otherwise.
GLBackend parse_gl_backend(const std::string& name);

class GLContext {
  public:
    static std::unique_ptr<GLContext> create(GLBackend backend);
    virtual ~GLContext() = default;

    const std::string& renderer() const { return renderer_; } // GL_RENDERER
    const std::string& version() const { return version_; }   // GL_VERSION
    const std::string& platform() const { return platform_; } // how it was created
    // Mesa's llvmpipe reports per-tile GL_TIME_ELAPSED: time with a wall
    // clock after glFinish there.
    bool timer_queries_trustworthy() const;

  protected:
    void describe(const std::string& platform); // after the context is current and loaded

  private:
    std::string renderer_;
    std::string version_;
    std::string platform_;
};

} // namespace ssao
