#pragma once
// The ground truth of a case (harness/truth): the same mesh, camera, light
// and edge lines as the GL render, shaded by the lighting model's CPU twin in
// double precision, supersampled spp times a pixel. Truth images are cached
// on disk by a content hash of everything they depend on.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/image/image.h"
#include "harness/suite/case_spec.h"
#include "harness/truth/truth_renderer.h"
#include "models/edge_extraction.h"
#include "models/mesh.h"

namespace gooch::runner {

struct TruthSettings {
  int spp = 16;                       // n*n stratified samples a pixel
  // Sample offsets per MSAA sample count (1, 2, 4), y down: when the case's
  // count is here, the truth samples exactly where GL does instead of spp.
  std::map<int, std::vector<glm::dvec2>> sample_positions;
  bool analytic_sphere = false;       // ray-trace the exact sphere instead of the mesh (sphere models only)
  std::filesystem::path cache_dir;    // empty: no cache
};

// Refuses (gooch::Error, ExitCode::unsupported, naming the case and the
// numbers) a case whose ground truth would pass the truth's caps
// (truth::kMaxTruthSpp, scene::kMaxImageSamples) at `settings`: called for
// every case before any is traced, so a run over the caps does nothing.
void check_truth_budget(const suite::CaseSpec& spec, const TruthSettings& settings);
// The same for a command's option `option` = `spp` over `cases`, before
// anything is traced or written: spp above truth::kMaxTruthSpp names the
// option; 0 samples where GL does (as many a pixel as the case's MSAA).
void check_truth_caps(const char* option, int spp, const std::vector<const suite::CaseSpec*>& cases);

// The renderer's options for the case: its size and background, and the
// sampling of `settings` (GL's sample positions for its sample count, when
// known, else spp on a regular grid).
truth::TruthOptions case_truth_options(const suite::CaseSpec& spec, const TruthSettings& settings);

// Everything a case's truth image depends on, each a field of visit(): the
// cache key is their hash (case_hash.h), so a field added here is part of it.
struct TruthInputs {
  suite::CaseSpec spec;           // less its name, caption, reference and tolerances (which judge, not draw)
  const models::Mesh* mesh = nullptr;
  truth::TruthOptions options;    // as the renderer gets them, threads 0 (they do not change the image)
  bool analytic_sphere = false;
  std::string jitter = truth::kTruthJitter;
  std::string tool_version = GOOCH_VERSION;

  template <typename F>
  void visit(F&& f) const {
    f("spec", spec);
    f("mesh", mesh);
    f("options", options);
    f("analytic_sphere", analytic_sphere);
    f("jitter", jitter);
    f("tool_version", tool_version);
  }
};
TruthInputs truth_inputs(const suite::CaseSpec& spec, const models::Mesh& mesh, const TruthSettings& settings);

// `edges` may be null when the case draws no lines.
ImageF render_case_truth(const suite::CaseSpec& spec, const models::Mesh& mesh,
                         const models::EdgeClassification* edges, const TruthSettings& settings);

// What the truth knows of each pixel, to say where a render departs from
// the model: the class of the surface at the pixel's centre, as the truth
// traces it (one sample a pixel, the same mesh, camera, light and lines).
// Stored as the red channel of the region map (render_case_regions).
enum class TruthRegion : int {
  background = 0,
  lit = 1,         // l.n > 0
  dark = 2,        // l.n <= 0
  highlight = 3,   // the model's Phong term ks (r.v)^p at least 1/255 (models with ks and exponent)
  silhouette = 4,  // n.v < kSilhouetteCosine: the surface seen edge-on
  lines = 5,       // an edge line covers the centre
};
inline constexpr double kSilhouetteCosine = 0.15;  // about 81 degrees from the view direction
inline constexpr int kRegionCount = 6;
const char* region_name(TruthRegion r);  // "lit side (l.n > 0)", ...

// The region map of a case: red holds TruthRegion per pixel (the class of
// the surface at the pixel's centre; silhouette first, then highlight, then
// the side of the terminator). Cached beside the truth image with the same
// key (suffix ".regions.exr").
ImageF render_case_regions(const suite::CaseSpec& spec, const models::Mesh& mesh,
                           const models::EdgeClassification* edges, const TruthSettings& settings);

// Where the failing pixels of `mask` (compare::error_mask: red where a
// pixel fails) lie in `regions`: each region's share of them and of their
// error (the largest channel difference of `actual` and `expected`), the
// region with the most error first, as "fails on the dark side (l.n <= 0):
// 49% of failing pixels, 72% of their error; lit side (l.n > 0) 40%, 25%".
// Regions under 1% of both are left out. Empty when no pixel fails.
std::string failing_regions(const ImageF& regions, const ImageF& mask, const ImageF& actual, const ImageF& expected);
// The region map in colours for the report (lit warm, dark cool, highlight
// white, silhouette magenta, lines black, background grey).
ImageF region_colours(const ImageF& regions);

// The cache key: hash_fields(truth_inputs(...)) (case_hash.h).
std::string truth_cache_key(const suite::CaseSpec& spec, const models::Mesh& mesh, const TruthSettings& settings);

}  // namespace gooch::runner
