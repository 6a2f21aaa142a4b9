#include "renderers/gl/gl_util.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace ssao::gl {

void delete_program(GLuint id) {
    glDeleteProgram(id);
}
void delete_texture(GLuint id) {
    glDeleteTextures(1, &id);
}
void delete_buffer(GLuint id) {
    glDeleteBuffers(1, &id);
}
void delete_framebuffer(GLuint id) {
    glDeleteFramebuffers(1, &id);
}
void delete_vertex_array(GLuint id) {
    glDeleteVertexArrays(1, &id);
}
void delete_query(GLuint id) {
    glDeleteQueries(1, &id);
}

namespace {

std::string numbered(const std::string& source) {
    std::istringstream in(source);
    std::ostringstream out;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        out << n << ": " << line << "\n";
    }
    return out.str();
}

GLuint compile(GLenum stage, const std::string& source) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw std::runtime_error("GLSL compile error:\n" + log + "\nin:\n" + numbered(source));
    }
    return shader;
}

Program link(const std::vector<GLuint>& shaders) {
    const GLuint program = glCreateProgram();
    for (GLuint s : shaders) {
        glAttachShader(program, s);
    }
    glLinkProgram(program);
    for (GLuint s : shaders) {
        glDeleteShader(s);
    }
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program, length, nullptr, log.data());
        glDeleteProgram(program);
        throw std::runtime_error("GLSL link error:\n" + log);
    }
    return Program(program);
}

} // namespace

Program link_program(const std::string& vertex_source, const std::string& fragment_source) {
    return link(
        {compile(GL_VERTEX_SHADER, vertex_source), compile(GL_FRAGMENT_SHADER, fragment_source)});
}

Program link_compute_program(const std::string& compute_source) {
    return link({compile(GL_COMPUTE_SHADER, compute_source)});
}

Texture make_texture(GLenum internal_format, int width, int height) {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, 1, internal_format, width, height);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    check("texture creation");
    return Texture(id);
}

Buffer make_buffer(const void* data, std::size_t bytes, GLbitfield flags) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    glNamedBufferStorage(id, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 16)), data,
                         flags);
    check("buffer creation");
    return Buffer(id);
}

Framebuffer make_framebuffer(const std::vector<GLuint>& colour, GLuint depth) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    std::vector<GLenum> draw;
    for (std::size_t i = 0; i < colour.size(); ++i) {
        glNamedFramebufferTexture(id, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), colour[i], 0);
        draw.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
    }
    if (depth) {
        glNamedFramebufferTexture(id, GL_DEPTH_ATTACHMENT, depth, 0);
    }
    glNamedFramebufferDrawBuffers(id, static_cast<GLsizei>(draw.size()), draw.data());
    if (glCheckNamedFramebufferStatus(id, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        glDeleteFramebuffers(1, &id);
        throw std::runtime_error("incomplete framebuffer");
    }
    return Framebuffer(id);
}

std::vector<float> read_texture(GLuint texture, int width, int height, int components) {
    const GLenum format = components == 1   ? GL_RED
                          : components == 2 ? GL_RG
                          : components == 3 ? GL_RGB
                                            : GL_RGBA;
    const std::size_t row = static_cast<std::size_t>(width) * components;
    std::vector<float> gl_rows(row * height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(texture, 0, format, GL_FLOAT,
                      static_cast<GLsizei>(gl_rows.size() * sizeof(float)), gl_rows.data());
    check("texture read-back");
    std::vector<float> out(gl_rows.size());
    for (int y = 0; y < height; ++y) {
        std::copy_n(gl_rows.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row), row,
                    out.begin() + static_cast<std::ptrdiff_t>(y * row));
    }
    return out;
}

void check(const char* what) {
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        throw std::runtime_error(std::string("GL error ") + std::to_string(error) + " in " + what);
    }
}

} // namespace ssao::gl
