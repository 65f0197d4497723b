#pragma once
// Content hashes for `gooch check --incremental`: a case is skipped when the
// hash of everything its image depends on, and the bytes of its reference,
// are what they were when it last passed.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/core/fields.h"
#include "harness/gl/context.h"
#include "harness/suite/case_spec.h"
#include "models/mesh.h"

namespace gooch::runner {

// XXH3 (64-bit) over what is fed to it, as 16 hex digits: the sink of
// feed_fields (harness/core/fields.h) for every content hash gooch keeps.
class Xxh3Sink {
 public:
  Xxh3Sink();
  ~Xxh3Sink();
  Xxh3Sink(const Xxh3Sink&) = delete;
  Xxh3Sink& operator=(const Xxh3Sink&) = delete;
  void bytes(const void* data, std::size_t size);
  std::string hex() const;

 private:
  void* state_;  // XXH3_state_t, kept out of this header
};

// The hash of every field of `value`, through its visit() (harness/core/fields.h).
template <typename T>
std::string hash_fields(const T& value) {
  Xxh3Sink sink;
  feed_fields(sink, value);
  return sink.hex();
}

// Everything a render depends on, each a field of visit(), so that a test can
// change each in turn and a field added here is hashed.
struct CaseInputs {
  // The case, less what does not change its image: its name and caption,
  // and the reference's path (the reference's bytes are hashed apart,
  // file_hash). Its tolerances stay: a case that passed under a looser one
  // is checked again.
  suite::CaseSpec spec;
  const models::Mesh* mesh = nullptr;       // positions, normals, indices
  std::vector<std::string> shader_sources;  // every shader text the case's programs may use
  std::string renderer, driver;             // GL_RENDERER, GL_VERSION (holds Mesa's version)
  std::string tool_version = GOOCH_VERSION;

  template <typename F>
  void visit(F&& f) const {
    f("spec", spec);
    f("mesh", mesh);
    f("shader_sources", shader_sources);
    f("renderer", renderer);
    f("driver", driver);
    f("tool_version", tool_version);
  }
};

// hash_fields(inputs).
std::string hash_inputs(const CaseInputs& inputs);

// The inputs of a case on this context: the case, its mesh, and the embedded
// shaders it can use (the shared ones and its own lighting model's, not the
// other models' files).
CaseInputs case_inputs(const suite::CaseSpec& spec, const models::Mesh& mesh, const gl::ContextInfo& info);

// Hash of a file's bytes; "" when it does not exist.
std::string file_hash(const std::filesystem::path& path);

}  // namespace gooch::runner
