#pragma once
// Move-only owners of GL objects, in the manner of Magnum's GL::Buffer or
// GL::Texture: every buffer, texture, vertex array, framebuffer,
// renderbuffer, query, program and shader gooch makes is held by one of these from
// the call that creates it, so no error path leaks one. A class that owns
// several holds them as members, so a constructor that throws half-way
// destroys what it had already made (C++ destroys the constructed members).
// The CTest test gl.owners checks that nothing else in the tree calls glGen*,
// glCreate*, eglCreateContext or OSMesaCreateContext*.
//
// Which context a destructor needs. GL object names belong to the context
// that made them, and GL entry points here are process-global: the table of
// the context made current last (gl.h). So an owner remembers the context
// that was current when it was created (Context::id(), set by
// Context::make_current on this thread), and its destructor deletes the
// object only while that same context is current. Destroyed with another
// context current (or none), it leaves GL alone: deleting the name there
// would delete some other object of that context; the object is freed with
// its own context instead. Keep owners inside the lifetime of their context
// and destroy them with it current, as GlCaseRenderer and the tests do.

#include <cstdint>
#include <utility>

#include "harness/gl/gl.h"

namespace gooch::gl {

// The id of the Context current on this thread (Context::make_current), or 0.
std::uint64_t current_context_id();
void set_current_context_id(std::uint64_t id);  // Context's, on make_current and destruction

// Owned objects alive now, of every kind, in this process (tests check that
// an operation that throws leaves the count as it was).
long live_object_count();

namespace detail {
void count_created();
void count_destroyed();
}  // namespace detail

// One kind of object: how to make one name and how to delete it.
template <typename Kind>
class Object {
 public:
  Object() = default;  // holds nothing
  // Makes one object in the current context; throws gooch::Error naming the
  // call when GL gives no name.
  template <typename... Args>
  static Object create(Args... args) {
    Object o;
    o.id_ = Kind::create(args...);
    o.context_ = current_context_id();
    detail::count_created();
    return o;
  }
  ~Object() { reset(); }
  Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)), context_(std::exchange(other.context_, 0)) {}
  Object& operator=(Object&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
      context_ = std::exchange(other.context_, 0);
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

  // Deletes the object (see the file comment for the context it needs).
  void reset() noexcept {
    if (id_ == 0) return;
    if (context_ == current_context_id() && context_ != 0) Kind::destroy(id_);
    id_ = 0;
    context_ = 0;
    detail::count_destroyed();
  }

 private:
  GLuint id_ = 0;
  std::uint64_t context_ = 0;
};

namespace kind {
struct Buffer {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Texture {
  static GLuint create();
  static void destroy(GLuint id);
};
struct VertexArray {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Framebuffer {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Renderbuffer {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Query {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Program {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Shader {
  static GLuint create(GLenum stage);  // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
  static void destroy(GLuint id);
};
}  // namespace kind

using Buffer = Object<kind::Buffer>;
using Texture = Object<kind::Texture>;
using VertexArray = Object<kind::VertexArray>;
using Framebuffer = Object<kind::Framebuffer>;
using Renderbuffer = Object<kind::Renderbuffer>;
using Query = Object<kind::Query>;
using ProgramObject = Object<kind::Program>;  // render::Program is the linked program built on one
using Shader = Object<kind::Shader>;

}  // namespace gooch::gl
