// The content hashes of a case (harness/runner/case_hash.h) and of its ground
// truth (case_truth.h) are made from the structs' own fields, through
// visit(): every field changes them, except those that do not change the
// image (and, for the truth, those that only judge it). A field added to a
// struct's visit() is covered here without being named (for_each_field_change).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "harness/core/fields.h"
#include "harness/runner/case_hash.h"
#include "harness/runner/case_truth.h"
#include "lighting/models.h"
#include "tests/support/field_perturbation.h"

namespace gooch::runner {
namespace {

models::Mesh triangle() {
  models::Mesh mesh;
  mesh.name = "triangle";
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2};
  return mesh;
}

gl::ContextInfo llvmpipe() {
  gl::ContextInfo info;
  info.gl_renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
  info.gl_version = "4.5 (Core Profile) Mesa 22.3.6";
  return info;
}

bool starts_with_any(const std::string& path, const std::set<std::string>& roots) {
  for (const std::string& r : roots) {
    if (path == r || path.rfind(r + ".", 0) == 0) return true;
  }
  return false;
}

TEST(CaseHash, EveryFieldOfTheCaseChangesItButItsNameCaptionAndReferencePath) {
  const models::Mesh mesh = triangle();
  suite::CaseSpec spec;
  spec.name = "c";
  spec.lighting = lighting::default_params("metal");
  const std::string h0 = hash_inputs(case_inputs(spec, mesh, llvmpipe()));
  EXPECT_EQ(hash_inputs(case_inputs(spec, mesh, llvmpipe())), h0);  // deterministic
  const std::set<std::string> not_drawn{"name", "caption", "reference"};
  int changed = 0;
  testing::for_each_field_change<suite::CaseSpec>(spec, [&](const suite::CaseSpec& c, const std::string& path) {
    const std::string h = hash_inputs(case_inputs(c, mesh, llvmpipe()));
    if (starts_with_any(path, not_drawn)) {
      EXPECT_EQ(h, h0) << path << " does not change the image";
    } else {
      EXPECT_NE(h, h0) << path;
      ++changed;
    }
  });
  EXPECT_GT(changed, 40);  // the metal model alone has 17 fields
}

// The fields visited only where a case sets them (a user shader,
// tolerance_for, unsupported, requires): set, every field inside changes the
// hash, and so does unsetting each.
TEST(CaseHash, TheOptionalFieldsChangeItWhenSetAndWhenUnset) {
  const models::Mesh mesh = triangle();
  suite::CaseSpec spec;
  spec.name = "c";
  spec.shader.emplace();
  spec.shader->vertex = "/suite/npr.vert";
  spec.shader->fragment = "/suite/npr.frag";
  spec.shader->include_dirs = {"/suite/include"};
  spec.shader->output = "colour";
  spec.shader->uniforms.push_back({"u_weight", {}, "suite.toml:3:1"});
  spec.shader->vertex_source.text = "void main() {}";
  spec.shader->fragment_source.text = "void main() {}";
  spec.tolerance_for["softpipe"] = spec.tolerance;
  spec.unsupported = suite::UnsupportedPolicy::skip;
  spec.requires_gl.gl_major = 4;
  spec.requires_gl.gl_minor = 5;
  spec.requires_gl.extensions = {"GL_ARB_sample_shading"};
  const std::string h0 = hash_inputs(case_inputs(spec, mesh, llvmpipe()));
  std::set<std::string> reached;
  testing::for_each_field_change<suite::CaseSpec>(spec, [&](const suite::CaseSpec& c, const std::string& path) {
    const std::string root = path.substr(0, path.find('.'));
    if (root == "shader" || root == "tolerance_for" || root == "unsupported" || root == "requires") reached.insert(path);
    if (starts_with_any(path, {"name", "caption", "reference"})) return;
    EXPECT_NE(hash_inputs(case_inputs(c, mesh, llvmpipe())), h0) << path;
  });
  for (const char* path : {"shader.vertex", "shader.output", "shader.uniforms", "tolerance_for", "unsupported",
                           "requires.gl_major", "requires.extensions"}) {
    EXPECT_TRUE(reached.count(path)) << path << " was never changed";
  }
  EXPECT_GT(reached.size(), 12u);
  suite::CaseSpec unset = spec;
  unset.shader.reset();
  EXPECT_NE(hash_inputs(case_inputs(unset, mesh, llvmpipe())), h0) << "shader unset";
  unset = spec;
  unset.tolerance_for.clear();
  EXPECT_NE(hash_inputs(case_inputs(unset, mesh, llvmpipe())), h0) << "tolerance_for unset";
  unset = spec;
  unset.unsupported = suite::UnsupportedPolicy::error;
  EXPECT_NE(hash_inputs(case_inputs(unset, mesh, llvmpipe())), h0) << "unsupported unset";
  unset = spec;
  unset.requires_gl = {};
  EXPECT_NE(hash_inputs(case_inputs(unset, mesh, llvmpipe())), h0) << "requires unset";
}

// Each lighting model, at its defaults, hashes apart from every other.
TEST(CaseHash, SwitchingTheLightingModelChangesIt) {
  const models::Mesh mesh = triangle();
  std::set<std::string> hashes;
  std::size_t models = 0;
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    suite::CaseSpec spec;
    spec.lighting = lighting::default_params(m.name);
    hashes.insert(hash_inputs(case_inputs(spec, mesh, llvmpipe())));
    ++models;
  }
  EXPECT_GT(models, 5u);
  EXPECT_EQ(hashes.size(), models);
}

TEST(CaseHash, TheMeshShadersRendererDriverAndToolVersionChangeIt) {
  const models::Mesh mesh = triangle();
  const suite::CaseSpec spec;
  const CaseInputs base = case_inputs(spec, mesh, llvmpipe());
  const std::string h0 = hash_inputs(base);
  ASSERT_FALSE(base.shader_sources.empty());
  testing::for_each_field_change<CaseInputs>(base, [&](const CaseInputs& c, const std::string& path) {
    EXPECT_NE(hash_inputs(c), h0) << path;
  });
  // The mesh is a pointer (left alone above): change what it points at.
  testing::for_each_field_change<models::Mesh>(mesh, [&](const models::Mesh& m, const std::string& path) {
    CaseInputs c = base;
    c.mesh = &m;
    EXPECT_NE(hash_inputs(c), h0) << "mesh." << path;
  });
  models::Mesh moved = mesh;
  moved.positions[1].x = 1.0001f;
  CaseInputs c = base;
  c.mesh = &moved;
  EXPECT_NE(hash_inputs(c), h0);
  // Pinned: a field added to CaseInputs or Mesh must be added to its visit().
  [[maybe_unused]] const auto& [spec_, mesh_, shader_sources, renderer, driver, tool_version] = base;
  EXPECT_EQ(visited_field_count(base), 6);
  [[maybe_unused]] const auto& [name, positions, normals, indices, source_transform, warnings, closed_outward] = mesh;
  EXPECT_EQ(visited_field_count(mesh), 7);
}

TEST(TruthCacheKey, EveryFieldThatDrawsChangesItButNotThoseThatJudgeOrName) {
  const models::Mesh mesh = triangle();
  suite::CaseSpec spec;
  spec.name = "c";
  TruthSettings settings;
  settings.spp = 4;
  const std::string k0 = truth_cache_key(spec, mesh, settings);
  const std::set<std::string> not_drawn{"name", "caption", "reference", "tolerance", "truth_tolerance"};
  testing::for_each_field_change<suite::CaseSpec>(spec, [&](const suite::CaseSpec& c, const std::string& path) {
    const std::string k = truth_cache_key(c, mesh, settings);
    if (starts_with_any(path, not_drawn)) {
      EXPECT_EQ(k, k0) << path << " does not change the truth";
    } else {
      EXPECT_NE(k, k0) << path;
    }
  });
  // Everything else the truth is drawn from.
  const TruthInputs base = truth_inputs(spec, mesh, settings);
  testing::for_each_field_change<TruthInputs>(base, [&](const TruthInputs& c, const std::string& path) {
    if (path == "options.threads") return;  // normalised to 0 by truth_inputs: it does not change the image
    EXPECT_NE(hash_fields(c), k0) << path;
  });
  TruthSettings other = settings;
  other.spp = 9;
  EXPECT_NE(truth_cache_key(spec, mesh, other), k0);
  other = settings;
  other.analytic_sphere = true;
  EXPECT_NE(truth_cache_key(spec, mesh, other), k0);
  other = settings;
  other.sample_positions[spec.samples] = {{0.25, 0.25}, {0.75, 0.75}};
  EXPECT_NE(truth_cache_key(spec, mesh, other), k0);
  other.sample_positions = {{spec.samples == 2 ? 4 : 2, {{0.5, 0.5}}}};  // another sample count's: not this case's
  EXPECT_EQ(truth_cache_key(spec, mesh, other), k0);
  other = settings;
  other.cache_dir = "/elsewhere";
  EXPECT_EQ(truth_cache_key(spec, mesh, other), k0);
  // The jitter's generator is part of the key: truth images drawn with
  // another (std::uniform_real_distribution before) are never reused.
  EXPECT_EQ(base.jitter, truth::kTruthJitter);
  [[maybe_unused]] const auto& [spec_, mesh_, options, analytic_sphere, jitter, tool_version] = base;
  EXPECT_EQ(visited_field_count(base), 6);
  [[maybe_unused]] const auto& [width, height, spp, jittered, sample_positions, background, threads] = base.options;
  EXPECT_EQ(visited_field_count(base.options), 7);
}

}  // namespace
}  // namespace gooch::runner
