// When the surface passes may cull back faces (harness/render/surface_pass.h):
// only a closed mesh wound outward, wholly beyond the near plane, under a
// model matrix that does not mirror.
#include "harness/render/surface_pass.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "models/procedural.h"

namespace gooch::render {
namespace {

scene::Camera looking_down_minus_z(double eye_z, bool orthographic = false) {
  scene::Camera c;
  c.eye = {0.0, 0.0, eye_z};
  c.view = glm::lookAt(c.eye, glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0));
  c.orthographic = orthographic;
  c.near_plane = 0.5;
  c.far_plane = 100.0;
  return c;
}

TEST(BackFacesHidden, OnlyForAClosedOutwardMeshWhollyBeyondTheNearPlaneUnmirrored) {
  const models::Bounds unit{glm::vec3(-1.0f), glm::vec3(1.0f)};
  const glm::dmat4 identity(1.0);
  EXPECT_TRUE(back_faces_hidden(true, unit, identity, looking_down_minus_z(5.0)));
  EXPECT_TRUE(back_faces_hidden(true, unit, identity, looking_down_minus_z(5.0, true)));
  EXPECT_FALSE(back_faces_hidden(false, unit, identity, looking_down_minus_z(5.0))) << "not closed and outward";
  // An eye at z = 1.4 has the box's front face 0.4 away, nearer than the
  // near plane (0.5): it would clip a hole that shows the inside.
  EXPECT_FALSE(back_faces_hidden(true, unit, identity, looking_down_minus_z(1.4)));
  EXPECT_FALSE(back_faces_hidden(true, unit, identity, looking_down_minus_z(0.0))) << "eye inside the box";
  EXPECT_TRUE(back_faces_hidden(true, unit, identity, looking_down_minus_z(1.6)));
  const glm::dmat4 mirrored = glm::scale(identity, glm::dvec3(-1.0, 1.0, 1.0));
  EXPECT_FALSE(back_faces_hidden(true, unit, mirrored, looking_down_minus_z(5.0))) << "a mirror turns the winding";
  const glm::dmat4 turned = glm::rotate(identity, 2.0, glm::dvec3(0.0, 1.0, 0.0)) * glm::scale(identity, glm::dvec3(2.0));
  EXPECT_TRUE(back_faces_hidden(true, unit, turned, looking_down_minus_z(8.0)));
  // Moved behind the eye: not in front of the near plane at all.
  const glm::dmat4 behind = glm::translate(identity, glm::dvec3(0.0, 0.0, 10.0));
  EXPECT_FALSE(back_faces_hidden(true, unit, behind, looking_down_minus_z(5.0)));
}

// The reason `gooch render --explain` prints: the first condition that
// fails, and none exactly where back_faces_hidden holds.
TEST(BackFacesHidden, TheReasonNamesTheConditionThatFails) {
  const models::Bounds unit{glm::vec3(-1.0f), glm::vec3(1.0f)};
  const glm::dmat4 identity(1.0);
  const glm::dmat4 mirrored = glm::scale(identity, glm::dvec3(-1.0, 1.0, 1.0));
  EXPECT_EQ(back_faces_seen_reason(true, unit, identity, looking_down_minus_z(5.0)), "");
  EXPECT_EQ(back_faces_seen_reason(false, unit, identity, looking_down_minus_z(5.0)),
            "the mesh is not closed and wound outward");
  EXPECT_EQ(back_faces_seen_reason(true, unit, mirrored, looking_down_minus_z(5.0)), "the model transform mirrors it");
  EXPECT_EQ(back_faces_seen_reason(true, unit, identity, looking_down_minus_z(1.4)),
            "its bounding box crosses the near plane");
  // An open mesh under a mirror near the eye: the first that fails.
  EXPECT_EQ(back_faces_seen_reason(false, unit, mirrored, looking_down_minus_z(1.4)),
            "the mesh is not closed and wound outward");
  EXPECT_EQ(back_faces_seen_reason(true, unit, mirrored, looking_down_minus_z(1.4)), "the model transform mirrors it");
}

TEST(BackFacesHidden, ProceduralMeshesSayWhetherTheyAreClosedAndOutward) {
  EXPECT_TRUE(models::make_procedural("sphere").closed_outward);
  EXPECT_TRUE(models::make_procedural("icosphere").closed_outward);
  EXPECT_TRUE(models::make_procedural("torus").closed_outward);
  EXPECT_TRUE(models::make_procedural("cube").closed_outward);
  EXPECT_TRUE(models::make_procedural("part").closed_outward);
  EXPECT_FALSE(models::make_procedural("cylinder").closed_outward) << "open rims";
  EXPECT_FALSE(models::make_procedural("teapot").closed_outward) << "the spout and handle gaps are open";
}

}  // namespace
}  // namespace gooch::render
