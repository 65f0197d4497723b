// The key of a cache of model programs (harness/render/lighting_binding.h)
// is compared field by field (defaulted <=>): every option and the model
// are in it, and the options are those the program is built with.
#include "harness/render/lighting_binding.h"

#include <gtest/gtest.h>

namespace gooch::render {
namespace {

TEST(ModelProgramKey, EveryOptionAndTheModelAreInTheKey) {
  // Pinned: a field added to the options must keep this test in step.
  [[maybe_unused]] const auto [per_vertex, srgb_output, face_normal_fallback] = ModelProgramOptions{};
  const lighting::AnyParams gooch = lighting::default_params("gooch");
  const ModelProgramKey base = model_program_key(gooch);
  EXPECT_EQ(base, model_program_key(gooch));
  EXPECT_EQ(base.model_file, "lighting/gooch.glsl");
  for (int field = 0; field < 3; ++field) {
    ModelProgramOptions o;
    bool* flags[3] = {&o.per_vertex, &o.srgb_output, &o.face_normal_fallback};
    *flags[field] = !*flags[field];
    EXPECT_NE(model_program_key(gooch, o), base) << "option " << field;
  }
  EXPECT_NE(model_program_key(lighting::default_params("lambert")), base);
  // Built as applied: two_light shades per vertex whatever is asked, so the
  // two requests are one program.
  const lighting::AnyParams two = lighting::default_params("two_light");
  if (lighting::model_needs(two).per_vertex) {
    EXPECT_EQ(model_program_key(two, {.per_vertex = false}), model_program_key(two, {.per_vertex = true}));
  }
}

}  // namespace
}  // namespace gooch::render
