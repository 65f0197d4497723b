#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>

#include "harness/cli/commands.h"
#include "harness/gl/context.h"
#include "harness/runner/renderer_key.h"

namespace gooch::cli {

namespace {
// Extensions the renderer uses when present.
const char* const kUsedExtensions[] = {"GL_KHR_debug", "GL_ARB_clip_control", "GL_ARB_geometry_shader4",
                                       "GL_ARB_texture_float", "GL_ARB_color_buffer_float",
                                       "GL_ARB_framebuffer_object"};
nlohmann::json fields_json(const runner::RendererKey& key) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : key.fields) j[name] = value;
  return j;
}
}  // namespace

Run add_info_command(CLI::App& app) {
  auto options = std::make_shared<gl::ContextOptions>();
  auto json = std::make_shared<bool>(false);
  add_context_options(app, *options);
  app.add_flag("--json", *json, "print JSON instead of text");
  return [options, json]() {
    auto ctx = gl::create_context(*options);
    const gl::ContextInfo& i = ctx->info();
    const runner::RendererKey key = runner::renderer_key(i);
    nlohmann::json used = nlohmann::json::object();
    for (const char* e : kUsedExtensions) used[e] = i.has_extension(e);
    // Core since 3.2 (geometry shaders) and 4.5 (clip control): present by version too.
    if (i.gl_major * 10 + i.gl_minor >= 45) used["GL_ARB_clip_control"] = true;
    if (i.gl_major * 10 + i.gl_minor >= 43) used["GL_KHR_debug"] = true;
    if (*json) {
      nlohmann::json j = {{"backend", i.backend},
                          {"egl", {{"vendor", i.egl_vendor}, {"version", i.egl_version}}},
                          {"device", {{"name", i.device}, {"index", i.device_index}, {"extensions", i.device_extensions}}},
                          {"gl",
                           {{"version", i.gl_version},
                            {"major", i.gl_major},
                            {"minor", i.gl_minor},
                            {"renderer", i.gl_renderer},
                            {"vendor", i.gl_vendor},
                            {"glsl_version", i.glsl_version},
                            {"max_samples", i.max_samples},
                            {"max_texture_size", i.max_texture_size},
                            {"max_renderbuffer_size", i.max_renderbuffer_size},
                            {"extension_count", i.gl_extensions.size()}}},
                          {"extensions_used", used},
                          {"renderer_key", {{"key", key.text()}, {"fields", fields_json(key)}}}};
      std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    } else {
      std::printf("backend         %s\n", i.backend.c_str());
      if (!i.egl_vendor.empty()) std::printf("EGL             %s %s\n", i.egl_vendor.c_str(), i.egl_version.c_str());
      std::printf("device          %s", i.device.c_str());
      if (i.device_index >= 0) std::printf(" (index %d)", i.device_index);
      std::printf("\n");
      if (!i.device_extensions.empty()) {
        std::printf("device exts    ");
        for (const auto& e : i.device_extensions) std::printf(" %s", e.c_str());
        std::printf("\n");
      }
      std::printf("GL version      %s\nGL renderer     %s\nGL vendor       %s\nGLSL            %s\n",
                  i.gl_version.c_str(), i.gl_renderer.c_str(), i.gl_vendor.c_str(), i.glsl_version.c_str());
      std::printf("GL_MAX_SAMPLES  %d\nmax texture     %d\n", i.max_samples, i.max_texture_size);
      std::printf("renderer key    %s\n", key.text().c_str());
      if (const char* caps = std::getenv("GALLIUM_OVERRIDE_CPU_CAPS"); caps && *caps) {
        // No GL query reports the CPU features llvmpipe compiled for.
        std::printf("CPU caps        GALLIUM_OVERRIDE_CPU_CAPS=%s asked for; GL does not report them, so they are not "
                    "in the key\n", caps);
      }
      for (auto& [name, present] : used.items()) {
        std::printf("%-24s %s\n", name.c_str(), present.get<bool>() ? "yes" : "no");
      }
    }
    return 0;
  };
}

}  // namespace gooch::cli
