#pragma once
// The shade probe: a lighting model's GLSL shade() evaluated on arbitrary
// inputs, one texel each, in one draw of a float target, for comparison with
// the model's CPU twin (tests/lighting/glsl_twins_test.cpp) and for the
// numerical stress of every model (harness/stress/lighting_stress.h). One
// pass, no blending: a two_light model gives both terms at once, as its CPU
// twin does. Shaders: shade_probe.vert (a full-screen triangle) and
// shade_probe.frag.

#include <glm/glm.hpp>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "harness/gl/gl_object.h"
#include "harness/render/program.h"
#include "lighting/models.h"

namespace gooch::render {

struct ShadeInput {
  glm::vec3 n, l, v;  // normal, towards the light, towards the eye, as the GPU receives them
};

enum class ProbeInputs {
  // As given: the inputs are unit vectors (the twins' check).
  raw,
  // Through the guard the surface passes apply first (safe_normalize with
  // fallback +z; CPU twin: guarded_shade in harness/stress/shading_inputs.h),
  // so zero-length, non-unit and non-finite inputs can be fed (the stress).
  guarded,
};

class ShadeProbe {
 public:
  // Needs a current context; its textures, vertex array and programs belong
  // to it (gl_object.h).
  ShadeProbe();

  // RGBA of shade() per input, in order (alpha is 1 unless the shader
  // misbehaves). Programs are built once per model and input mode. Throws
  // what bind_model_params throws for parameters the model rejects
  // (gooch::Error, ExitCode::input).
  std::vector<glm::vec4> evaluate(const lighting::AnyParams& params, std::span<const ShadeInput> inputs,
                                  ProbeInputs mode = ProbeInputs::raw);

 private:
  const Program& program(const lighting::AnyParams& params, ProbeInputs mode);
  std::map<std::string, Program> programs_;
  gl::Texture textures_[3];  // normals, lights, views
  gl::VertexArray vao_;      // core profiles draw only with a vertex array bound, even an empty one
};

}  // namespace gooch::render
