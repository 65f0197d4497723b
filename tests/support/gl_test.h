#pragma once
// GL test support. Test suites that need a context are named Gl* (the CTest
// `gl` label runs exactly those) and derive from GlTest, which shares one
// context per backend for the whole process.
//
// Skipping: only where no GL backend exists at all, and it says why. Under
// CI=true a missing context is a failure, never a skip.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "harness/gl/context.h"
#include "harness/gl/gl_object.h"
#include "tests/support/gl_suite.h"

namespace gooch::testing {

// The process-wide context for `backend` ("auto", "egl-device",
// "egl-surfaceless", "osmesa"), made current; nullptr (with `why` set) if it
// cannot be created. Debug contexts: KHR_debug messages are collected.
gl::Context* shared_context(const std::string& backend, std::string* why);

// What GL did between construction and finish(), as GL itself counts it, so
// a test of a pass can fail when the pass silently draws nothing:
//   primitives: GL_PRIMITIVES_GENERATED, primitives out of the last vertex
//               processing stage (a geometry shader's output where there is
//               one: the line pass's quads, two triangles a segment);
//   samples:    GL_SAMPLES_PASSED, samples that passed the depth test (every
//               sample of a multisample target; fragments a shader discards
//               do not count; blits and clears are not draws and add none).
// Only one query of each target can be active, so these cannot nest, and
// the harness itself begins none.
struct GlWork {
  std::uint64_t primitives = 0;
  std::uint64_t samples = 0;
};
class GlWorkQuery {
 public:
  GlWorkQuery();  // begins both queries in the current context
  ~GlWorkQuery();
  GlWorkQuery(const GlWorkQuery&) = delete;
  GlWorkQuery& operator=(const GlWorkQuery&) = delete;
  GlWork finish();  // ends them and waits for GL's results

 private:
  gl::Query primitives_, samples_;
  bool open_ = false;
};

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;  // fails the test on any GL error or KHR_debug error message
  virtual std::string backend() const { return "auto"; }
  gl::Context* context = nullptr;
};

}  // namespace gooch::testing

// In a GlTest: skip (outside CI) or fail (in CI) when no context exists.
