// GLSL twin of lighting/vectors.h: normalisation that never yields NaN.
vec3 safe_normalize(vec3 v, vec3 fallback) {
  float len2 = dot(v, v);
  // A non-finite vector falls back like a zero one: NaN fails both
  // comparisons, infinity the second.
  if (!(len2 > 1e-30 && len2 <= 3.4028235e38)) return fallback;
  return v * inversesqrt(len2);
}
