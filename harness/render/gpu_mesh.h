#pragma once
// A mesh uploaded once: vertex array with positions (location 0) and normals
// (location 1), and an index buffer.

#include "harness/gl/gl.h"
#include "harness/gl/gl_object.h"
#include "models/mesh.h"

namespace gooch::render {

class GpuMesh {
 public:
  // The vertex array and buffers are owned from their creation: a failed
  // upload (GL_OUT_OF_MEMORY) leaks nothing. Move-only.
  explicit GpuMesh(const models::Mesh& mesh);

  void draw() const;
  GLsizei index_count() const { return count_; }

 private:
  gl::VertexArray vao_;
  gl::Buffer positions_, normals_, indices_;
  GLsizei count_ = 0;
};

}  // namespace gooch::render
