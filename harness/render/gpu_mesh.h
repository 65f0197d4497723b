#pragma once
// A mesh uploaded once: vertex array with positions (location 0) and normals
// (location 1), and an index buffer.

#include <map>
#include <utility>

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
  // Draws with the positions and normals at these attribute locations (a
  // user's program may fix its own with layout(location)); -1 leaves one
  // out. Locations 0 and 1 use the mesh's own vertex array.
  void draw_at(GLint position_location, GLint normal_location) const;

 private:
  gl::VertexArray vao_;
  mutable std::map<std::pair<GLint, GLint>, gl::VertexArray> other_layouts_;
  gl::Buffer positions_, normals_, indices_;
  GLsizei count_ = 0;
};

}  // namespace gooch::render
