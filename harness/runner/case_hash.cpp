#include "harness/runner/case_hash.h"

#include <xxhash.h>

#include <cstdio>
#include <vector>

#include "harness/core/files.h"

#include "harness/render/shader_source.h"
#include "lighting/models.h"

namespace gooch::runner {

namespace {

class Hasher {
 public:
  Hasher() : state_(XXH3_createState()) { XXH3_64bits_reset(state_); }
  ~Hasher() { XXH3_freeState(state_); }
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;
  void bytes(const void* data, size_t n) { XXH3_64bits_update(state_, data, n); }
  // Length-prefixed, so that ("ab","c") and ("a","bc") differ.
  void text(const std::string& s) {
    const std::uint64_t n = s.size();
    bytes(&n, sizeof n);
    bytes(s.data(), s.size());
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(XXH3_64bits_digest(state_)));
    return buf;
  }

 private:
  XXH3_state_t* state_;
};

}  // namespace

std::string hash_inputs(const CaseInputs& in) {
  Hasher h;
  for (const auto& [k, v] : in.parameters) {
    h.text(k);
    h.text(v);
  }
  if (in.mesh) {
    h.bytes(in.mesh->positions.data(), in.mesh->positions.size() * sizeof(glm::vec3));
    h.bytes(in.mesh->normals.data(), in.mesh->normals.size() * sizeof(glm::vec3));
    h.bytes(in.mesh->indices.data(), in.mesh->indices.size() * sizeof(std::uint32_t));
  }
  for (const std::string& s : in.shader_sources) h.text(s);
  h.text(in.renderer);
  h.text(in.driver);
  h.text(in.tool_version);
  return h.hex();
}

CaseInputs case_inputs(const suite::CaseSpec& spec, const models::Mesh& mesh, const gl::ContextInfo& info) {
  CaseInputs in;
  in.parameters = spec.describe();
  // The tolerance stays in: a case that passed under a looser one is checked again.
  in.parameters.erase("reference");  // the path; its bytes are hashed separately (file_hash)
  in.mesh = &mesh;
  const std::string own = std::string(lighting::model_info(spec.lighting).glsl_file);
  for (const render::EmbeddedShader& s : render::embedded_shader_table()) {
    bool other_model = false;
    for (const lighting::ModelInfo& m : lighting::model_list()) {
      other_model = other_model || (s.path == m.glsl_file && m.glsl_file != own);
    }
    if (!other_model) in.shader_sources.emplace_back(s.text);
  }
  in.renderer = info.gl_renderer;
  in.driver = info.gl_version;
  return in;
}

std::string file_hash(const std::filesystem::path& path) {
  if (!input_exists(path)) return "";
  const std::string bytes = read_input_file(path, kMaxImageFileBytes, "reference image");
  Hasher h;
  h.bytes(bytes.data(), bytes.size());
  return h.hex();
}

}  // namespace gooch::runner
