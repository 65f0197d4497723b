#include "harness/runner/case_hash.h"

#include <xxhash.h>

#include <cstdio>
#include <new>
#include <vector>

#include "harness/core/files.h"
#include "harness/render/shader_source.h"
#include "lighting/models.h"

namespace gooch::runner {

Xxh3Sink::Xxh3Sink() : state_(XXH3_createState()) {
  if (!state_) throw std::bad_alloc();
  XXH3_64bits_reset(static_cast<XXH3_state_t*>(state_));
}
Xxh3Sink::~Xxh3Sink() { XXH3_freeState(static_cast<XXH3_state_t*>(state_)); }
void Xxh3Sink::bytes(const void* data, std::size_t size) {
  XXH3_64bits_update(static_cast<XXH3_state_t*>(state_), data, size);
}
std::string Xxh3Sink::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(XXH3_64bits_digest(static_cast<XXH3_state_t*>(state_))));
  return buf;
}

std::string hash_inputs(const CaseInputs& in) { return hash_fields(in); }

CaseInputs case_inputs(const suite::CaseSpec& spec, const models::Mesh& mesh, const gl::ContextInfo& info) {
  CaseInputs in;
  in.spec = spec;
  in.spec.name.clear();
  in.spec.caption.clear();
  in.spec.reference.clear();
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
  Xxh3Sink h;
  h.bytes(bytes.data(), bytes.size());
  return h.hex();
}

}  // namespace gooch::runner
