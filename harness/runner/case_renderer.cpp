#include "harness/runner/case_renderer.h"

#include <algorithm>
#include <cstdio>
#include <future>
#include <limits>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/parallel_for.h"
#include "harness/core/printf_text.h"
#include "harness/core/profile.h"
#include "harness/render/lighting_binding.h"
#include "lighting/models.h"
#include "models/mesh_import.h"
#include "models/procedural.h"

namespace gooch::runner {

using namespace gooch::gl;

std::string RenderPlan::describe() const {
  std::ostringstream s;
  s << "target " << target.width << "x" << target.height << " " << scene::to_string(target.color) << " depth "
    << scene::to_string(target.depth) << ", " << target.samples << (target.samples == 1 ? " sample" : " samples")
    << (target.samples > 1 ? " (multisample storage + resolve)" : " (no multisample storage, no resolve)") << "\n";
  for (size_t i = 0; i < passes.size(); ++i) s << "  " << i + 1 << ". " << passes[i] << "\n";
  if (!line_width_note.empty()) s << "  (" << line_width_note << ")\n";
  if (!back_face_note.empty()) s << "  (" << back_face_note << ")\n";
  if (!edge_classification) {
    s << (backface_silhouettes ? "  (no edge classification: no creases, boundaries or extracted silhouettes)\n"
                               : "  (no edge classification: the case draws no lines)\n");
  }
  if (!stripe_table) s << "  (no stripe table: not a metal model)\n";
  return s.str();
}

RenderPlan plan_case(const suite::CaseSpec& spec, bool normals_can_vanish) {
  RenderPlan p;
  p.model = std::string(lighting::model_name(spec.lighting));
  const lighting::ModelNeeds needs = lighting::model_needs(spec.lighting);
  p.per_vertex = spec.per_vertex || needs.per_vertex;
  p.face_normal_fallback = normals_can_vanish;
  p.highlight_pass = needs.highlight_pass;
  p.stripe_table = needs.stripe_table;
  p.silhouettes = spec.edges.silhouettes && spec.edges.silhouette_width > 0.0;
  p.boundaries = spec.edges.boundaries && spec.edges.boundary_width > 0.0;
  p.creases = spec.edges.creases && spec.edges.crease_width > 0.0;
  p.silhouette_method = spec.edges.silhouette_method;
  const bool exact = p.silhouette_method == scene::SilhouetteMethod::exact;
  p.silhouette_extraction = p.silhouettes && exact;
  p.backface_silhouettes = p.silhouettes && !exact;
  p.capsule_lines = p.creases || p.boundaries || p.silhouette_extraction;
  p.edge_classification = p.capsule_lines;
  p.target = {spec.width, spec.height, spec.color_format, scene::DepthFormat::d24, spec.samples};
  p.passes.push_back("clear to the background colour");
  if (spec.shader) {
    // The user's program draws the surface as it is written; the model is
    // what the truth renders and what it is judged against.
    p.user_shader = spec.shader->describe();
    p.stripe_table = false;
    p.highlight_pass = false;
    p.passes.push_back("surface: the user's shader " + p.user_shader + " (judged against " + p.model + ")");
  } else {
    p.passes.push_back(std::string("surface: ") + p.model + (p.per_vertex ? " per vertex (Gouraud)" : " per pixel") +
                       (p.stripe_table ? ", stripe table bound" : "") +
                       (p.face_normal_fallback ? ", face-normal fallback"
                                               : ", no normal fallback (normals cannot vanish)"));
  }
  if (p.highlight_pass) p.passes.push_back("highlights: second surface pass, blended");
  if (p.capsule_lines) {
    std::string l = "lines:";
    if (p.creases) l += " creases";
    if (p.silhouette_extraction) l += " silhouettes (extracted for this view)";
    if (p.boundaries) l += " boundaries";
    p.passes.push_back(l);
  }
  if (p.backface_silhouettes) {
    const double w = spec.edges.silhouette_width;
    const float factor = render::BackfaceSilhouettePass::offset_factor(p.silhouette_method, float(w));
    std::string offset;
    if (p.silhouette_method == scene::SilhouetteMethod::backface_lines) {
      offset = printf_text("silhouettes: back faces as %g px lines (glPolygonMode GL_LINE, glLineWidth), "
                           "glPolygonOffset(%g, -1), depth GL_LEQUAL, no extraction",
                           w, double(factor));
    } else {
      offset = printf_text("silhouettes: back faces filled, glPolygonOffset(%g, -1) for %g px, depth GL_LEQUAL, "
                           "no extraction",
                           double(factor), w);
    }
    p.passes.push_back(offset);
  }
  if (p.target.samples > 1) p.passes.push_back("resolve multisample target");
  p.passes.push_back("read back");
  return p;
}

models::Mesh load_case_mesh(const suite::ModelSpec& model, const MeshCache* cache, std::string* cache_key,
                            std::optional<bool>* normals_can_vanish) {
  if (cache_key) cache_key->clear();
  if (!model.file.empty()) {
    models::ImportOptions options;
    options.fix_winding = model.fix_winding;
    options.normals = model.normals;
    std::string key;
    if (cache) {
      {
        const profile::Scope timed(profile::Stage::mesh_cache);
        key = MeshCache::mesh_key(model.file, options);
      }
      if (!key.empty()) {
        std::string why;
        if (std::optional<CachedMesh> m = cache->load_mesh(key, &why)) {
          if (cache_key) *cache_key = key;
          if (normals_can_vanish) *normals_can_vanish = m->normals_can_vanish;
          return std::move(m->mesh);
        }
        if (!why.empty()) std::fprintf(stderr, "warning: mesh cache: %s; rebuilt\n", why.c_str());
      }
    }
    models::Mesh mesh = [&] {
      const profile::Scope timed(profile::Stage::mesh_import);
      return models::import_mesh(model.file, options);
    }();
    if (!key.empty()) {
      const bool can_vanish = [&] {
        const profile::Scope timed(profile::Stage::mesh_checks);
        return models::interpolated_normals_can_vanish(mesh);
      }();
      cache->store_mesh(key, mesh, can_vanish);
      if (cache_key) *cache_key = key;
      if (normals_can_vanish) *normals_can_vanish = can_vanish;
    }
    return mesh;
  }
  const profile::Scope timed(profile::Stage::mesh_generate);
  return models::make_procedural(model.procedural, suite::procedural_params(model));
}

models::EdgeClassification case_edges(const models::Mesh& mesh, const models::EdgeOptions& options,
                                      const MeshCache* cache, const std::string& mesh_key) {
  if (!cache || mesh_key.empty()) return models::classify_edges(mesh, options);
  const std::string key = MeshCache::edges_key(mesh_key, options);
  std::string why;
  if (std::optional<models::EdgeClassification> e = cache->load_edges(key, &why)) return std::move(*e);
  if (!why.empty()) std::fprintf(stderr, "warning: mesh cache: %s; rebuilt\n", why.c_str());
  models::EdgeClassification e = models::classify_edges(mesh, options);
  cache->store_edges(key, e);
  return e;
}

CaseView case_view(const suite::CaseSpec& spec, const models::Mesh& mesh) {
  const profile::Scope timed(profile::Stage::mesh_checks);
  CaseView v;
  v.model = spec.transform.matrix();
  const models::Bounds b = mesh.bounds();
  models::Bounds world{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())};
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
    const glm::vec3 p(glm::dvec3(v.model * glm::dvec4(corner, 1.0)));
    world.min = glm::min(world.min, p);
    world.max = glm::max(world.max, p);
  }
  // Frame the farthest vertex from the box centre: tighter than the box's own
  // sphere. In bands on the hardware's threads (each vertex's distance is
  // computed as on one, and the largest is the largest in any order): on one
  // thread a 2.6M-vertex mesh took about 12 ms of the main thread a case.
  const glm::dvec3 centre(world.center());
  const auto farthest = [&](std::size_t first, std::size_t last) {
    double r = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      r = std::max(r, glm::length(glm::dvec3(v.model * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0)) - centre));
    }
    return r;
  };
  const std::vector<double> band_radius = band_results(mesh.positions.size(), farthest);
  const double radius = *std::max_element(band_radius.begin(), band_radius.end());
  v.camera = scene::fit_camera(world, spec.camera, double(spec.width) / double(spec.height), radius);
  v.center = centre;
  v.radius = radius;
  v.light = spec.light ? *spec.light : scene::paper_light_direction(v.camera);
  return v;
}

models::EdgeSegments case_lines(const suite::CaseSpec& spec, const models::EdgeClassification& edges,
                                const CaseView& view) {
  models::ViewPoint world;
  world.orthographic = view.camera.orthographic;
  world.eye = view.camera.eye;
  world.direction = view.camera.gaze;
  models::EdgeSegments s = models::extract_edges(edges, models::to_object_space(world, view.model));
  const RenderPlan plan = plan_case(spec);
  if (!plan.silhouettes) s.silhouettes.clear();
  if (!plan.boundaries) s.boundaries.clear();
  if (!plan.creases) s.creases.clear();
  return s;
}

GlCaseRenderer::GlCaseRenderer(gl::Context& context) : context_(&context) {}
GlCaseRenderer::GlCaseRenderer() = default;
GlCaseRenderer::~GlCaseRenderer() = default;

gl::Context& GlCaseRenderer::gl_context() {
  if (!context_) throw Error(ExitCode::internal, "the case renderer has no GL context (opened without one)");
  return *context_;
}

namespace {

// A model's entry's mesh-derived fields, once (whether its normals can
// vanish only where the mesh cache did not say).
template <typename Entry>
void measure_mesh(Entry& e, std::optional<bool> normals_can_vanish = std::nullopt) {
  const profile::Scope timed(profile::Stage::mesh_checks);
  e.normals_can_vanish = normals_can_vanish ? *normals_can_vanish : models::interpolated_normals_can_vanish(e.mesh);
  e.bounds = e.mesh.bounds();
}

}  // namespace

GlCaseRenderer::ModelEntry& GlCaseRenderer::model_entry(const suite::ModelSpec& model) {
  std::lock_guard<std::mutex> lock(models_mutex_);
  const std::string key = model.describe();
  auto it = models_.find(key);
  if (it == models_.end()) {
    ModelEntry e;
    std::optional<bool> normals_can_vanish;
    e.mesh = load_case_mesh(model, mesh_cache_ ? &*mesh_cache_ : nullptr, &e.cache_key, &normals_can_vanish);
    measure_mesh(e, normals_can_vanish);
    ++counts_.meshes_loaded;
    it = models_.emplace(key, std::move(e)).first;
  }
  return it->second;
}

const models::Mesh& GlCaseRenderer::adopt_mesh(const suite::ModelSpec& model, models::Mesh mesh) {
  std::lock_guard<std::mutex> lock(models_mutex_);
  const std::string key = model.describe();
  if (models_.count(key)) throw Error(ExitCode::internal, "adopt_mesh: model " + key + " already has a mesh");
  ModelEntry e;
  e.mesh = std::move(mesh);
  measure_mesh(e);
  return models_.emplace(key, std::move(e)).first->second.mesh;
}

const models::Mesh& GlCaseRenderer::mesh(const suite::ModelSpec& model) { return model_entry(model).mesh; }

std::string GlCaseRenderer::back_faces_seen(const ModelEntry& entry, const CaseView& view) {
  return render::back_faces_seen_reason(entry.mesh.closed_outward, entry.bounds, view.model, view.camera);
}

RenderPlan GlCaseRenderer::plan(const suite::CaseSpec& spec) {
  ModelEntry& entry = model_entry(spec.model);
  RenderPlan p = plan_case(spec, entry.normals_can_vanish);
  if (spec.shader) {
    p.back_face_note = "back faces drawn: the user's shader draws every face";
  } else if (const std::string why = back_faces_seen(entry, case_view(spec, entry.mesh)); why.empty()) {
    p.back_face_note = "back faces culled in the surface passes: the mesh is closed and wound outward, its box "
                       "beyond the near plane, the model transform not mirrored";
  } else {
    p.back_face_note = "back faces drawn in the surface passes: " + why;
  }
  if (context_ && p.backface_silhouettes && p.silhouette_method == scene::SilhouetteMethod::backface_lines) {
    context_->make_current();
    const render::LineWidthLimits limits = render::query_line_width_limits();
    const float requested = float(spec.edges.silhouette_width);
    const float drawn = render::drawn_line_width(requested, limits, spec.samples);
    if (spec.samples > 1) {
      p.line_width_note =
          printf_text("glLineWidth %g: %s %g px (GL_SMOOTH_LINE_WIDTH_RANGE %g..%g, multisampled lines)",
                      double(requested), drawn == requested ? "drawn at" : "CLAMPED to", double(drawn),
                      double(limits.smooth_min), double(limits.smooth_max));
    } else {
      p.line_width_note = printf_text(
          "glLineWidth %g: %s %g px (GL_ALIASED_LINE_WIDTH_RANGE %g..%g; aliased lines round to whole pixels)",
          double(requested), drawn == requested ? "drawn at" : "ROUNDED/CLAMPED to", double(drawn),
          double(limits.aliased_min), double(limits.aliased_max));
    }
  }
  return p;
}

const models::EdgeClassification& GlCaseRenderer::edges(const suite::ModelSpec& model, double crease_angle_degrees) {
  ModelEntry& e = model_entry(model);
  std::lock_guard<std::mutex> lock(models_mutex_);
  auto it = e.edges.find(crease_angle_degrees);
  if (it == e.edges.end()) {
    models::EdgeOptions o;
    o.crease_angle_degrees = crease_angle_degrees;
    it = e.edges.emplace(crease_angle_degrees, case_edges(e.mesh, o, mesh_cache_ ? &*mesh_cache_ : nullptr, e.cache_key))
             .first;
    ++counts_.edge_classifications;
  }
  return it->second;
}

const render::Program& GlCaseRenderer::program(const suite::CaseSpec& spec, const RenderPlan& plan) {
  render::ModelProgramOptions options;
  options.per_vertex = plan.per_vertex;
  options.srgb_output = spec.srgb_output;
  options.face_normal_fallback = plan.face_normal_fallback;
  const render::ModelProgramKey key = render::model_program_key(spec.lighting, options);
  auto it = programs_.find(key);
  if (it != programs_.end()) profile::hit(profile::Stage::program_compile);
  if (it == programs_.end()) {
    const profile::Scope timed(profile::Stage::program_compile);
    it = programs_.emplace(key, render::build_model_program(spec.lighting, options)).first;
    ++counts_.programs_built;
  }
  return it->second;
}

const render::UserProgram& GlCaseRenderer::user_program(const scene::UserShaderSpec& shader) {
  const std::string key = shader.vertex_source.text + '\0' + shader.fragment_source.text + '\0' +
                          shader.position_attribute + '\0' + shader.normal_attribute + '\0' + shader.output;
  auto it = user_programs_.find(key);
  if (it == user_programs_.end()) {
    gl_context().make_current();
    it = user_programs_.emplace(key, render::UserProgram(shader)).first;
    ++counts_.programs_built;
  }
  return it->second;
}

void GlCaseRenderer::prepare(const suite::CaseSpec& spec) {
  if (!spec.shader) return;
  gl_context().make_current();
  try {
    shader_warnings_[spec.name] = user_program(*spec.shader).check_bindings(*spec.shader, spec.lighting);
  } catch (const Error&) {
    // A failed compile also reached KHR_debug; the error says it with the user's file:line.
    (void)gl_context().take_debug_messages();
    throw;
  }
}

std::vector<std::string> GlCaseRenderer::case_warnings(const suite::CaseSpec& spec) {
  std::vector<std::string> w = mesh(spec.model).warnings;
  if (auto it = shader_warnings_.find(spec.name); it != shader_warnings_.end()) {
    w.insert(w.end(), it->second.begin(), it->second.end());
  }
  return w;
}

render::RenderTarget& GlCaseRenderer::target(const scene::TargetSpec& spec) {
  if (!target_ || target_->spec() != spec) {
    target_.reset();
    target_ = std::make_unique<render::RenderTarget>(spec);
    ++counts_.targets_made;
    if (target_->allocated_samples() > 1) ++counts_.multisample_targets_made;
  }
  return *target_;
}

std::vector<glm::dvec2> GlCaseRenderer::sample_positions(int samples) {
  gl_context().make_current();
  if (samples <= 1) return {glm::dvec2(0.5, 0.5)};
  render::RenderTarget probe({4, 4, scene::ColorFormat::rgba8, scene::DepthFormat::none, samples});
  probe.bind_for_drawing();
  std::vector<glm::dvec2> out;
  for (int i = 0; i < samples; ++i) {
    GLfloat p[2] = {0.5f, 0.5f};
    glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), p);
    out.emplace_back(double(p[0]), 1.0 - double(p[1]));  // GL's y points up within the pixel
  }
  check_errors("glGetMultisamplefv(GL_SAMPLE_POSITION)");
  return out;
}

ImageF GlCaseRenderer::render(const suite::CaseSpec& spec) {
  gl_context().make_current();
  gl_context().take_debug_messages();
  ModelEntry& entry = model_entry(spec.model);
  const RenderPlan plan = plan_case(spec, entry.normals_can_vanish);
  if (!entry.gpu) {
    const profile::Scope timed(profile::Stage::upload);
    entry.gpu = std::make_unique<render::GpuMesh>(entry.mesh);
    ++counts_.meshes_uploaded;
  }
  const CaseView view = case_view(spec, entry.mesh);
  render::RenderTarget& t = target(plan.target);
  if (spec.shader && !shader_warnings_.count(spec.name)) prepare(spec);
  const render::Program* prog = spec.shader ? nullptr : &program(spec, plan);

  // The case's edge work (its classification, from the mesh cache or
  // computed, then this view's silhouettes) runs on a second thread while
  // this one draws the surface: llvmpipe's front end (vertex shading and
  // binning) is single-threaded, so a big draw leaves the second core partly
  // idle. It touches no GL and reads the model's entry only through edges(),
  // under models_mutex_. Joined before the line pass (and, through the
  // future's destructor, before spec and view go on any other way out); its
  // stages are another thread's in the profile, the join is the main
  // thread's `wait`.
  const auto lines_of_view = [this, &spec, &view] {
    return case_lines(spec, edges(spec.model, spec.edges.crease_angle_degrees), view);
  };
  std::future<models::EdgeSegments> lines_ahead;
  if (plan.capsule_lines) {
    const int case_index = profile::current_case();
    try {
      lines_ahead = std::async(std::launch::async, [&lines_of_view, case_index] {
        const profile::CaseScope in_case(case_index);
        return lines_of_view();
      });
    } catch (const std::system_error&) {
      // No thread to be had: the lines are found after the draw, on this one.
    }
  }

  std::optional<profile::Scope> stage(std::in_place, profile::Stage::draw);
  t.bind_for_drawing();
  glDisable(GL_BLEND);
  glClearColor(float(spec.background.x), float(spec.background.y), float(spec.background.z),
               float(spec.background.w));
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  render::SurfaceFrame frame;
  frame.model = view.model;
  frame.camera = view.camera;
  frame.light_direction = view.light;
  frame.cull_back_faces = back_faces_seen(entry, view).empty();
  if (spec.shader) {
    render::UserFrame user;
    user.model = view.model;
    user.camera = view.camera;
    user.light_direction = view.light;
    user.scene_center = view.center;
    user.scene_radius = view.radius;
    user.width = spec.width;
    user.height = spec.height;
    user_program(*spec.shader).draw(*spec.shader, spec.lighting, *entry.gpu, user);
    ++counts_.surface_draws;  // UserProgram::draw issues one mesh draw
  } else {
    const render::ModelDraw surface = render::draw_model(*prog, *entry.gpu, frame, spec.lighting);
    counts_.surface_draws += surface.mesh_draws;
    if (surface.stripe_entries > 0) ++counts_.stripe_tables_bound;
  }
  // With --profile, GL's queued work is charged to the stage that queued it.
  if (profile::enabled()) glFinish();
  stage.reset();

  if (plan.capsule_lines) {
    models::EdgeSegments segments = [&] {
      if (!lines_ahead.valid()) return lines_of_view();
      const profile::Scope waiting(profile::Stage::wait);
      return lines_ahead.get();
    }();
    const profile::Scope timed(profile::Stage::lines);
    if (!plan.silhouette_extraction) segments.silhouettes.clear();  // the back-face pass draws them
    if (!lines_) lines_ = std::make_unique<render::LinePass>();
    render::LineStyle style;
    style.silhouette_width = float(spec.edges.silhouette_width);
    style.boundary_width = float(spec.edges.boundary_width);
    style.crease_width = float(spec.edges.crease_width);
    style.color = glm::vec3(spec.edges.color);
    if (lines_->draw(segments, view.camera, view.model, plan.target, style) > 0) ++counts_.line_passes_drawn;
    if (profile::enabled()) glFinish();
  }
  if (plan.backface_silhouettes) {
    // After the line pass: it copies the surface depth, which this pass
    // leaves alone (no depth writes), and with one line colour the order
    // does not change the image.
    const profile::Scope timed(profile::Stage::lines);
    if (!backfaces_) backfaces_ = std::make_unique<render::BackfaceSilhouettePass>();
    render::BackfaceStyle style;
    style.method = plan.silhouette_method;
    style.width = float(spec.edges.silhouette_width);
    style.color = glm::vec3(spec.edges.color);
    if (backfaces_->draw(*entry.gpu, frame, plan.target, style) > 0) ++counts_.backface_passes_drawn;
    if (profile::enabled()) glFinish();
  }
  ImageF image = t.read_float();
  check_errors(("rendering case " + spec.name).c_str());
  for (const gl::DebugMessage& m : gl_context().take_debug_messages()) {
    if (m.type == "error") throw Error(ExitCode::case_error, "case " + spec.name + ": GL debug error: " + m.text);
    // --gl-debug: everything else is shown, not judged.
    std::fprintf(stderr, "GL debug [%s/%s/%s] case %s: %s\n", m.source.c_str(), m.type.c_str(), m.severity.c_str(),
                 spec.name.c_str(), m.text.c_str());
  }
  return image;
}

}  // namespace gooch::runner
