#pragma once
// The GL side of the lighting registry (lighting/models.h): builds a model's
// program, binds its parameters as uniforms, draws it (both passes for the
// SIG98 section 6 two-light approximation). The shade probe, which evaluates
// a GLSL twin on arbitrary inputs, is shade_probe.h.

#include <compare>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "harness/render/gpu_mesh.h"
#include "harness/render/program.h"
#include "harness/render/surface_pass.h"
#include "lighting/models.h"

namespace gooch::render {

struct ModelProgramOptions {
  bool per_vertex = false;   // Gouraud, even for a model that shades per pixel
  bool srgb_output = false;  // encode with the sRGB transfer function
  bool face_normal_fallback = true;  // as SurfaceVariant (surface_pass.h)

  auto operator<=>(const ModelProgramOptions&) const = default;
};

// What a model's program is built from, and so the key of a cache of them:
// the model's GLSL file and the options as build_model_program applies them
// (per_vertex set where the model shades per vertex anyway). Compared field
// by field (defaulted <=>), so a field added to either struct is part of the
// key.
struct ModelProgramKey {
  std::string model_file;
  ModelProgramOptions options;

  auto operator<=>(const ModelProgramKey&) const = default;
};
ModelProgramKey model_program_key(const lighting::AnyParams& params, const ModelProgramOptions& options = {});

// The surface program of the model: per pixel (surface.vert/.frag), or per
// vertex (surface_gouraud.vert/.frag) when per_vertex is set or the model
// asks for it (model_needs().per_vertex).
Program build_model_program(const lighting::AnyParams& params, const ModelProgramOptions& options = {});

// Checks, once per program, the model's visit() list against what the
// program reads: every field but the model's cpu_only_fields must be an
// active uniform `<block>.<field>` (and metal_stripes[] where the model has a
// stripe table). Throws gooch::Error(ExitCode::internal) naming the program,
// the GLSL file and every field missing: a field renamed on one side only
// would otherwise never reach the shader.
void require_model_uniforms(const Program& program, const lighting::AnyParams& params);

// Uses `program` and sets every field as `<block>.<field>`, plus the stripe
// table (metal_stripes[]) where the model needs one. Throws what the model's
// table throws for invalid parameters (gooch::Error(ExitCode::input)).
// Returns the stripe-table entries it uploaded (0 for a model without one).
int bind_model_params(const Program& program, const lighting::AnyParams& params);

// The two_light model's pass uniform (0: lights and highlights at once, 1:
// the lights, 2: the highlights); nothing for the other models, whose GLSL
// has no such uniform.
void set_two_light_pass(const Program& program, const lighting::AnyParams& params, int pass);

// Binds the parameters and draws the mesh; for a model with a highlight pass
// draws the mesh a second time with depth GL_LEQUAL, depth writes off and
// glBlendFunc(GL_ONE_MINUS_DST_COLOR, GL_ONE), which makes the framebuffer
// hold dst + s*(1 - dst) (lighting/highlight.h). With SRGB_OUTPUT that blend
// happens on encoded values.
// Returns what it did in GL, counted where the calls are made.
struct ModelDraw {
  int mesh_draws = 0;      // 1, or 2 with the highlight pass
  int stripe_entries = 0;  // metal_stripes[] entries uploaded
};
ModelDraw draw_model(const Program& program, const GpuMesh& mesh, const SurfaceFrame& frame,
                     const lighting::AnyParams& params);

// The blended second draw of draw_model's highlight pass with the program in
// use (its uniforms already set by a draw_surface on it): depth test
// GL_LEQUAL (GL_GEQUAL with reversed depth), no depth writes, the blend
// above, back faces culled where frame.cull_back_faces says; the state is
// restored afterwards. The bench's constant-colour floor draws its second
// pass through this too, so the floor and the case cannot drift apart.
void draw_highlight_blend(const GpuMesh& mesh, const SurfaceFrame& frame);

}  // namespace gooch::render
