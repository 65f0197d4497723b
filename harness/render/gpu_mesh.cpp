#include "harness/render/gpu_mesh.h"

#include "harness/core/error.h"

namespace gooch::render {

using namespace gooch::gl;

GpuMesh::GpuMesh(const models::Mesh& mesh) : count_(GLsizei(mesh.indices.size())) {
  if (mesh.normals.size() != mesh.positions.size()) {
    throw Error(ExitCode::internal, mesh.name + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                                        std::to_string(mesh.positions.size()) + " positions");
  }
  vao_ = gl::VertexArray::create();
  glBindVertexArray(vao_.id());
  const auto upload = [](gl::Buffer& buffer, GLenum target, const void* data, size_t bytes) {
    buffer = gl::Buffer::create();
    glBindBuffer(target, buffer.id());
    glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
  };
  upload(positions_, GL_ARRAY_BUFFER, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  upload(normals_, GL_ARRAY_BUFFER, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  upload(indices_, GL_ELEMENT_ARRAY_BUFFER, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  glBindVertexArray(0);
  check_errors(("uploading mesh " + mesh.name).c_str());
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_.id());
  glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace gooch::render

namespace gooch::render {

void GpuMesh::draw_at(GLint position_location, GLint normal_location) const {
  if (position_location == 0 && normal_location == 1) {
    draw();
    return;
  }
  auto it = other_layouts_.find({position_location, normal_location});
  if (it == other_layouts_.end()) {
    gl::VertexArray vao = gl::VertexArray::create();
    glBindVertexArray(vao.id());
    const auto attach = [](const gl::Buffer& buffer, GLint location) {
      if (location < 0) return;
      glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
      glEnableVertexAttribArray(GLuint(location));
      glVertexAttribPointer(GLuint(location), 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    };
    attach(positions_, position_location);
    attach(normals_, normal_location);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
    glBindVertexArray(0);
    gl::check_errors("a vertex array for a user program's attribute locations");
    it = other_layouts_.emplace(std::pair(position_location, normal_location), std::move(vao)).first;
  }
  glBindVertexArray(it->second.id());
  glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace gooch::render
