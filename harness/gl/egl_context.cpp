// EGL backend: the device platform (EGL_EXT_platform_device) with Mesa's
// surfaceless platform (EGL_MESA_platform_surfaceless) as fallback. Headless:
// no surface is ever made; rendering goes to framebuffer objects.

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "harness/core/error.h"
#include "harness/gl/context.h"

namespace gooch::gl {
namespace {

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    case EGL_BAD_DEVICE_EXT: return "EGL_BAD_DEVICE_EXT";
    default: {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%04X", e);
      return buf;
    }
  }
}

[[noreturn]] void fail(const std::string& call, ExitCode code = ExitCode::no_context) {
  throw Error(code, call + " failed: " + egl_error_name(eglGetError()));
}

bool has_word(const char* list, const char* word) {
  if (!list) return false;
  std::istringstream in(list);
  std::string w;
  while (in >> w) {
    if (w == word) return true;
  }
  return false;
}

std::vector<std::string> split_words(const char* list) {
  std::vector<std::string> out;
  if (!list) return out;
  std::istringstream in(list);
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

template <typename F>
F egl_proc(const char* name) {
  auto p = reinterpret_cast<F>(eglGetProcAddress(name));
  if (!p) throw Error(ExitCode::no_context, std::string("eglGetProcAddress(") + name + ") returned null");
  return p;
}

void* resolve(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

// The EGL context handle, owned: released (if current) and destroyed when
// the owner goes, including when EglContext's constructor throws after
// eglCreateContext (its members are destroyed then; its destructor is not
// run). Move-only.
class OwnedEglContext {
 public:
  OwnedEglContext() = default;
  OwnedEglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~OwnedEglContext() { reset(); }
  OwnedEglContext(OwnedEglContext&& o) noexcept
      : display_(std::exchange(o.display_, EGL_NO_DISPLAY)), context_(std::exchange(o.context_, EGL_NO_CONTEXT)) {}
  OwnedEglContext& operator=(OwnedEglContext&& o) noexcept {
    if (this != &o) {
      reset();
      display_ = std::exchange(o.display_, EGL_NO_DISPLAY);
      context_ = std::exchange(o.context_, EGL_NO_CONTEXT);
    }
    return *this;
  }
  OwnedEglContext(const OwnedEglContext&) = delete;
  OwnedEglContext& operator=(const OwnedEglContext&) = delete;

  EGLContext get() const { return context_; }
  void reset() noexcept {
    if (context_ == EGL_NO_CONTEXT) return;
    if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    context_ = EGL_NO_CONTEXT;
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

class EglContext final : public Context {
 public:
  EglContext(EGLDisplay display, std::string backend_name, const ContextOptions& options) : display_(display) {
    info_.backend = std::move(backend_name);
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) fail("eglInitialize");
    const char* vendor = eglQueryString(display_, EGL_VENDOR);
    info_.egl_vendor = vendor ? vendor : "";
    info_.egl_version = std::to_string(major) + "." + std::to_string(minor);
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");

    const char* exts = eglQueryString(display_, EGL_EXTENSIONS);
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_word(exts, "EGL_KHR_no_config_context")) {
      const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
      EGLint n = 0;
      if (!eglChooseConfig(display_, want, &config, 1, &n)) fail("eglChooseConfig");
      if (n < 1) throw Error(ExitCode::no_context, "eglChooseConfig found no config with EGL_OPENGL_BIT");
    }
    if (!has_word(exts, "EGL_KHR_surfaceless_context")) {
      throw Error(ExitCode::no_context, "the EGL display lacks EGL_KHR_surfaceless_context");
    }
    std::string last_error;
    for (const GlVersion& v : kGlVersionsToTry) {
      const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, v.major, EGL_CONTEXT_MINOR_VERSION, v.minor,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                EGL_CONTEXT_OPENGL_DEBUG, options.debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
      context_ = OwnedEglContext(display_, eglCreateContext(display_, config, EGL_NO_CONTEXT, attribs));
      if (context_.get() != EGL_NO_CONTEXT) break;
      last_error = egl_error_name(eglGetError());
    }
    if (context_.get() == EGL_NO_CONTEXT) {
      throw Error(ExitCode::no_context, "eglCreateContext (OpenGL 3.3-4.5 core) failed: " + last_error);
    }
    backend_make_current();
    finish_setup(&resolve, options.debug);
  }

  // The context goes with context_. No eglTerminate: EGL displays are per
  // device, not per context, and terminating one would destroy every other
  // context on the same device in this process. The display lives as long
  // as the process.
  ~EglContext() override = default;

  ContextInfo& mutable_info() { return info_; }

 protected:
  void backend_make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_.get())) fail("eglMakeCurrent");
  }

 private:
  EGLDisplay display_;
  OwnedEglContext context_;
};

struct DeviceEntry {
  EGLDeviceEXT device;
  std::vector<std::string> extensions;
  bool software;
  std::string drm_file;
};

}  // namespace

std::unique_ptr<Context> create_egl_device_context(const ContextOptions& options) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_word(client, "EGL_EXT_platform_device") || !has_word(client, "EGL_EXT_device_enumeration")) {
    throw Error(ExitCode::no_context,
                "EGL client lacks EGL_EXT_platform_device/EGL_EXT_device_enumeration (try --backend egl-surfaceless "
                "or --backend osmesa)");
  }
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_device_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto get_platform_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");

  EGLDeviceEXT raw[32];
  EGLint count = 0;
  if (!query_devices(32, raw, &count)) fail("eglQueryDevicesEXT");
  std::vector<DeviceEntry> devices;
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = query_device_string(raw[i], EGL_EXTENSIONS);
    DeviceEntry d{raw[i], split_words(ext), has_word(ext, "EGL_MESA_device_software"), ""};
    if (has_word(ext, "EGL_EXT_device_drm")) {
      const char* f = query_device_string(raw[i], EGL_DRM_DEVICE_FILE_EXT);
      d.drm_file = f ? f : "";
    }
    devices.push_back(std::move(d));
  }
  if (devices.empty()) throw Error(ExitCode::no_context, "eglQueryDevicesEXT found no EGL device");

  int chosen = -1;
  const std::string& want = options.device;
  if (want == "auto") {
    for (size_t i = 0; i < devices.size() && chosen < 0; ++i) {
      if (!devices[i].software) chosen = int(i);
    }
    for (size_t i = 0; i < devices.size() && chosen < 0; ++i) {
      if (devices[i].software) chosen = int(i);
    }
    if (chosen < 0) chosen = 0;
  } else if (want == "software") {
    for (size_t i = 0; i < devices.size() && chosen < 0; ++i) {
      if (devices[i].software) chosen = int(i);
    }
    if (chosen < 0) {
      throw Error(ExitCode::no_context,
                  "no EGL device has EGL_MESA_device_software (" + std::to_string(devices.size()) + " devices found)");
    }
  } else {
    char* end = nullptr;
    const long n = std::strtol(want.c_str(), &end, 10);
    if (want.empty() || *end != '\0' || n < 0) {
      throw Error(ExitCode::usage, "unknown device '" + want + "': expected auto, software or an index 0.." +
                                       std::to_string(devices.size() - 1));
    }
    if (n >= long(devices.size())) {
      throw Error(ExitCode::usage, "device " + want + " does not exist: eglQueryDevicesEXT found " +
                                       std::to_string(devices.size()) + " (indices 0.." +
                                       std::to_string(devices.size() - 1) + ")");
    }
    chosen = int(n);
  }
  const DeviceEntry& d = devices[size_t(chosen)];
  EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, d.device, nullptr);
  if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT)");
  auto ctx = std::make_unique<EglContext>(display, "egl-device", options);
  ContextInfo& info = ctx->mutable_info();
  info.device_index = chosen;
  info.device_extensions = d.extensions;
  info.device = d.software ? "software (EGL_MESA_device_software)" : (d.drm_file.empty() ? "hardware" : d.drm_file);
  return ctx;
}

std::unique_ptr<Context> create_egl_surfaceless_context(const ContextOptions& options) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_word(client, "EGL_MESA_platform_surfaceless")) {
    throw Error(ExitCode::no_context, "EGL client lacks EGL_MESA_platform_surfaceless (try --backend osmesa)");
  }
  if (options.device != "auto") {
    throw Error(ExitCode::usage, "--device " + options.device +
                                     " applies to the EGL device platform; the surfaceless platform has no devices");
  }
  auto get_platform_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
  auto ctx = std::make_unique<EglContext>(display, "egl-surfaceless", options);
  ctx->mutable_info().device = "surfaceless";
  return ctx;
}

}  // namespace gooch::gl
