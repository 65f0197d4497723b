#include "harness/gl/gl_object.h"

#include <atomic>
#include <string>

#include "harness/core/error.h"

namespace gooch::gl {

namespace {

thread_local std::uint64_t current_context = 0;
std::atomic<long> live_objects{0};

// glGen* never returns 0 for a valid call; glCreateShader/glCreateProgram
// return 0 on error. Either way no object exists, and GL says why.
GLuint require_name(GLuint id, const char* call) {
  if (id != 0) return id;
  std::string why = "no error reported";
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) why = error_name(e);
  throw Error(e == GL_OUT_OF_MEMORY ? ExitCode::unsupported : ExitCode::case_error,
              std::string(call) + " made no object: " + why);
}

template <typename Gen>
GLuint generate(Gen gen, const char* call) {
  GLuint id = 0;
  gen(1, &id);
  return require_name(id, call);
}

}  // namespace

std::uint64_t current_context_id() { return current_context; }
void set_current_context_id(std::uint64_t id) { current_context = id; }
long live_object_count() { return live_objects.load(); }

namespace detail {
void count_created() { ++live_objects; }
void count_destroyed() { --live_objects; }
}  // namespace detail

namespace kind {
GLuint Buffer::create() { return generate(glGenBuffers, "glGenBuffers"); }
void Buffer::destroy(GLuint id) { glDeleteBuffers(1, &id); }
GLuint Texture::create() { return generate(glGenTextures, "glGenTextures"); }
void Texture::destroy(GLuint id) { glDeleteTextures(1, &id); }
GLuint VertexArray::create() { return generate(glGenVertexArrays, "glGenVertexArrays"); }
void VertexArray::destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
GLuint Framebuffer::create() { return generate(glGenFramebuffers, "glGenFramebuffers"); }
void Framebuffer::destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
GLuint Renderbuffer::create() { return generate(glGenRenderbuffers, "glGenRenderbuffers"); }
void Renderbuffer::destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
GLuint Query::create() { return generate(glGenQueries, "glGenQueries"); }
void Query::destroy(GLuint id) { glDeleteQueries(1, &id); }
GLuint Program::create() { return require_name(glCreateProgram(), "glCreateProgram"); }
void Program::destroy(GLuint id) { glDeleteProgram(id); }
GLuint Shader::create(GLenum stage) { return require_name(glCreateShader(stage), "glCreateShader"); }
void Shader::destroy(GLuint id) { glDeleteShader(id); }
}  // namespace kind

}  // namespace gooch::gl
