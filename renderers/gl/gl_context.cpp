#include "renderers/gl/gl_context.h"

#include <stdexcept>
#include <vector>

#include <dlfcn.h>
#include <glad/egl.h>
#include <glad/gl.h>

#include "common/error.h"

namespace ssao {

GLBackend parse_gl_backend(const std::string& name) {
    if (name == "auto") {
        return GLBackend::Auto;
    }
    if (name == "egl") {
        return GLBackend::EGL;
    }
    if (name == "osmesa") {
        return GLBackend::OSMesa;
    }
    throw InputError("--gl " + name + ": expected auto, egl or osmesa");
}

void GLContext::describe(const std::string& platform) {
    platform_ = platform;
    renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

bool GLContext::timer_queries_trustworthy() const {
    return renderer_.find("llvmpipe") == std::string::npos &&
           renderer_.find("softpipe") == std::string::npos;
}

namespace {

bool load_gl(GLADloadfunc load, std::string& why) {
    const int version = gladLoadGL(load);
    if (!version) {
        why = "cannot load GL functions";
        return false;
    }
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45) {
        why = "GL " + std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
              std::to_string(GLAD_VERSION_MINOR(version)) + " < 4.5";
        return false;
    }
    return true;
}

class EglContext : public GLContext {
  public:
    ~EglContext() override {
        if (display_ != EGL_NO_DISPLAY) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context_ != EGL_NO_CONTEXT) {
                eglDestroyContext(display_, context_);
            }
            eglTerminate(display_);
        }
    }

    // Tries the device platform's devices in order, then surfaceless.
    static std::unique_ptr<GLContext> create(std::string& tried) {
        if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) {
            tried += "  EGL: libEGL.so.1 not found or unusable\n";
            return nullptr;
        }
        if (GLAD_EGL_EXT_device_enumeration && GLAD_EGL_EXT_platform_device) {
            EGLDeviceEXT devices[16];
            EGLint count = 0;
            eglQueryDevicesEXT(16, devices, &count);
            for (EGLint i = 0; i < count; ++i) {
                auto ctx = std::make_unique<EglContext>();
                const std::string name = "EGL device " + std::to_string(i);
                if (ctx->init(
                        eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                        name, tried)) {
                    return ctx;
                }
            }
            if (count == 0) {
                tried += "  EGL device platform: no devices\n";
            }
        } else {
            tried += "  EGL device platform: not offered\n";
        }
        if (GLAD_EGL_MESA_platform_surfaceless) {
            auto ctx = std::make_unique<EglContext>();
            if (ctx->init(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA,
                                                   EGL_DEFAULT_DISPLAY, nullptr),
                          "EGL surfaceless", tried)) {
                return ctx;
            }
        } else {
            tried += "  EGL surfaceless platform: not offered\n";
        }
        return nullptr;
    }

  private:
    bool init(EGLDisplay display, const std::string& name, std::string& tried) {
        auto fail = [&](const std::string& why) {
            tried += "  " + name + ": " + why + "\n";
            return false;
        };
        if (display == EGL_NO_DISPLAY) {
            return fail("no display");
        }
        EGLint major = 0;
        EGLint minor = 0;
        if (!eglInitialize(display, &major, &minor)) {
            return fail("eglInitialize failed");
        }
        display_ = display;
        gladLoaderLoadEGL(display); // the display's extensions
        if (!eglBindAPI(EGL_OPENGL_API)) {
            return fail("no desktop OpenGL API");
        }
        const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configs = 0;
        if (!eglChooseConfig(display, config_attribs, &config, 1, &configs) || configs < 1) {
            config = nullptr; // EGL_KHR_no_config_context
        }
        const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                          4,
                                          EGL_CONTEXT_MINOR_VERSION,
                                          5,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                          EGL_NONE};
        context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
        if (context_ == EGL_NO_CONTEXT) {
            return fail("cannot create a GL 4.5 core context");
        }
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            return fail("cannot make a surfaceless context current");
        }
        std::string why;
        if (!load_gl(reinterpret_cast<GLADloadfunc>(eglGetProcAddress), why)) {
            return fail(why);
        }
        describe(name);
        return true;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

// OSMesa through dlopen; the constants are those of GL/osmesa.h.
class OsmesaContext : public GLContext {
  public:
    using CreateFn = void* (*)(const int*, void*);
    using MakeCurrentFn = unsigned char (*)(void*, void*, unsigned, int, int);
    using DestroyFn = void (*)(void*);
    using ProcFn = GLADapiproc (*)(const char*);

    ~OsmesaContext() override {
        if (context_) {
            destroy_(context_);
        }
        if (library_) {
            dlclose(library_);
        }
    }

    static std::unique_ptr<GLContext> create(std::string& tried) {
        auto ctx = std::make_unique<OsmesaContext>();
        for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
            if ((ctx->library_ = dlopen(name, RTLD_NOW | RTLD_LOCAL))) {
                break;
            }
        }
        if (!ctx->library_) {
            tried += "  OSMesa: libOSMesa.so not found\n";
            return nullptr;
        }
        auto create_fn =
            reinterpret_cast<CreateFn>(dlsym(ctx->library_, "OSMesaCreateContextAttribs"));
        auto current_fn =
            reinterpret_cast<MakeCurrentFn>(dlsym(ctx->library_, "OSMesaMakeCurrent"));
        ctx->destroy_ = reinterpret_cast<DestroyFn>(dlsym(ctx->library_, "OSMesaDestroyContext"));
        proc_ = reinterpret_cast<ProcFn>(dlsym(ctx->library_, "OSMesaGetProcAddress"));
        if (!create_fn || !current_fn || !ctx->destroy_ || !proc_) {
            tried += "  OSMesa: the library lacks OSMesaCreateContextAttribs\n";
            return nullptr;
        }
        const int attribs[] = {0x22 /*FORMAT*/,
                               0x1908 /*RGBA*/,
                               0x30 /*DEPTH_BITS*/,
                               0,
                               0x33 /*PROFILE*/,
                               0x34 /*CORE*/,
                               0x36 /*MAJOR*/,
                               4,
                               0x37 /*MINOR*/,
                               5,
                               0};
        ctx->context_ = create_fn(attribs, nullptr);
        if (!ctx->context_) {
            tried += "  OSMesa: cannot create a GL 4.5 core context\n";
            return nullptr;
        }
        // We render into framebuffer objects; the default buffer is 1x1.
        if (!current_fn(ctx->context_, ctx->pixel_, 0x1401 /*GL_UNSIGNED_BYTE*/, 1, 1)) {
            tried += "  OSMesa: cannot make the context current\n";
            return nullptr;
        }
        std::string why;
        if (!load_gl([](const char* n) { return proc_(n); }, why)) {
            tried += "  OSMesa: " + why + "\n";
            return nullptr;
        }
        ctx->describe("OSMesa");
        return ctx;
    }

  private:
    static inline ProcFn proc_ = nullptr;
    void* library_ = nullptr;
    void* context_ = nullptr;
    DestroyFn destroy_ = nullptr;
    unsigned char pixel_[4] = {};
};

} // namespace

std::unique_ptr<GLContext> GLContext::create(GLBackend backend) {
    std::string tried;
    if (backend != GLBackend::OSMesa) {
        if (auto ctx = EglContext::create(tried)) {
            return ctx;
        }
    }
    if (backend != GLBackend::EGL) {
        if (auto ctx = OsmesaContext::create(tried)) {
            return ctx;
        }
    }
    throw std::runtime_error("no OpenGL 4.5 core context; tried:\n" + tried);
}

} // namespace ssao
