#include "harness/accept/manifest.h"

#include <openssl/evp.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "harness/core/error.h"
#include "harness/core/fields.h"
#include "harness/core/paths.h"
#include "harness/core/printf_text.h"
#include "harness/core/renderer_key.h"

namespace gooch::accept {

namespace fs = std::filesystem;

namespace {

// A feed_fields sink (harness/core/fields.h) over OpenSSL's SHA-256.
class Sha256Sink {
 public:
  Sha256Sink() : ctx_(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1) {
      throw Error(ExitCode::internal, "OpenSSL: EVP_DigestInit_ex(SHA-256) failed");
    }
  }
  void bytes(const void* data, std::size_t size) {
    if (EVP_DigestUpdate(ctx_.get(), data, size) != 1) throw Error(ExitCode::internal, "OpenSSL: EVP_DigestUpdate failed");
  }
  std::string hex() {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    if (EVP_DigestFinal_ex(ctx_.get(), digest, &n) != 1) throw Error(ExitCode::internal, "OpenSSL: EVP_DigestFinal_ex failed");
    std::string out;
    for (unsigned int i = 0; i < n; ++i) out += printf_text("%02x", digest[i]);
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx_;
};

fs::path relative_to(const fs::path& p, const fs::path& dir) {
  if (p.empty()) return p;
  return p.lexically_normal().lexically_relative(dir.lexically_normal());
}

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  Sha256Sink sink;
  sink.bytes(bytes.data(), bytes.size());
  return sink.hex();
}

std::string spec_hash(const suite::CaseSpec& spec, const fs::path& suite_dir) {
  suite::CaseSpec s = spec;
  s.name.clear();
  s.caption.clear();
  s.reference.clear();
  s.tolerance = {};
  s.truth_tolerance = {};
  s.tolerance_for.clear();
  s.unsupported = suite::UnsupportedPolicy::error;
  s.model.file = relative_to(s.model.file, suite_dir);
  if (s.shader) {
    s.shader->where.clear();  // where the table stands in the file, not what it draws
    s.shader->vertex = relative_to(s.shader->vertex, suite_dir);
    s.shader->fragment = relative_to(s.shader->fragment, suite_dir);
    for (fs::path& d : s.shader->include_dirs) d = relative_to(d, suite_dir);
  }
  Sha256Sink sink;
  feed_fields(sink, s);
  if (!spec.model.file.empty()) {
    // The mesh's bytes: an edited mesh file renders another image. One that
    // cannot be read hashes as such (bless --from then refuses the case).
    std::string mesh;
    try {
      mesh = read_input_file(spec.model.file, kMaxMeshFileBytes, "mesh");
    } catch (const Error& e) {
      mesh = std::string("unreadable: ") + e.what();
    }
    detail::feed_text(sink, mesh);
  }
  return sink.hex();
}

std::string suite_hash(const suite::Suite& suite) {
  Sha256Sink sink;
  detail::feed_text(sink, suite.name);
  for (const suite::CaseSpec& c : suite.cases) detail::feed_text(sink, c.name);
  return sink.hex();
}

bool acceptable_status(Status s) {
  return s == Status::warn || s == Status::flaky || s == Status::fail || s == Status::missing_reference;
}

report::CaseManifest case_manifest(const suite::Suite& suite, const suite::CaseSpec& original, const std::string& key,
                                   bool reduced_samples, const std::string& suite_hash) {
  report::CaseManifest m;
  const fs::path target = key.empty() ? original.reference : keyed_reference(original.reference, key);
  m.baseline = relative_to(target, suite.dir).generic_string();
  m.renderer_key = key;
  m.suite_hash = suite_hash;
  m.tool_version = GOOCH_VERSION;
  m.reduced_samples = reduced_samples;
  return m;
}

WriteOptions exact_write_options(const suite::CaseSpec& spec, const std::string& extension) {
  WriteOptions w;
  const bool float_target = spec.color_format != scene::ColorFormat::rgba8;
  if (extension == ".png") {
    w.depth = float_target ? PixelDepth::u16 : PixelDepth::u8;
  } else {
    w.depth = spec.color_format == scene::ColorFormat::rgba16f ? PixelDepth::f16 : PixelDepth::f32;
  }
  return w;
}

std::string candidate_name(const suite::CaseSpec& spec) {
  return file_stem(spec.name) + ".actual" + spec.reference.extension().string();
}

std::string write_candidate(const suite::CaseSpec& spec, const ImageF& actual, const fs::path& out_dir,
                            const std::map<std::string, std::string>& metadata, DurableBatch* batch,
                            report::CaseManifest& manifest) {
  const std::string relative = "images/" + candidate_name(spec);
  const fs::path path = out_dir / relative;
  WriteOptions w = exact_write_options(spec, spec.reference.extension().string());
  w.metadata = metadata;
  const std::string bytes = encode_image(path.string(), actual, w);
  manifest.actual = relative;
  manifest.actual_sha256 = sha256_hex(bytes);
  write_file_atomically(path, bytes, batch);
  return relative;
}

std::string image_renderer_key(const fs::path& images_dir, const std::string& case_name) {
  const fs::path path = output_file(images_dir, case_name, ".provenance.json");
  if (!input_exists(path)) return "";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_input_file(path, kMaxSuiteFileBytes, "image provenance"));
  } catch (const nlohmann::json::exception& e) {
    throw Error(ExitCode::input, path.string() + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("renderer_key")) return "";
  if (!j["renderer_key"].is_string()) {
    throw Error(ExitCode::input, path.string() + ": renderer_key: expected a string, got " + j["renderer_key"].dump());
  }
  const std::string key = j["renderer_key"].get<std::string>();
  if (key.empty()) return "";
  if (const std::string why = key_problem(key); !why.empty()) {
    throw Error(ExitCode::input, path.string() + ": renderer_key: " + why);
  }
  return key;
}

}  // namespace gooch::accept
