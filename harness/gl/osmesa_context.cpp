// OSMesa backend: Mesa's off-screen GL, a core profile through
// OSMesaCreateContextAttribs. libOSMesa is opened at run time (dlopen) rather
// than linked: it exports its own gl* symbols, and a binary that must also run
// where only EGL exists should not fail to start for want of it.
//
// This file includes GL/osmesa.h, which pulls in GL/gl.h; that clashes with
// glcorearb.h, so nothing GL-side is included here: entry points are loaded by
// Context::finish_setup through OSMesaGetProcAddress.

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <string>
#include <utility>
#include <vector>

#include "harness/core/error.h"
#include "harness/gl/context.h"

namespace gooch::gl {
namespace {

struct OsmesaApi {
  void* handle = nullptr;
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

const OsmesaApi& osmesa_api() {
  static OsmesaApi api = [] {
    OsmesaApi a;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      a.handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (a.handle) break;
    }
    if (!a.handle) return a;
    a.create_context_attribs =
        reinterpret_cast<decltype(a.create_context_attribs)>(dlsym(a.handle, "OSMesaCreateContextAttribs"));
    a.make_current = reinterpret_cast<decltype(a.make_current)>(dlsym(a.handle, "OSMesaMakeCurrent"));
    a.destroy_context = reinterpret_cast<decltype(a.destroy_context)>(dlsym(a.handle, "OSMesaDestroyContext"));
    a.get_proc_address = reinterpret_cast<decltype(a.get_proc_address)>(dlsym(a.handle, "OSMesaGetProcAddress"));
    return a;
  }();
  return api;
}

void* resolve(const char* name) { return reinterpret_cast<void*>(osmesa_api().get_proc_address(name)); }

// The OSMesa context handle, owned: destroyed when the owner goes, including
// when OsmesaContext's constructor throws after creating it. Move-only.
class OwnedOsmesaContext {
 public:
  OwnedOsmesaContext() = default;
  explicit OwnedOsmesaContext(OSMesaContext context) : context_(context) {}
  ~OwnedOsmesaContext() { reset(); }
  OwnedOsmesaContext(OwnedOsmesaContext&& o) noexcept : context_(std::exchange(o.context_, nullptr)) {}
  OwnedOsmesaContext& operator=(OwnedOsmesaContext&& o) noexcept {
    if (this != &o) {
      reset();
      context_ = std::exchange(o.context_, nullptr);
    }
    return *this;
  }
  OwnedOsmesaContext(const OwnedOsmesaContext&) = delete;
  OwnedOsmesaContext& operator=(const OwnedOsmesaContext&) = delete;

  OSMesaContext get() const { return context_; }
  void reset() noexcept {
    if (context_) osmesa_api().destroy_context(context_);
    context_ = nullptr;
  }

 private:
  OSMesaContext context_ = nullptr;
};

class OsmesaContext final : public Context {
 public:
  explicit OsmesaContext(const ContextOptions& options) {
    const OsmesaApi& api = osmesa_api();
    for (const GlVersion& v : kGlVersionsToTry) {
      const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                             OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, v.major,
                             OSMESA_CONTEXT_MINOR_VERSION, v.minor, 0};
      context_ = OwnedOsmesaContext(api.create_context_attribs(attribs, nullptr));
      if (context_.get()) break;
    }
    if (!context_.get()) {
      throw Error(ExitCode::no_context, "OSMesaCreateContextAttribs (OpenGL 3.3-4.5 core profile) returned null");
    }
    info_.backend = "osmesa";
    info_.device = "software (OSMesa)";
    backend_make_current();
    finish_setup(&resolve, options.debug);
  }
  ~OsmesaContext() override = default;  // context_ destroys the context

 protected:
  void backend_make_current() override {
    // OSMesa wants a buffer to make a context current. gooch renders into
    // framebuffer objects only, so a 1x1 buffer suffices.
    if (!osmesa_api().make_current(context_.get(), buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
      throw Error(ExitCode::no_context, "OSMesaMakeCurrent failed");
    }
  }

 private:
  // buffer_ first: OSMesa may touch it until the context is destroyed.
  unsigned char buffer_[4] = {};
  OwnedOsmesaContext context_;
};

}  // namespace

std::unique_ptr<Context> create_osmesa_context(const ContextOptions& options) {
  if (options.device != "auto" && options.device != "software") {
    throw Error(ExitCode::usage, "--device " + options.device + " does not apply to OSMesa (software only)");
  }
  const OsmesaApi& api = osmesa_api();
  if (!api.handle) {
    throw Error(ExitCode::no_context, std::string("dlopen(libOSMesa.so.8) failed: ") + dlerror() +
                                          " (install Debian's libosmesa6, or use --backend egl)");
  }
  if (!api.create_context_attribs || !api.make_current || !api.destroy_context || !api.get_proc_address) {
    throw Error(ExitCode::no_context, "libOSMesa lacks OSMesaCreateContextAttribs (Mesa 12 or newer is needed)");
  }
  return std::make_unique<OsmesaContext>(options);
}

}  // namespace gooch::gl
