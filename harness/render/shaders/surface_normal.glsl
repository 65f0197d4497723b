// The shading normal and view vector of the surface passes. The vertex
// stages pass the eye-relative position (world orientation, the eye at the
// origin; see surface.vert) and the direction towards the eye, which is
// -position for perspective cameras and -gaze for orthographic ones, so the
// fragment stages read no camera uniforms (llvmpipe loads each fragment
// uniform through a gather, harness/render/shaders/surface.frag).
// Shared by surface.frag and surface_gouraud.frag.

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

// Unit, towards the eye. The interpolated direction vanishes only at the eye
// itself, which is never in front of the near plane; +z keeps it finite.
vec3 surface_view(vec3 towards_eye) { return safe_normalize(towards_eye, vec3(0.0, 0.0, 1.0)); }
