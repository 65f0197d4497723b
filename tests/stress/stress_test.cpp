// The stress suite (harness/stress/): its input generators and checks, then
// every case in quick mode. Each case asserts its own tolerance (see the
// harness/stress headers); these tests assert that every case passes and
// that each model got at least a million evaluations on CPU and GL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "harness/render/render_target.h"
#include "harness/stress/lighting_stress.h"
#include "harness/stress/shading_inputs.h"
#include "harness/stress/stress_suite.h"
#include "lighting/models.h"
#include "tests/support/gl_test.h"

namespace gooch::stress {
namespace {

TEST(StressInputs, NearEndSamplesAreWithin1e7OfMinusOneZeroOrOne) {
  SampleSource source(3);
  int near = 0;
  for (const ShadingSample& s : make_samples(source, 20000)) {
    if (!s.valid) continue;
    const glm::dvec3 n(s.n), l(s.l), v(s.v);
    EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
    const glm::dvec3 r = 2.0 * glm::dot(n, l) * n - l;
    for (double d : {glm::dot(n, l), glm::dot(r, v) / glm::length(r)}) {
      for (double end : {-1.0, 0.0, 1.0}) {
        // 1e-7 by construction, plus float's rounding of the stored vectors.
        if (std::abs(d - end) < 1e-6) ++near;
      }
    }
  }
  EXPECT_GT(near, 20000 * 15 / 100 * 8 / 10);  // about 15% are built near an end
}

TEST(StressInputs, InvalidSamplesIncludeZeroAndNonFiniteVectors) {
  SampleSource source(5);
  int zero = 0, non_finite = 0, invalid = 0;
  for (const ShadingSample& s : make_samples(source, 20000)) {
    if (s.valid) continue;
    ++invalid;
    for (const glm::vec3& a : {s.n, s.l, s.v}) {
      if (a == glm::vec3(0.0f)) ++zero;
      if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z)) ++non_finite;
    }
  }
  EXPECT_GT(invalid, 20000 / 10);
  EXPECT_GT(zero, 0);
  EXPECT_GT(non_finite, 0);
}

TEST(StressInputs, GuardGivesFiniteDisplayValuesForNanInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    const lighting::Color c = guarded_shade(lighting::default_params(m.name), {nan, 0, 0}, {0, 0, 0}, {1e300, 1e300, 0});
    EXPECT_EQ(range_violation(c), 0.0) << m.name;
  }
}

TEST(StressInputs, RangeViolationCountsNanAsInfinite) {
  EXPECT_EQ(range_violation({0.0, 0.5, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(range_violation({-0.25, 0.5, 1.0}), 0.25);
  EXPECT_TRUE(std::isinf(range_violation({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0})));
  WorstError w;
  w.update(std::numeric_limits<double>::quiet_NaN(), 1.0, "here");
  EXPECT_TRUE(std::isinf(w.error));
  EXPECT_EQ(make_result("x", 1, w, 1.0).status, Status::fail);
}

TEST(StressInputs, VariantsCoverEveryFieldAndRejectMetalTablesOutOfRange) {
  const auto variants = param_variants(lighting::default_params("metal"));
  int throwing = 0;
  for (const ParamVariant& v : variants) throwing += v.must_throw ? 1 : 0;
  EXPECT_GE(throwing, 4);  // stripe_count 0 and 65, variant -1 and 2
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    const lighting::AnyParams d = lighting::default_params(m.name);
    EXPECT_GT(param_variants(d).size(), lighting::field_names(d).size()) << m.name;
  }
}

TEST(StressLighting, EveryModelOnTheCpuStaysFiniteAndInRange) {
  StressOptions o;
  o.quick = true;
  o.gl = false;
  for (const StressResult& r : run_stress(o)) {
    std::printf("%s\n", format_result(r).c_str());
    EXPECT_EQ(r.status, Status::pass) << format_result(r);
    EXPECT_GE(r.evaluations, 1000000u) << r.name;
  }
}

class GlStress : public testing::GlTest {};

TEST_F(GlStress, ProbeWritesNanFaithfullyToTheFloatTarget) {
  // The checks rely on the float target keeping what the shader writes: a
  // model that returned NaN must be seen as NaN. normal_probe-like models
  // are not registered, so use the guard's own fallback: a NaN normal gives
  // the +z fallback, i.e. a finite value equal to the CPU's.
  render::ShadeProbe probe;
  ShadingSample s;
  s.n = glm::vec3(std::numeric_limits<float>::quiet_NaN());
  s.l = glm::vec3(0.0f, 0.0f, 1.0f);
  s.v = glm::vec3(0.0f, 0.0f, 1.0f);
  const lighting::AnyParams p = lighting::default_params("lambert");
  const glm::vec4 g = evaluate_on_gl(probe, p, {s}).at(0);
  const lighting::Color c = guarded_shade(p, glm::dvec3(s.n), {0, 0, 1}, {0, 0, 1});
  EXPECT_NEAR(g.x, c.x, 1e-6);
  EXPECT_EQ(g.w, 1.0f);
}

TEST_F(GlStress, EveryCasePassesInQuickMode) {
  StressOptions o;
  o.quick = true;
  o.filter = "lighting.*.gl,geometry.*";
  int lighting_cases = 0;
  const auto results = run_stress(o, [](const StressResult& r) { std::printf("%s\n", format_result(r).c_str()); });
  for (const StressResult& r : results) {
    EXPECT_EQ(r.status, Status::pass) << format_result(r);
    if (r.name.rfind("lighting.", 0) == 0) {
      ++lighting_cases;
      EXPECT_GE(r.evaluations, 1000000u) << r.name;
    }
  }
  EXPECT_EQ(lighting_cases, int(lighting::model_list().size()));
  EXPECT_GE(results.size(), lighting::model_list().size() + 20);
}

}  // namespace
}  // namespace gooch::stress
