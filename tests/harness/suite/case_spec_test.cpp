// The case structs name every field once, in visit(): the incremental
// check's hash and the truth cache key are made through it
// (harness/core/fields.h). Each struct's fields are bound here one by one, so
// adding a field stops this file compiling until the count below, and with
// it the struct's visit(), is brought up to date.
#include "harness/suite/case_spec.h"

#include <gtest/gtest.h>

#include "harness/core/fields.h"

namespace gooch::suite {
namespace {

TEST(CaseFields, VisitNamesEveryFieldOfEveryCaseStruct) {
  {
    const CaseSpec s;
    [[maybe_unused]] const auto& [name, line, caption, model, transform, camera, light, lighting, has_lighting,
                                  per_vertex, srgb_output, edges, width, height, samples, color_format, background,
                                  tolerance, truth_tolerance, reference, tolerance_for, unsupported, requires_gl,
                                  shader] = s;
    // `shader` and `tolerance_for` are visited only where a case has them
    // (its hash stays as before otherwise); `line`, where the case stands in
    // its file, never (moving a case changes nothing it renders).
    EXPECT_EQ(visited_field_count(s), 19);
    CaseSpec with = s;
    with.shader.emplace();
    EXPECT_EQ(visited_field_count(with), 20);
    with.tolerance_for["softpipe"] = {};
    EXPECT_EQ(visited_field_count(with), 21);
    with.unsupported = UnsupportedPolicy::skip;
    with.requires_gl.gl_major = 4;
    EXPECT_EQ(visited_field_count(with), 23);
  }
  {
    const scene::UserShaderSpec s;
    [[maybe_unused]] const auto& [vertex, fragment, include_dirs, position_attribute, normal_attribute, output,
                                  uniforms, defines, where, vertex_source, fragment_source] = s;
    EXPECT_EQ(visited_field_count(s), 11);
  }
  {
    const scene::UserShaderSource s;
    [[maybe_unused]] const auto& [text, files, paths, version, version_line] = s;
    EXPECT_EQ(visited_field_count(s), 5);
  }
  {
    const scene::UniformBinding s;
    [[maybe_unused]] const auto& [uniform, value, where] = s;
    EXPECT_EQ(visited_field_count(s), 3);
    [[maybe_unused]] const auto& [kind, numbers, boolean, builtin, field] = s.value;
    EXPECT_EQ(visited_field_count(s.value), 5);
  }
  {
    const ModelSpec s;
    [[maybe_unused]] const auto& [procedural, file, tessellation, options, fix_winding, normals] = s;
    EXPECT_EQ(visited_field_count(s), 6);
  }
  {
    const TransformSpec s;
    [[maybe_unused]] const auto& [rotate_degrees, scale, translate] = s;
    EXPECT_EQ(visited_field_count(s), 3);
  }
  {
    const EdgeSpec s;
    [[maybe_unused]] const auto& [silhouettes, boundaries, creases, silhouette_width, boundary_width, crease_width,
                                  crease_angle_degrees, color, silhouette_method] = s;
    EXPECT_EQ(visited_field_count(s), 9);
  }
  {
    const scene::CameraSpec s;
    [[maybe_unused]] const auto& [view_direction, up, orthographic, fov_y_degrees, margin] = s;
    EXPECT_EQ(visited_field_count(s), 5);
  }
  {
    const compare::Tolerance s;
    [[maybe_unused]] const auto& [threshold, max_fraction, hard_max, shift_radius, warn_fraction, flip_mean,
                                  flip_percentile] = s;
    EXPECT_EQ(visited_field_count(s), 7);
  }
}

}  // namespace
}  // namespace gooch::suite
