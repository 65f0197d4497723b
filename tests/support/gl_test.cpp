#include "tests/support/gl_test.h"

#include <map>
#include <memory>

#include "harness/core/error.h"
#include "harness/gl/gl.h"

namespace gooch::testing {

gl::Context* shared_context(const std::string& backend, std::string* why) {
  struct Entry {
    std::unique_ptr<gl::Context> context;
    std::string error;
  };
  static std::map<std::string, Entry> contexts;
  auto it = contexts.find(backend);
  if (it == contexts.end()) {
    Entry e;
    try {
      gl::ContextOptions o;
      o.backend = backend;
      o.debug = true;
      e.context = gl::create_context(o);
    } catch (const Error& err) {
      e.error = err.what();
    }
    it = contexts.emplace(backend, std::move(e)).first;
  }
  if (!it->second.context) {
    if (why) *why = it->second.error;
    return nullptr;
  }
  it->second.context->make_current();
  return it->second.context.get();
}

GlWorkQuery::GlWorkQuery() : primitives_(gl::Query::create()), samples_(gl::Query::create()) {
  using namespace gooch::gl;
  glBeginQuery(GL_PRIMITIVES_GENERATED, primitives_.id());
  glBeginQuery(GL_SAMPLES_PASSED, samples_.id());
  open_ = true;
}

GlWorkQuery::~GlWorkQuery() {
  if (open_) finish();
}

GlWork GlWorkQuery::finish() {
  using namespace gooch::gl;
  if (open_) {
    glEndQuery(GL_PRIMITIVES_GENERATED);
    glEndQuery(GL_SAMPLES_PASSED);
    open_ = false;
  }
  GlWork w;
  GLuint64 value = 0;
  glGetQueryObjectui64v(primitives_.id(), GL_QUERY_RESULT, &value);  // waits for the result
  w.primitives = value;
  glGetQueryObjectui64v(samples_.id(), GL_QUERY_RESULT, &value);
  w.samples = value;
  return w;
}

void GlTest::SetUp() {
  std::string why;
  context = shared_context(backend(), &why);
  if (!context) {
    if (running_in_ci()) {
      FAIL() << "CI=true and no GL context on backend '" << backend() << "': " << why;
    }
    GTEST_SKIP() << "no GL backend on this machine (" << backend() << "): " << why;
  }
  using namespace gooch::gl;
  while (glGetError() != GL_NO_ERROR) {
  }
  context->take_debug_messages();
}

void GlTest::TearDown() {
  if (!context) return;
  using namespace gooch::gl;
  const GLenum e = glGetError();
  EXPECT_EQ(e, GLenum(GL_NO_ERROR)) << "GL error left by the test: " << gl::error_name(e);
  for (const gl::DebugMessage& m : context->take_debug_messages()) {
    EXPECT_NE(m.type, "error") << "KHR_debug error: " << m.text;
  }
}

}  // namespace gooch::testing
