#include "renderers/gpu_scene.h"

namespace ssao {

namespace {

struct GpuMaterial {
    glm::vec4 base_color;
    glm::vec4 mask; // offset, width, height, 255 * cutoff; w < 0: none
};

gl::Buffer triangle_buffer(const Scene& s) {
    std::vector<glm::vec4> tri(s.triangles.size());
    for (std::size_t t = 0; t < tri.size(); ++t) {
        const glm::uvec3& i = s.triangles[t];
        const glm::dvec3 n = glm::normalize(
            glm::cross(s.positions[i.y] - s.positions[i.x], s.positions[i.z] - s.positions[i.x]));
        tri[t] = glm::vec4(glm::vec3(n), static_cast<float>(s.triangle_materials[t]));
    }
    return gl::make_buffer(tri.data(), tri.size() * sizeof(glm::vec4));
}

void material_buffers(const Scene& s, gl::Buffer& materials, gl::Buffer& masks) {
    std::vector<GpuMaterial> mats;
    std::vector<std::uint8_t> bytes;
    for (const Material& m : s.materials) {
        GpuMaterial g{glm::vec4(m.base_color, 1.0f), glm::vec4(0, 0, 0, -1)};
        if (m.alpha_mask) {
            g.mask =
                glm::vec4(static_cast<float>(bytes.size()), static_cast<float>(m.alpha_mask->width),
                          static_cast<float>(m.alpha_mask->height), 255.0f * m.alpha_mask->cutoff);
            bytes.insert(bytes.end(), m.alpha_mask->alpha.begin(), m.alpha_mask->alpha.end());
        }
        mats.push_back(g);
    }
    bytes.resize((bytes.size() + 3) / 4 * 4);
    materials = gl::make_buffer(mats.data(), mats.size() * sizeof(GpuMaterial));
    masks = gl::make_buffer(bytes.data(), bytes.size());
}

} // namespace

GpuScene::GpuScene(const Scene& scene) : scene_(scene) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    vao_ = gl::VertexArray(vao);
    positions_ = gl::make_buffer(nullptr, scene.positions.size() * sizeof(glm::vec3),
                                 GL_DYNAMIC_STORAGE_BIT);
    normals_ = gl::make_buffer(scene.normals.data(), scene.normals.size() * sizeof(glm::vec3));
    std::vector<glm::vec2> uvs = scene.uvs;
    uvs.resize(scene.positions.size(), glm::vec2(0.0f));
    uvs_ = gl::make_buffer(uvs.data(), uvs.size() * sizeof(glm::vec2));
    indices_ = gl::make_buffer(scene.triangles.data(), scene.triangles.size() * sizeof(glm::uvec3));
    triangles_ = triangle_buffer(scene);
    material_buffers(scene, materials_, masks_);
    const GLuint buffers[3] = {positions_.id(), normals_.id(), uvs_.id()};
    const GLsizei sizes[3] = {sizeof(glm::vec3), sizeof(glm::vec3), sizeof(glm::vec2)};
    for (GLuint a = 0; a < 3; ++a) {
        glVertexArrayVertexBuffer(vao, a, buffers[a], 0, sizes[a]);
        glVertexArrayAttribFormat(vao, a, a == 2 ? 2 : 3, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(vao, a, a);
        glEnableVertexArrayAttrib(vao, a);
    }
    glVertexArrayElementBuffer(vao, indices_.id());
    gl::check("scene upload");
}

void GpuScene::set_eye(const glm::dvec3& eye) {
    std::vector<glm::vec3> relative(scene_.positions.size());
    for (std::size_t i = 0; i < relative.size(); ++i) {
        relative[i] = glm::vec3(scene_.positions[i] - eye);
    }
    glNamedBufferSubData(positions_.id(), 0,
                         static_cast<GLsizeiptr>(relative.size() * sizeof(glm::vec3)),
                         relative.data());
}

void GpuScene::bind_buffers() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, triangles_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, materials_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, masks_.id());
}

void GpuScene::draw() const {
    glBindVertexArray(vao_.id());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * scene_.triangles.size()), GL_UNSIGNED_INT,
                   nullptr);
}

} // namespace ssao
