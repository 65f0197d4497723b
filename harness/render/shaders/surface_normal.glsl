// The shading normal of the surface fragment stages, from the interpolated
// normal and the eye-relative position (world orientation, the eye at the
// origin; see surface.vert). Shared by surface.frag and surface_gouraud.frag.
#include "harness/render/shaders/surface_view.glsl"

// A zero-length (or non-finite) interpolated normal falls back to the
// triangle's face normal, from the screen derivatives of the position;
// cross(dFdx, dFdy) points at the viewer for either winding, which is the
// side being seen. A degenerate (sliver) triangle whose derivatives vanish
// falls back to the view direction. Only the FACE_NORMAL_FALLBACK variants
// use it: meshes whose interpolated normals can vanish
// (models::interpolated_normals_can_vanish).
vec3 surface_normal(vec3 normal, vec3 relative_position, vec3 towards_eye) {
  vec3 face = safe_normalize(cross(dFdx(relative_position), dFdy(relative_position)), towards_eye);
  return safe_normalize(normal, face);
}
