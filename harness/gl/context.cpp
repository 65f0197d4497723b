#include "harness/core/crash_guard.h"
#include "harness/gl/context.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstdio>
#include <cstring>

#include "harness/core/error.h"
#include "harness/gl/gl.h"
#include "harness/gl/gl_object.h"

namespace gooch::gl {

bool ContextInfo::has_extension(const std::string& name) const {
  return std::find(gl_extensions.begin(), gl_extensions.end(), name) != gl_extensions.end();
}

namespace {
std::atomic<std::uint64_t> next_context_id{1};
}  // namespace

Context::Context() : id_(next_context_id++), table_(std::make_unique<FunctionTable>()) {}

Context::~Context() {
  // The backend's destructor has released and destroyed the context by now.
  if (current_context_id() == id_) set_current_context_id(0);
}

void Context::make_current() {
  backend_make_current();
  install_function_table(*table_);
  set_current_context_id(id_);
}

std::vector<DebugMessage> Context::take_debug_messages() {
  std::vector<DebugMessage> out;
  out.swap(messages_);
  return out;
}

namespace {

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

const char* debug_source(GLenum e) {
  switch (e) {
    case GL_DEBUG_SOURCE_API: return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM: return "window-system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER: return "shader-compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY: return "third-party";
    case GL_DEBUG_SOURCE_APPLICATION: return "application";
    default: return "other";
  }
}
const char* debug_type(GLenum e) {
  switch (e) {
    case GL_DEBUG_TYPE_ERROR: return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined-behavior";
    case GL_DEBUG_TYPE_PORTABILITY: return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    case GL_DEBUG_TYPE_MARKER: return "marker";
    default: return "other";
  }
}
const char* debug_severity(GLenum e) {
  switch (e) {
    case GL_DEBUG_SEVERITY_HIGH: return "high";
    case GL_DEBUG_SEVERITY_MEDIUM: return "medium";
    case GL_DEBUG_SEVERITY_LOW: return "low";
    default: return "notification";
  }
}

}  // namespace

struct DebugSink {
  static void APIENTRY callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                  const GLchar* message, const void* user) {
    auto* self = const_cast<Context*>(static_cast<const Context*>(user));
    if (self->messages_.size() >= 10000) return;  // a runaway driver must not eat memory
    self->messages_.push_back({debug_source(source), debug_type(type), debug_severity(severity), id,
                               std::string(message, length < 0 ? std::strlen(message) : size_t(length))});
  }
};

void Context::finish_setup(ProcAddress resolve, bool debug) {
  *table_ = load_function_table(resolve);
  install_function_table(*table_);
  set_current_context_id(id_);
  if (!glGetString || !glGetIntegerv) {
    throw Error(ExitCode::no_context, "GetProcAddress(glGetString) returned null: the GL library is unusable");
  }
  info_.gl_version = gl_string(GL_VERSION);
  info_.gl_renderer = gl_string(GL_RENDERER);
  info_.gl_vendor = gl_string(GL_VENDOR);
  info_.glsl_version = gl_string(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &info_.gl_major);
  glGetIntegerv(GL_MINOR_VERSION, &info_.gl_minor);
  glGetIntegerv(GL_MAX_SAMPLES, &info_.max_samples);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info_.max_texture_size);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info_.max_renderbuffer_size);
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const GLubyte* e = glGetStringi(GL_EXTENSIONS, GLuint(i));
    if (e) info_.gl_extensions.emplace_back(reinterpret_cast<const char*>(e));
  }
  if (info_.gl_major * 10 + info_.gl_minor < 33) {
    throw Error(ExitCode::no_context, "the context is OpenGL " + info_.gl_version +
                                          "; gooch needs a 3.3 core profile at least");
  }
  check_errors("context setup");
  debug_ = debug;
  if (debug && glDebugMessageCallback) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(&DebugSink::callback, this);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    check_errors("glDebugMessageCallback");
  }
}

std::unique_ptr<Context> create_context(const ContextOptions& options) {
  // A driver that crashes while the context is made (GALLIUM_DRIVER=zink
  // without a Vulkan device: SIGSEGV inside Mesa) is named and is exit 8.
  const std::string env = crash::driver_environment();
  const crash::Scope guard("creating a GL context (backend " + options.backend + ", device " + options.device +
                               (env.empty() ? "" : ", " + env) + "); no case was rendered",
                           ExitCode::no_context);
  const std::string& b = options.backend;
  // GOOCH_NO_GL (set, not empty): every backend is treated as missing, as on
  // a machine with none: the tests of the commands that need no GL (check
  // --images) prove it with this, and a user can too. An unknown backend
  // name is still a usage error.
  if (const char* no_gl = std::getenv("GOOCH_NO_GL"); no_gl && *no_gl) {
    for (const char* known : {"auto", "egl", "egl-device", "egl-surfaceless", "osmesa"}) {
      if (b == known) {
        throw Error(ExitCode::no_context, "no GL backend: GOOCH_NO_GL is set, so backend '" + b +
                                              "' is treated as missing (unset it to render)");
      }
    }
  }
  if (b == "egl-device") return create_egl_device_context(options);
  if (b == "egl-surfaceless") return create_egl_surfaceless_context(options);
  if (b == "osmesa") return create_osmesa_context(options);
  if (b == "egl" || b == "auto") {
    std::string why;
    try {
      return create_egl_device_context(options);
    } catch (const Error& e) {
      if (e.code() == ExitCode::usage) throw;
      why = e.what();
    }
    try {
      return create_egl_surfaceless_context(options);
    } catch (const Error& e) {
      if (b == "egl") {
        throw Error(ExitCode::no_context, "EGL device platform: " + why + "\nEGL surfaceless platform: " + e.what() +
                                              "\n(try --backend osmesa)");
      }
      why += std::string("\nEGL surfaceless platform: ") + e.what();
    }
    try {
      return create_osmesa_context(options);
    } catch (const Error& e) {
      throw Error(ExitCode::no_context, "no GL backend works.\nEGL device platform: " + why + "\nOSMesa: " + e.what());
    }
  }
  throw Error(ExitCode::usage, "unknown backend '" + b +
                                   "': expected auto, egl, egl-device, egl-surfaceless or osmesa");
}

}  // namespace gooch::gl
