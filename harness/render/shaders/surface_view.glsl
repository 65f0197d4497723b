// The view vector of the surface passes, from the direction towards the eye
// their vertex stages pass on: -position (eye-relative) for perspective
// cameras, -gaze for orthographic ones, so no fragment stage reads camera
// uniforms (llvmpipe gathers each fragment uniform, surface.frag). No
// derivatives, so the vertex stages use it too. Needs lighting/vectors.glsl.

// Unit, towards the eye. The direction vanishes only at the eye itself,
// which is never in front of the near plane; +z keeps it finite.
vec3 surface_view(vec3 towards_eye) { return safe_normalize(towards_eye, vec3(0.0, 0.0, 1.0)); }
