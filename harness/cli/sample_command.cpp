#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "harness/cli/commands.h"
#include "harness/core/error.h"
#include "harness/gl/context.h"
#include "harness/image_io/image_io.h"
#include "harness/render/render_target.h"
#include "harness/render/surface_pass.h"
#include "harness/render/uniforms.h"
#include "lighting/lambert.h"
#include "models/procedural.h"

namespace gooch::cli {

struct SampleOptions {
  gl::ContextOptions context;
  std::string out = "out/sample.png";
  int size = 512;
  int samples = 4;
};

Run add_sample_command(CLI::App& app) {
  auto o = std::make_shared<SampleOptions>();
  add_context_options(app, o->context);
  app.add_option("--out", o->out, "image to write (.png, .exr, .tif)")->capture_default_str();
  // Sizes past the target limit (8192) and sample counts past GL_MAX_SAMPLES
  // are the GL's to refuse (exit 9, unsupported); malformed ones are usage.
  app.add_option("--size", o->size, "width and height in pixels")
      ->check(whole_number(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--samples", o->samples, "MSAA samples: 1, 2 or 4 (more where the GL allows)")
      ->check(power_of_two(1, 64))
      ->capture_default_str();
  return [o]() {
    auto ctx = gl::create_context(o->context);
    const models::Mesh sphere = models::uv_sphere(96, 48);
    scene::TargetSpec spec;
    spec.width = spec.height = o->size;
    spec.samples = o->samples;
    render::RenderTarget target(spec);
    render::GpuMesh mesh(sphere);
    const render::Program program = render::build_surface_program({"lighting/lambert.glsl", false});

    render::SurfaceFrame frame;
    frame.camera = scene::fit_camera(sphere.bounds(), {}, 1.0);
    frame.light_direction = scene::paper_light_direction(frame.camera);
    target.bind_for_drawing();
    using namespace gooch::gl;
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    program.use();
    render::set_params(program, "lambert", lighting::LambertParams{});
    render::draw_surface(program, mesh, frame);
    const Image8 image = target.read_8bit();
    for (const gl::DebugMessage& m : ctx->take_debug_messages()) {
      std::fprintf(stderr, "GL debug [%s/%s/%s] %s\n", m.source.c_str(), m.type.c_str(), m.severity.c_str(),
                   m.text.c_str());
    }
    const std::filesystem::path out(o->out);
    std::error_code ec;
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
    if (ec) throw Error(ExitCode::output, o->out + ": cannot create its directory: " + ec.message());
    WriteOptions w;
    w.metadata["gooch:colour"] = "display values, no transfer function (as SIG98 shades)";
    w.metadata["gooch:renderer"] = ctx->info().gl_renderer;
    write_image(o->out, image, w);
    std::printf("wrote %s (%dx%d, %d samples, %s on %s)\n", o->out.c_str(), spec.width, spec.height, spec.samples,
                ctx->info().backend.c_str(), ctx->info().gl_renderer.c_str());
    return 0;
  };
}

}  // namespace gooch::cli
