#pragma once
// The registry of SIG98's comparison set (SIG98 sections 4-6: Phong,
// eq. 1, solid colour, restricted Phong, eq. 2's tones, eq. 3, the OpenGL
// approximation, metal and Phong metal): every model's parameter struct in
// one variant, its name, GLSL twin and uniform block, and what a render plan
// must know about it. GL-free.
//
// Any field of any model can be set by name through visit_fields(), which
// walks the struct's own visit() list (the one the GLSL uniforms use too).

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "lighting/gooch.h"
#include "lighting/lambert.h"
#include "lighting/metal.h"
#include "lighting/phong.h"
#include "lighting/phong_metal.h"
#include "lighting/restricted_phong.h"
#include "lighting/scaled_color.h"
#include "lighting/solid_highlights.h"
#include "lighting/tone.h"
#include "lighting/two_light.h"
#include "lighting/vectors.h"

namespace gooch::lighting {

// Alternatives in the order of model_list().
using AnyParams = std::variant<PhongParams, LambertParams, SolidHighlightsParams, RestrictedPhongParams, ToneParams,
                               ScaledColorParams, GoochParams, TwoLightParams, MetalParams, PhongMetalParams>;

struct ModelInfo {
  std::string_view name;           // e.g. "gooch"; also the file stem under lighting/
  std::string_view glsl_file;      // e.g. "lighting/gooch.glsl"
  std::string_view uniform_block;  // GLSL uniform the fields live in: "<block>.<field>"
};

// One entry per AnyParams alternative, same order.
std::span<const ModelInfo> model_list();
const ModelInfo& model_info(const AnyParams& params);
std::string_view model_name(const AnyParams& params);

// The named model with its documented defaults. Throws
// gooch::Error(ExitCode::input) naming the unknown model and the valid names.
AnyParams default_params(std::string_view model);

// The CPU reference of the model (double precision).
Color shade(const AnyParams& params, const Vec3& n, const Vec3& l, const Vec3& v);

// What a render plan needs to know beyond the shader.
struct ModelNeeds {
  bool highlights = false;      // the model draws white highlights (ks > 0)
  bool highlight_pass = false;  // highlights come from a second, blended GL pass (two_light)
  bool per_vertex = false;      // shaded at the vertices (Gouraud)
  bool stripe_table = false;    // the metal_stripes[] uniform array must be bound
};
ModelNeeds model_needs(const AnyParams& params);

// Calls f(name, field&) for every field of the held model.
template <typename F>
void visit_fields(AnyParams& params, F&& f) {
  std::visit([&](auto& p) { p.visit(f); }, params);
}

std::vector<std::string> field_names(const AnyParams& params);

// The fields of the held model that its GLSL twin does not read (a struct's
// cpu_only_fields, e.g. the metal stripe table's inputs); empty for most.
std::span<const std::string_view> cpu_only_fields(const AnyParams& params);

// The cross-field rule of the held model, as "<field>: <why>" (empty when it
// has none or it holds). Ranges of single fields (lighting/field_range.h) are
// checked by the suite reader per key, with the key's position in the file.
std::string cross_field_error(const AnyParams& params);

// Every model's fields with their defaults and ranges, and the cross-field
// rules, as the Markdown table docs/suite-format.md holds (a test compares
// the two, so the documentation cannot drift from the declarations).
std::string parameter_table_markdown();

}  // namespace gooch::lighting
