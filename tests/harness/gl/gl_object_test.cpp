// The owners of GL objects (harness/gl/gl_object.h): each deletes its object,
// ownership moves, an error half-way through building leaves nothing behind,
// and a destructor never deletes a name in a context that did not make it.
#include <gtest/gtest.h>

#include <memory>

#include "harness/core/error.h"
#include "harness/gl/context.h"
#include "harness/gl/gl.h"
#include "harness/gl/gl_object.h"
#include "harness/render/program.h"
#include "tests/support/gl_test.h"

namespace gooch::gl {
namespace {

class GlObjects : public testing::GlTest {};

TEST_F(GlObjects, AnOwnerDeletesItsObjectAndMovingHandsItOver) {
  const long live = live_object_count();
  GLuint id = 0;
  {
    ProgramObject a = ProgramObject::create();
    id = a.id();
    ASSERT_NE(id, 0u);
    EXPECT_EQ(glIsProgram(id), GL_TRUE);
    EXPECT_EQ(live_object_count(), live + 1);
    ProgramObject b = std::move(a);
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): a moved-from owner holds nothing
    EXPECT_EQ(b.id(), id);
    EXPECT_EQ(glIsProgram(id), GL_TRUE);  // the move deleted nothing
    ProgramObject c;
    c = std::move(b);
    EXPECT_EQ(c.id(), id);
  }
  EXPECT_EQ(glIsProgram(id), GL_FALSE);
  EXPECT_EQ(live_object_count(), live);

  // Assigning over an owner deletes what it held.
  Shader s = Shader::create(GLenum(GL_FRAGMENT_SHADER));
  const GLuint first = s.id();
  EXPECT_EQ(glIsShader(first), GL_TRUE);
  s = Shader::create(GLenum(GL_VERTEX_SHADER));
  EXPECT_EQ(glIsShader(first), GL_FALSE);
  EXPECT_EQ(glIsShader(s.id()), GL_TRUE);
}

TEST_F(GlObjects, EveryKindIsMadeAndDeleted) {
  const long live = live_object_count();
  {
    Buffer buffer = Buffer::create();
    Texture texture = Texture::create();
    VertexArray vao = VertexArray::create();
    Framebuffer fbo = Framebuffer::create();
    Renderbuffer rb = Renderbuffer::create();
    Query query = Query::create();
    // A query name becomes an object when first begun.
    glBeginQuery(GL_SAMPLES_PASSED, query.id());
    glEndQuery(GL_SAMPLES_PASSED);
    EXPECT_EQ(glIsQuery(query.id()), GL_TRUE);
    EXPECT_EQ(live_object_count(), live + 6);
    const GLuint query_id = query.id();
    query.reset();
    EXPECT_EQ(glIsQuery(query_id), GL_FALSE);
    // Names of these kinds become objects when first bound.
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glBindVertexArray(vao.id());
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    EXPECT_EQ(glIsBuffer(buffer.id()), GL_TRUE);
    EXPECT_EQ(glIsTexture(texture.id()), GL_TRUE);
    EXPECT_EQ(glIsVertexArray(vao.id()), GL_TRUE);
    EXPECT_EQ(glIsFramebuffer(fbo.id()), GL_TRUE);
    EXPECT_EQ(glIsRenderbuffer(rb.id()), GL_TRUE);
    EXPECT_EQ(live_object_count(), live + 5);
    const GLuint ids[5] = {buffer.id(), texture.id(), vao.id(), fbo.id(), rb.id()};
    buffer.reset();
    texture.reset();
    vao.reset();
    fbo.reset();
    rb.reset();
    EXPECT_EQ(glIsBuffer(ids[0]), GL_FALSE);
    EXPECT_EQ(glIsTexture(ids[1]), GL_FALSE);
    EXPECT_EQ(glIsVertexArray(ids[2]), GL_FALSE);
    EXPECT_EQ(glIsFramebuffer(ids[3]), GL_FALSE);
    EXPECT_EQ(glIsRenderbuffer(ids[4]), GL_FALSE);
  }
  EXPECT_EQ(live_object_count(), live);
}

// A program whose fragment stage fails to compile (after the vertex shader
// was made) or which fails to link (after every shader and the program were
// made) throws and leaves no object behind.
TEST_F(GlObjects, AProgramThatFailsHalfWayLeaksNothing) {
  const char* vertex = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
  const long live = live_object_count();
  EXPECT_THROW(render::Program({"broken", vertex, "", "#version 330 core\nvoid main() { oops; }\n"}), Error);
  EXPECT_EQ(live_object_count(), live);
  // Declared, never defined: compiles, fails to link.
  EXPECT_THROW(render::Program({"unlinked", vertex, "",
                                "#version 330 core\nvec3 missing();\nout vec4 c;\nvoid main() { c = vec4(missing(), 1.0); }\n"}),
               Error);
  EXPECT_EQ(live_object_count(), live);
  // The driver's compile error, expected here, is not one for TearDown to judge.
  bool compile_error_seen = false;
  for (const DebugMessage& m : context->take_debug_messages()) {
    compile_error_seen = compile_error_seen || m.text.find("oops") != std::string::npos;
  }
  EXPECT_TRUE(compile_error_seen || !context->debug());
}

// GL entry points are process-global: an owner destroyed while another
// context is current must not delete that context's object of the same name.
TEST_F(GlObjects, ADestructorNeverDeletesInAContextThatDidNotMakeTheObject) {
  // Two fresh contexts of the shared one's backend (switching between EGL
  // and OSMesa contexts on one thread goes through two libraries' idea of
  // what is current; that is not what this tests).
  ContextOptions o;
  o.backend = context->info().backend;
  std::unique_ptr<Context> a, b;
  try {
    a = create_context(o);
    b = create_context(o);
  } catch (const Error& e) {
    FAIL() << "two more " << o.backend << " contexts: " << e.what();
  }
  a->make_current();
  Shader in_a = Shader::create(GLenum(GL_VERTEX_SHADER));
  b->make_current();
  Shader in_b = Shader::create(GLenum(GL_VERTEX_SHADER));
  ASSERT_EQ(in_a.id(), in_b.id()) << "fresh contexts name their first shader alike";
  const GLuint id = in_a.id();
  in_a.reset();  // with b current
  EXPECT_EQ(glIsShader(id), GL_TRUE) << "b's shader of the same name survives";
  a->make_current();
  EXPECT_EQ(glIsShader(id), GL_TRUE) << "a's shader was left for a to free";
  b->make_current();
  in_b.reset();
  EXPECT_EQ(glIsShader(id), GL_FALSE);
  b.reset();
  a.reset();
  EXPECT_EQ(current_context_id(), 0u);
  context->make_current();  // the shared context again, for TearDown and later tests
}

}  // namespace
}  // namespace gooch::gl
