#pragma once
// One small interface for a headless desktop-GL context. Backends, one file
// each: egl_context.cpp (EGL device platform, surfaceless fallback) and
// osmesa_context.cpp. All of them request a core profile, 4.5 where
// available and 3.3 at least, never forward-compatible (glLineWidth > 1 is an
// error there, and nothing here needs the restriction).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>


namespace gooch::gl {

// Declared in gl.h; kept out of this header so that a backend which must
// include GL/osmesa.h (and so GL/gl.h) never meets glcorearb.h.
struct FunctionTable;
using ProcAddress = void* (*)(const char* name);

struct ContextOptions {
  // auto | egl | egl-device | egl-surfaceless | osmesa. "egl" is the device
  // platform with the surfaceless platform as fallback; "auto" is egl, then osmesa.
  std::string backend = "auto";
  // auto | software | N (index into eglQueryDevicesEXT). auto prefers a
  // hardware device, else Mesa's software device (EGL_MESA_device_software).
  std::string device = "auto";
  // Debug context, KHR_debug messages collected (see Context::debug_messages).
  bool debug = false;
};

struct DebugMessage {
  std::string source, type, severity;
  unsigned id = 0;
  std::string text;
};

// What `gooch info` prints; filled once the context is current.
struct ContextInfo {
  std::string backend;        // egl-device | egl-surfaceless | osmesa
  std::string egl_vendor;     // empty for osmesa
  std::string egl_version;
  std::string device;         // e.g. "software (EGL_MESA_device_software)" or "/dev/dri/renderD128"
  std::vector<std::string> device_extensions;
  int device_index = -1;
  std::string gl_version, gl_renderer, gl_vendor, glsl_version;
  int gl_major = 0, gl_minor = 0;
  int max_samples = 0, max_texture_size = 0, max_renderbuffer_size = 0;
  std::vector<std::string> gl_extensions;
  bool has_extension(const std::string& name) const;
};

// A context owns its backend's handle (the EGL or OSMesa context) through a
// member of its own, so a backend constructor that throws after creating it
// (in finish_setup, say) still destroys it. Move-only through unique_ptr.
class Context {
 public:
  virtual ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Makes the context current on this thread and installs its entry points.
  void make_current();
  // Unique in the process; what GL object owners remember (gl_object.h).
  std::uint64_t id() const { return id_; }
  const ContextInfo& info() const { return info_; }

  // KHR_debug messages collected since the last call (debug contexts only).
  std::vector<DebugMessage> take_debug_messages();
  bool debug() const { return debug_; }

 protected:
  Context();
  // Backends call this once the context is current: loads the entry points,
  // reads the GL strings and limits, and installs the debug callback.
  void finish_setup(ProcAddress resolve, bool debug);
  virtual void backend_make_current() = 0;

  ContextInfo info_;

 private:
  friend struct DebugSink;
  std::uint64_t id_;
  std::unique_ptr<FunctionTable> table_;
  bool debug_ = false;
  std::vector<DebugMessage> messages_;
};

// Creates a context as the options ask; throws gooch::Error (ExitCode::usage
// for an unknown backend or device name, ExitCode::no_context when no
// context could be made) naming the call that failed and its error. With
// the environment variable GOOCH_NO_GL set (non-empty), no backend is tried:
// ExitCode::no_context, as on a machine with no GL backend at all.
std::unique_ptr<Context> create_context(const ContextOptions& options);

// Backend factories (one file each).
std::unique_ptr<Context> create_egl_device_context(const ContextOptions& options);
std::unique_ptr<Context> create_egl_surfaceless_context(const ContextOptions& options);
std::unique_ptr<Context> create_osmesa_context(const ContextOptions& options);

// The GL versions tried, best first.
struct GlVersion { int major, minor; };
inline constexpr GlVersion kGlVersionsToTry[] = {{4, 5}, {4, 3}, {4, 1}, {3, 3}};

}  // namespace gooch::gl
