// The scene on the GPU: indexed triangles with per-vertex shading normals
// (and uvs where a material is masked), a per-triangle buffer of geometric
// normals and material ids (read with gl_PrimitiveID), materials and alpha
// masks. Positions are uploaded per view relative to the eye, subtracted in
// double, so that geometry far from the origin keeps float precision.
#pragma once

#include "renderers/gl/gl_util.h"
#include "scenes/scene.h"

namespace ssao {

class GpuScene {
  public:
    explicit GpuScene(const Scene& scene);
    void set_eye(const glm::dvec3& eye);
    void bind_buffers() const; // SSBO bindings 0-2 of gbuffer.frag.glsl
    void draw() const;

  private:
    const Scene& scene_;
    gl::VertexArray vao_;
    gl::Buffer positions_;
    gl::Buffer normals_;
    gl::Buffer uvs_;
    gl::Buffer indices_;
    gl::Buffer triangles_;
    gl::Buffer materials_;
    gl::Buffer masks_;
};

} // namespace ssao
