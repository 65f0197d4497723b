#pragma once
// A user's own GLSL program: the composed stage files
// (harness/scene/user_shader.h) compiled and linked as written, with the
// user's attribute names bound to the mesh's positions and normals and the
// user's colour output bound to the target; what the program declares
// (active attributes, uniforms with their full names, types and array sizes,
// outputs) as GL reports it; the suite's uniform bindings checked against
// that and set each frame from the case's view and lighting parameters.
//
// What is checked where: files, includes and the syntax of bindings when
// the suite is read (harness/suite); here, with the program linked, what
// only GL knows: every active uniform must be bound (never GL's silent
// zero), each binding's value must fit the uniform's GL type, a binding
// naming no active uniform is a warning (the compiler may have removed an
// unused one). Each error is gooch::Error(ExitCode::input) naming the
// suite's file:line of the binding (or of the shader table).
//
// Supported: uniforms of the default block (float, int, uint, bool, vec2-4,
// ivec2-4, mat3, mat4, and arrays and structs of them, each element bound
// by its full name, `lights[0].position`, `weights[2]`). Not supported,
// each an error naming the uniform: uniform blocks (UBOs; their layout is
// the engine's, and binding them needs a buffer gooch would have to lay out
// per std140/std430), samplers and images (the models have no textures),
// double-precision uniforms.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "harness/gl/gl.h"
#include "harness/render/gpu_mesh.h"
#include "harness/render/program.h"
#include "harness/scene/camera.h"
#include "harness/scene/user_shader.h"
#include "lighting/models.h"

namespace gooch::render {

// "vec3", "mat4", "sampler2D", ... for a GL type enum; "0x8B51" when unknown.
std::string glsl_type_name(GLenum type);

struct ShaderVariable {
  std::string name;  // as GL reports it: "lights[0].position", "weights[0]"
  GLenum type = 0;
  int size = 1;       // array length (1 for a non-array)
  int location = -1;  // attributes and outputs: their location; uniforms: -1 inside a block
  int block = -1;     // uniforms: the index of their uniform block, -1 for the default block
  std::string describe() const;  // "vec3 lights[0].position", "float weights[0] (array of 3)"
};

// What a linked program declares, as GL reports it (glGetActiveAttrib,
// glGetActiveUniform, and program interface queries for the outputs where
// GL 4.3 has them).
struct ProgramInterface {
  std::vector<ShaderVariable> attributes, uniforms, outputs;
  std::vector<std::string> uniform_blocks;
  std::string describe_uniforms() const;  // one "type name" a line, for messages
};
ProgramInterface program_interface(GLuint program);

// The composed stages compiled and linked, as written: `position` and
// `normal` name the attributes bound to locations 0 and 1, `output` the
// fragment output bound to location 0 (empty: none bound). Compile and link
// errors are gooch::Error(ExitCode::input) with the driver's log naming the
// user's files and lines.
Program link_user_program(const scene::UserShaderSource& vertex, const scene::UserShaderSource& fragment,
                          const std::string& position, const std::string& normal, const std::string& output);

// The frame a user's program is drawn in: the case's view (the built-in
// path's, harness/runner case_view) and target size.
struct UserFrame {
  glm::dmat4 model{1.0};
  scene::Camera camera;
  glm::dvec3 light_direction{0.0, 0.0, 1.0};  // unit, towards the light, world space
  glm::dvec3 scene_center{0.0};               // of the framed model, world space
  double scene_radius = 1.0;                  // of the framed model (light_position_*: kLightDistance radii)
  int width = 1, height = 1;
};

// A built-in quantity's value, in double: a mat4, mat3, vec4 or vec2 as 16,
// 9, 4 or 2 numbers (columns first); vec3 quantities give 4 (w as
// scene::builtin_quantities says).
std::vector<double> builtin_value(scene::BuiltinQuantity q, const UserFrame& frame);

class UserProgram {
 public:
  // Builds the program of `spec` and checks its attributes and outputs
  // (errors naming spec.where). Bindings are checked per case (bind()).
  explicit UserProgram(const scene::UserShaderSpec& spec);

  const Program& program() const { return program_; }
  const ProgramInterface& interface() const { return interface_; }

  // Checks `spec.uniforms` against the active uniforms (see the file
  // comment), returning the warnings; throws for the errors. `lighting`
  // supplies the lighting.<field> bindings.
  std::vector<std::string> check_bindings(const scene::UserShaderSpec& spec, const lighting::AnyParams& lighting) const;

  // Uses the program, sets every binding for `frame` and draws the mesh
  // depth-tested into the bound target, its colour output to attachment 0.
  void draw(const scene::UserShaderSpec& spec, const lighting::AnyParams& lighting, const GpuMesh& mesh,
            const UserFrame& frame) const;

 private:
  Program program_;
  ProgramInterface interface_;
  GLint position_ = -1, normal_ = -1, output_ = 0;
};

}  // namespace gooch::render
