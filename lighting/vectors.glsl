// GLSL twin of lighting/vectors.h: normalisation that never yields NaN.

// Whether a vector of squared length len2 can be normalised: a non-finite
// one cannot, like a zero one (NaN fails both comparisons, infinity the
// second).
bool usable_length2(float len2) { return len2 > 1e-30 && len2 <= 3.4028235e38; }

vec3 safe_normalize(vec3 v, vec3 fallback) {
  float len2 = dot(v, v);
  if (!usable_length2(len2)) return fallback;
  return v * inversesqrt(len2);
}
