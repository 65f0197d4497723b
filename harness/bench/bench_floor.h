#pragma once
// The constant-colour floor of `gooch bench` (bench.h): a case's mesh, view
// and target drawn with one colour (harness/bench/constant.frag) in as many
// surface passes as the case draws, with the same depth test, culling and
// blend, so that a configuration's time over the floor's is what its shading
// costs and not its passes. And the clear-only floor: the target cleared and
// read back.

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "harness/render/gpu_mesh.h"
#include "harness/render/program.h"
#include "harness/render/render_target.h"
#include "harness/suite/case_spec.h"
#include "models/mesh.h"

namespace gooch::bench {

// The floors' GL objects: the constant-colour program, uploaded meshes per
// model, and a render target kept while its spec holds. Needs a current
// context from construction on.
class FloorRenderer {
 public:
  FloorRenderer();

  // One frame of the constant-colour floor: the case's geometry and target,
  // one colour, in as many surface passes as the case draws with the same
  // depth test and blend: a model with a highlight pass (SIG98 section 6's
  // two-light approximation, lighting_binding.h draw_model) is compared with
  // a floor that also draws the mesh a second time, blended
  // (render::draw_highlight_blend), so its cost is the shading's and not the
  // second pass's. `mesh` must outlive the frame.
  std::function<void()> constant_frame(const suite::CaseSpec& spec, const models::Mesh& mesh);

  // One clear-only frame: the case's target cleared and read back.
  std::function<void()> clear_frame(const suite::CaseSpec& spec);

 private:
  const render::GpuMesh& upload(const suite::ModelSpec& model, const models::Mesh& mesh);
  render::RenderTarget& target(const suite::CaseSpec& spec);

  render::Program constant_;
  std::map<std::string, std::unique_ptr<render::GpuMesh>> meshes_;
  std::unique_ptr<render::RenderTarget> target_;
};

}  // namespace gooch::bench
