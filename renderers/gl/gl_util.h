// Small RAII owners for GL objects and helpers for shader programs, float
// textures and framebuffers. Requires a current GL 4.5 context.
#pragma once

#include <string>
#include <vector>

#include <glad/gl.h>

namespace ssao::gl {

// Owns one GL name; `destroy` is the matching glDelete* for one object.
template <void (*destroy)(GLuint)> class Handle {
  public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    ~Handle() {
        if (id_) {
            destroy(id_);
        }
    }
    Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = 0; }
    Handle& operator=(Handle&& o) noexcept {
        std::swap(id_, o.id_);
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    GLuint id() const { return id_; }

  private:
    GLuint id_ = 0;
};

void delete_program(GLuint id);
void delete_texture(GLuint id);
void delete_buffer(GLuint id);
void delete_framebuffer(GLuint id);
void delete_vertex_array(GLuint id);
void delete_query(GLuint id);

using Program = Handle<delete_program>;
using Texture = Handle<delete_texture>;
using Buffer = Handle<delete_buffer>;
using Framebuffer = Handle<delete_framebuffer>;
using VertexArray = Handle<delete_vertex_array>;
using Query = Handle<delete_query>;

// Compiles and links; throws std::runtime_error with the info log and the
// numbered source of the failing stage.
Program link_program(const std::string& vertex_source, const std::string& fragment_source);
Program link_compute_program(const std::string& compute_source);

Texture make_texture(GLenum internal_format, int width, int height);
Buffer make_buffer(const void* data, std::size_t bytes, GLbitfield flags = 0);
// A framebuffer with the given colour attachments (and optional depth).
Framebuffer make_framebuffer(const std::vector<GLuint>& colour, GLuint depth = 0);

// Reads `components` floats per texel of level 0, rows flipped so that row 0
// is the image's top (GL's row 0 is its bottom).
std::vector<float> read_texture(GLuint texture, int width, int height, int components);

// Throws std::runtime_error naming `what` when glGetError reports an error.
void check(const char* what);

} // namespace ssao::gl
