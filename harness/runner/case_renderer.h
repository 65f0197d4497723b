#pragma once
// Renders the cases of a suite through GL: the render plan of a case (only
// the passes it needs), and the caches that make a suite cost one process:
// meshes, uploaded buffers and edge adjacency built once per model, programs
// compiled once per variant, the render target reused while its spec holds.

#include <map>
#include <mutex>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "harness/gl/context.h"
#include "harness/image/image.h"
#include "harness/scene/camera.h"
#include "harness/render/backface_silhouette_pass.h"
#include "harness/render/gpu_mesh.h"
#include "harness/render/lighting_binding.h"
#include "harness/render/line_pass.h"
#include "harness/render/program.h"
#include "harness/render/render_target.h"
#include "harness/render/user_program.h"
#include "harness/runner/mesh_cache.h"
#include "harness/suite/case_spec.h"
#include "models/edge_extraction.h"
#include "models/mesh.h"

namespace gooch::runner {

// What one case needs, decided from the case (and its mesh's normals)
// before any GL call.
struct RenderPlan {
  std::string model;            // lighting model name
  bool per_vertex = false;      // Gouraud variant of the surface program
  std::string user_shader;      // the user's program draws the surface (its files), or empty
  bool face_normal_fallback = true;  // only for meshes whose interpolated normals can vanish
  bool highlight_pass = false;  // second, blended surface pass (two_light)
  bool stripe_table = false;    // metal's stripe uniforms
  bool silhouettes = false, boundaries = false, creases = false;  // line classes drawn
  scene::SilhouetteMethod silhouette_method = scene::SilhouetteMethod::exact;  // edges.method
  bool edge_classification = false;  // adjacency needed (creases, boundaries, exact silhouettes)
  bool silhouette_extraction = false;  // per-view silhouette search (exact silhouettes)
  bool capsule_lines = false;          // the line pass (line_pass.h) draws some class
  bool backface_silhouettes = false;   // the back-face pass (backface_silhouette_pass.h) draws the silhouettes
  // With the context known (GlCaseRenderer::plan): the width GL draws
  // backface_lines at, and whether GL clamped or rounded the requested width.
  std::string line_width_note;
  // With the mesh known (GlCaseRenderer::plan): whether the surface passes
  // cull back faces (render::back_faces_hidden) and why not where they do
  // not; empty where the mesh was not consulted.
  std::string back_face_note;
  scene::TargetSpec target;    // samples 1 means no multisample storage and no resolve
  std::vector<std::string> passes;  // in order, for --explain

  bool lines() const { return silhouettes || boundaries || creases; }
  std::string describe() const;
};

// `normals_can_vanish`: models::interpolated_normals_can_vanish of the
// case's mesh; true (the fallback compiled in) where it is not known.
RenderPlan plan_case(const suite::CaseSpec& spec, bool normals_can_vanish = true);

// The camera and light a case is drawn with (shared with the ground truth).
struct CaseView {
  glm::dmat4 model{1.0};
  scene::Camera camera;
  glm::dvec3 light{0.0, 0.0, 1.0};
  glm::dvec3 center{0.0};  // of the framed model, world space
  double radius = 1.0;     // its farthest vertex from `center`
};
CaseView case_view(const suite::CaseSpec& spec, const models::Mesh& mesh);

// Loads or generates the case's mesh (procedural or file). With `cache`, an
// imported mesh is read from it when it holds this file's bytes under these
// options, and stored in it after an import; `cache_key` (when given)
// receives the key ("" for procedural meshes). Through the cache,
// `normals_can_vanish` (when given) receives
// models::interpolated_normals_can_vanish of the mesh, kept with it (computed
// once, before the store); it is left alone otherwise.
models::Mesh load_case_mesh(const suite::ModelSpec& model, const MeshCache* cache = nullptr,
                            std::string* cache_key = nullptr, std::optional<bool>* normals_can_vanish = nullptr);

// The edge classification of a mesh, through `cache` where `mesh_key` is set.
models::EdgeClassification case_edges(const models::Mesh& mesh, const models::EdgeOptions& options,
                                      const MeshCache* cache, const std::string& mesh_key);

// The line segments of the case's edge classes for its view (object space).
models::EdgeSegments case_lines(const suite::CaseSpec& spec, const models::EdgeClassification& edges,
                                const CaseView& view);

class GlCaseRenderer {
 public:
  explicit GlCaseRenderer(gl::Context& context);
  // Without a GL context (check --images, which renders nothing): meshes,
  // edges, plans (without GL's line width note) and warnings work; render,
  // sample_positions, prepare and context() throw gooch::Error
  // (ExitCode::internal: a caller that should have opened a context).
  GlCaseRenderer();
  ~GlCaseRenderer();
  bool has_context() const { return context_ != nullptr; }

  // Renders one case; throws gooch::Error on any GL error or KHR_debug
  // error message during the render.
  ImageF render(const suite::CaseSpec& spec);

  // Where GL puts the samples of a `samples`-sample target (GL_SAMPLE_POSITION),
  // as offsets in [0,1)^2 with y down, the image's orientation.
  std::vector<glm::dvec2> sample_positions(int samples);

  // The case's plan with its mesh known (loads the mesh).
  RenderPlan plan(const suite::CaseSpec& spec);

  // Builds the user program of a case with a `shader` (cached) and checks
  // its bindings against it; throws gooch::Error(ExitCode::input) naming the
  // suite's file:line. run_suite calls it for every such case before it
  // renders any, so that a bad binding renders nothing. A no-op for other
  // cases.
  void prepare(const suite::CaseSpec& spec);
  // What the user should know about a case's result: its mesh's warnings
  // and its shader's (bindings of no active uniform).
  std::vector<std::string> case_warnings(const suite::CaseSpec& spec);

  // Cached per model (key: ModelSpec::describe()).
  const models::Mesh& mesh(const suite::ModelSpec& model);
  // Takes `mesh` as the mesh of `model`, which is then not loaded: `gooch
  // bench --scale` hands it icospheres past the levels a suite accepts
  // (models::make_procedural_past_suite_levels). Throws gooch::Error
  // (ExitCode::internal) when `model` already has a mesh here. Returns the
  // mesh as kept.
  const models::Mesh& adopt_mesh(const suite::ModelSpec& model, models::Mesh mesh);
  const models::EdgeClassification& edges(const suite::ModelSpec& model, double crease_angle_degrees);

  // What the renderer made and drew, counted where the GL work is done (the
  // passes' own draw calls, GL's answer for the samples allocated), not
  // from the plan: tests of the plan and the caches compare the two.
  struct Counts {
    int meshes_loaded = 0, meshes_uploaded = 0, edge_classifications = 0, programs_built = 0, targets_made = 0;
    int multisample_targets_made = 0;  // GL allocated more than one sample
    int surface_draws = 0;             // mesh draws of the surface passes (two with a highlight pass)
    int stripe_tables_bound = 0;       // surface passes that uploaded a stripe table
    int line_passes_drawn = 0;         // line passes that issued a draw (segments of some class and width)
    int backface_passes_drawn = 0;     // back-face silhouette passes that issued a draw
  };
  // Imported meshes and their edges kept across runs (mesh_cache.h); none by default.
  // An empty folder: no cache.
  void set_mesh_cache(std::filesystem::path folder) {
    if (folder.empty()) {
      mesh_cache_.reset();
    } else {
      mesh_cache_.emplace(std::move(folder));
    }
  }
  const Counts& counts() const { return counts_; }
  gl::Context& context() { return gl_context(); }

 private:
  struct ModelEntry {
    models::Mesh mesh;
    std::string cache_key;  // MeshCache::mesh_key of an imported mesh when a cache is set
    bool normals_can_vanish = true;  // models::interpolated_normals_can_vanish, once
    models::Bounds bounds;           // of the mesh, once (back-face culling: render::back_faces_hidden)
    std::unique_ptr<render::GpuMesh> gpu;
    std::map<double, models::EdgeClassification> edges;
  };
  ModelEntry& model_entry(const suite::ModelSpec& model);
  // Why back faces may be seen in the case's surface passes, or "" where
  // they are culled (render::back_faces_seen_reason of its mesh and view).
  static std::string back_faces_seen(const ModelEntry& entry, const CaseView& view);
  const render::Program& program(const suite::CaseSpec& spec, const RenderPlan& plan);
  const render::UserProgram& user_program(const scene::UserShaderSpec& shader);
  render::RenderTarget& target(const scene::TargetSpec& spec);

  gl::Context& gl_context();
  gl::Context* context_ = nullptr;
  std::map<std::string, ModelEntry> models_;
  std::map<render::ModelProgramKey, render::Program> programs_;
  std::map<std::string, render::UserProgram> user_programs_;        // key: sources, attribute and output names
  std::map<std::string, std::vector<std::string>> shader_warnings_;  // case name -> its bindings' warnings
  std::unique_ptr<render::RenderTarget> target_;
  std::unique_ptr<render::LinePass> lines_;
  std::unique_ptr<render::BackfaceSilhouettePass> backfaces_;
  Counts counts_;
  std::optional<MeshCache> mesh_cache_;
  // Guards models_ and the edge caches: the ground truth of a case reads
  // them from the worker thread while the next case renders.
  std::mutex models_mutex_;
};

}  // namespace gooch::runner
