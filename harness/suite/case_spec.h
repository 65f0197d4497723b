#pragma once
// A case of a suite, fully resolved: suite defaults merged with the case's
// own keys, every value checked. This is the whole input of one render.

#include <filesystem>
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/compare/image_compare.h"
#include "harness/scene/camera.h"
#include "harness/scene/silhouette_method.h"
#include "harness/scene/target_spec.h"
#include "harness/scene/user_shader.h"
#include "lighting/models.h"
#include "models/mesh_import.h"
#include "models/procedural.h"

namespace gooch::suite {

struct ModelSpec {
  std::string procedural;                 // a procedural model name, or empty
  std::filesystem::path file;             // a mesh file (absolute), or empty
  int tessellation = 0;                   // 0: the model's default
  std::map<std::string, double> options;  // further numeric options of the procedural model
  bool fix_winding = false;               // a mesh file: reverse faces wound inward (models/mesh_sanity.h)
  // A mesh file: which normals shade it (models/mesh_import.h, NormalsPolicy).
  models::NormalsPolicy normals = models::NormalsPolicy::automatic;
  std::string describe() const;           // "procedural:teapot(tess=8)" or the file path
  template <typename F>
  void visit(F&& f) const {
    f("procedural", procedural);
    f("file", file);
    f("tessellation", tessellation);
    f("options", options);
    f("fix_winding", fix_winding);
    f("normals", normals);
  }
};

// The generator's parameters of a procedural model: its level and its options
// through the shape's table (models/procedural.h). Throws
// gooch::Error(ExitCode::input) for an option the shape does not take (the
// suite reader refuses those first, with their position).
models::ProceduralParams procedural_params(const ModelSpec& model);

struct TransformSpec {
  glm::dvec3 rotate_degrees{0.0};  // applied x, then y, then z
  double scale = 1.0;
  glm::dvec3 translate{0.0};
  glm::dmat4 matrix() const;
  template <typename F>
  void visit(F&& f) const {
    f("rotate_degrees", rotate_degrees);
    f("scale", scale);
    f("translate", translate);
  }
};

struct EdgeSpec {
  bool silhouettes = false, boundaries = false, creases = false;
  double silhouette_width = 3.0, boundary_width = 3.0, crease_width = 1.5;  // pixels
  double crease_angle_degrees = 40.0;
  glm::dvec3 color{0.0};
  // How silhouettes are found and drawn (harness/scene/silhouette_method.h);
  // the ground truth draws exact silhouettes whatever this says.
  scene::SilhouetteMethod silhouette_method = scene::SilhouetteMethod::exact;
  bool any() const { return silhouettes || boundaries || creases; }
  template <typename F>
  void visit(F&& f) const {
    f("silhouettes", silhouettes);
    f("boundaries", boundaries);
    f("creases", creases);
    f("silhouette_width", silhouette_width);
    f("boundary_width", boundary_width);
    f("crease_width", crease_width);
    f("crease_angle_degrees", crease_angle_degrees);
    f("color", color);
    f("silhouette_method", silhouette_method);
  }
};

// GL against the double-precision ground truth: 8-bit rounding (0.5/255)
// plus float shading (< 1e-5) stays under 1.5/255 inside surfaces; at
// silhouettes and lines 4x MSAA and 16-sample truth coverage differ, which
// a one-pixel position deviation absorbs, with 0.5% of pixels allowed for
// what remains (line ends, sub-pixel features).
inline compare::Tolerance truth_tolerance_default() {
  compare::Tolerance t;
  t.threshold = 1.5 / 255.0;
  t.shift_radius = 1;
  t.max_fraction = 0.005;
  t.hard_max = 1.0;
  return t;
}

// What check does with a case that cannot run as written on the renderer
// it meets (more MSAA samples than GL_MAX_SAMPLES, a GL version or an
// extension it lacks): docs/suite-format.md, "Cases a renderer cannot run".
enum class UnsupportedPolicy {
  error,           // the case's error (exit 4), naming what is missing
  skip,            // status `skip` with the reason (exit 0 if nothing is worse)
  reduce_samples,  // render with the most samples the renderer has, judged only by a keyed baseline
};
const char* to_string(UnsupportedPolicy p);

// What a case needs of the GL context beyond what gooch itself needs.
struct Requirements {
  int gl_major = 0, gl_minor = 0;       // 0.0: any
  std::vector<std::string> extensions;  // "GL_ARB_..."
  bool any() const { return gl_major > 0 || !extensions.empty(); }
  bool operator==(const Requirements&) const = default;
  template <typename F>
  void visit(F&& f) const {
    f("gl_major", gl_major);
    f("gl_minor", gl_minor);
    f("extensions", extensions);
  }
};

struct CaseSpec {
  std::string name;
  // The line of the case's [[case]] header in the suite file, for reports
  // and CI annotations to point at; not a parameter (visit() leaves it out,
  // so moving a case in its file changes no hash).
  int line = 0;
  std::string caption;  // for reports and figure sheets
  ModelSpec model;
  TransformSpec transform;
  scene::CameraSpec camera;
  std::optional<glm::dvec3> light;  // towards the light, world space; nullopt: the paper's (up-right, perpendicular to the gaze)
  lighting::AnyParams lighting;
  bool has_lighting = false;        // set once a table named the lighting model
  bool per_vertex = false;          // Gouraud evaluation (two_light)
  bool srgb_output = false;         // linear shading, sRGB-encoded output
  EdgeSpec edges;
  int width = 512, height = 512;
  int samples = 4;
  scene::ColorFormat color_format = scene::ColorFormat::rgba8;
  glm::dvec4 background{1.0, 1.0, 1.0, 1.0};
  compare::Tolerance tolerance;        // against the stored reference
  compare::Tolerance truth_tolerance = truth_tolerance_default();  // against the ground truth (check --against truth)
  std::filesystem::path reference;  // absolute path of the reference image (the default baseline)
  // Tolerances for renderers whose key starts with the map's key
  // (harness/runner/renderer_key.h): the longest match replaces `tolerance`.
  std::map<std::string, compare::Tolerance> tolerance_for;
  UnsupportedPolicy unsupported = UnsupportedPolicy::error;
  Requirements requires_gl;
  // The user's own shader draws the surface instead of the built-in model's
  // GLSL (docs/suite-format.md, "Your own shader"); `lighting` is then what
  // it is expected to compute, which the ground truth renders.
  std::optional<scene::UserShaderSpec> shader;

  // Every resolved parameter as text, in a stable order, for people: the
  // report and the provenance files show it.
  std::map<std::string, std::string> describe() const;

  // Every field, once, for machines: the incremental check's hash and the
  // truth cache key go through it (harness/core/fields.h), so a field added
  // here is part of both. tests/harness/suite/suite_file_test.cpp pins the
  // count of fields against this list.
  template <typename F>
  void visit(F&& f) const {
    f("name", name);
    f("caption", caption);
    f("model", model);
    f("transform", transform);
    f("camera", camera);
    f("light", light);
    f("lighting", lighting);
    f("has_lighting", has_lighting);
    f("per_vertex", per_vertex);
    f("srgb_output", srgb_output);
    f("edges", edges);
    f("width", width);
    f("height", height);
    f("samples", samples);
    f("color_format", color_format);
    f("background", background);
    f("tolerance", tolerance);
    f("truth_tolerance", truth_tolerance);
    f("reference", reference);
    // Visited only where a case has one, so that the hashes and truth keys
    // of the cases without stay what they were.
    if (shader) f("shader", *shader);
    if (!tolerance_for.empty()) f("tolerance_for", tolerance_for);
    if (unsupported != UnsupportedPolicy::error) f("unsupported", unsupported);
    if (requires_gl.any()) f("requires", requires_gl);
  }
};

// A contact sheet of the main job (`gooch figures`): cases side by side in
// rows, each labelled, mirroring one of the paper's figures.
struct FigureSpec {
  std::string name;     // file stem of the sheet
  std::string title;    // e.g. "SIG98 Fig. 3-5: Phong, solid + highlights + edges, restricted Phong + edges"
  std::string caption;  // what it shows and how to read it
  std::vector<std::vector<std::string>> rows;  // case names, row by row
  // What `gooch figures` measures on each cell's written image and adds to
  // its label: "" nothing, "lightness" the range of CIE L* over the pixels
  // that show the surface alone (harness/runner/figure_measures.h).
  std::string measure;
};

struct Suite {
  std::string name;
  std::string description;
  std::filesystem::path file;  // the suite.toml
  std::filesystem::path dir;   // its folder; relative paths resolve against it
  std::vector<CaseSpec> cases;
  std::vector<FigureSpec> figures;
  const CaseSpec* find(const std::string& case_name) const;
};

}  // namespace gooch::suite
