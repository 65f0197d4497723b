#include "harness/render/user_program.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <type_traits>

#include "harness/core/error.h"
#include "harness/render/surface_pass.h"

namespace gooch::render {

using namespace gooch::gl;
using scene::BuiltinQuantity;
using scene::UniformValue;

std::string glsl_type_name(GLenum type) {
  switch (type) {
    case GL_FLOAT: return "float";
    case GL_FLOAT_VEC2: return "vec2";
    case GL_FLOAT_VEC3: return "vec3";
    case GL_FLOAT_VEC4: return "vec4";
    case GL_INT: return "int";
    case GL_INT_VEC2: return "ivec2";
    case GL_INT_VEC3: return "ivec3";
    case GL_INT_VEC4: return "ivec4";
    case GL_UNSIGNED_INT: return "uint";
    case GL_UNSIGNED_INT_VEC2: return "uvec2";
    case GL_UNSIGNED_INT_VEC3: return "uvec3";
    case GL_UNSIGNED_INT_VEC4: return "uvec4";
    case GL_BOOL: return "bool";
    case GL_BOOL_VEC2: return "bvec2";
    case GL_BOOL_VEC3: return "bvec3";
    case GL_BOOL_VEC4: return "bvec4";
    case GL_FLOAT_MAT2: return "mat2";
    case GL_FLOAT_MAT3: return "mat3";
    case GL_FLOAT_MAT4: return "mat4";
    case GL_FLOAT_MAT2x3: return "mat2x3";
    case GL_FLOAT_MAT2x4: return "mat2x4";
    case GL_FLOAT_MAT3x2: return "mat3x2";
    case GL_FLOAT_MAT3x4: return "mat3x4";
    case GL_FLOAT_MAT4x2: return "mat4x2";
    case GL_FLOAT_MAT4x3: return "mat4x3";
    case GL_DOUBLE: return "double";
    case GL_DOUBLE_VEC2: return "dvec2";
    case GL_DOUBLE_VEC3: return "dvec3";
    case GL_DOUBLE_VEC4: return "dvec4";
    case GL_SAMPLER_1D: return "sampler1D";
    case GL_SAMPLER_2D: return "sampler2D";
    case GL_SAMPLER_3D: return "sampler3D";
    case GL_SAMPLER_CUBE: return "samplerCube";
    case GL_SAMPLER_2D_SHADOW: return "sampler2DShadow";
    case GL_SAMPLER_2D_ARRAY: return "sampler2DArray";
    case GL_SAMPLER_BUFFER: return "samplerBuffer";
    case GL_SAMPLER_2D_MULTISAMPLE: return "sampler2DMS";
    default: {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%04X", unsigned(type));
      return buf;
    }
  }
}

std::string ShaderVariable::describe() const {
  std::string s = glsl_type_name(type) + " " + name;
  if (size > 1) s += " (array of " + std::to_string(size) + ")";
  return s;
}

std::string ProgramInterface::describe_uniforms() const {
  std::string s;
  for (const ShaderVariable& u : uniforms) s += "  " + u.describe() + "\n";
  for (const std::string& b : uniform_blocks) s += "  uniform block " + b + "\n";
  return s.empty() ? "  (none)\n" : s;
}

ProgramInterface program_interface(GLuint program) {
  ProgramInterface out;
  GLint count = 0, longest = 0;
  glGetProgramiv(program, GL_ACTIVE_ATTRIBUTES, &count);
  glGetProgramiv(program, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, &longest);
  std::vector<char> name(std::size_t(std::max(longest, 1) + 1));
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveAttrib(program, GLuint(i), GLsizei(name.size()), &length, &size, &type, name.data());
    ShaderVariable v{std::string(name.data(), std::size_t(length)), type, size, -1, -1};
    if (v.name.rfind("gl_", 0) == 0) continue;  // gl_VertexID and the like are not the mesh's to feed
    v.location = glGetAttribLocation(program, v.name.c_str());
    out.attributes.push_back(std::move(v));
  }
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
  name.assign(std::size_t(std::max(longest, 1) + 1), '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, GLuint(i), GLsizei(name.size()), &length, &size, &type, name.data());
    const GLuint index = GLuint(i);
    GLint block = -1;
    glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_BLOCK_INDEX, &block);
    ShaderVariable v{std::string(name.data(), std::size_t(length)), type, size, -1, block};
    if (block < 0) v.location = glGetUniformLocation(program, v.name.c_str());
    out.uniforms.push_back(std::move(v));
  }
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_BLOCKS, &count);
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    name.assign(256, '\0');
    glGetActiveUniformBlockName(program, GLuint(i), GLsizei(name.size()), &length, name.data());
    out.uniform_blocks.emplace_back(name.data(), std::size_t(length));
  }
  // Outputs: program interface queries (GL 4.3, ARB_program_interface_query).
  if (glGetProgramInterfaceiv && glGetProgramResourceiv) {
    GLint outputs = 0;
    glGetProgramInterfaceiv(program, GL_PROGRAM_OUTPUT, GL_ACTIVE_RESOURCES, &outputs);
    for (GLint i = 0; i < outputs; ++i) {
      const GLenum props[] = {GL_TYPE, GL_ARRAY_SIZE, GL_LOCATION, GL_NAME_LENGTH};
      GLint values[4] = {0, 1, -1, 0};
      glGetProgramResourceiv(program, GL_PROGRAM_OUTPUT, GLuint(i), 4, props, 4, nullptr, values);
      std::vector<char> n(std::size_t(std::max(values[3], 1) + 1), '\0');
      GLsizei length = 0;
      glGetProgramResourceName(program, GL_PROGRAM_OUTPUT, GLuint(i), GLsizei(n.size()), &length, n.data());
      ShaderVariable v{std::string(n.data(), std::size_t(length)), GLenum(values[0]), values[1], values[2], -1};
      if (v.name.rfind("gl_", 0) == 0) continue;
      out.outputs.push_back(std::move(v));
    }
  }
  check_errors("querying the program's interface");
  return out;
}

Program link_user_program(const scene::UserShaderSource& vertex, const scene::UserShaderSource& fragment,
                          const std::string& position, const std::string& normal, const std::string& output) {
  ProgramSources sources;
  sources.name = vertex.files.front() + " + " + fragment.files.front();
  sources.vertex = vertex.text;
  sources.fragment = fragment.text;
  ProgramBuildOptions options;
  if (!position.empty()) options.attribute_locations.emplace_back(position, 0);
  if (!normal.empty()) options.attribute_locations.emplace_back(normal, 1);
  if (!output.empty()) options.output_locations = {{output, 0}};
  options.failure = ExitCode::input;
  // Each stage numbers its own files (its stage file is 1), so a compile
  // log is read against its stage's files; a link log names no stage, and
  // is read against them where both stages hold the same files, else shown
  // as it is with both lists.
  const std::vector<std::string> vertex_files = vertex.files, fragment_files = fragment.files;
  options.name_files = [vertex_files, fragment_files](std::string_view log, std::string_view stage) {
    if (stage == "vertex") return scene::name_user_lines(log, vertex_files);
    if (stage == "fragment") return scene::name_user_lines(log, fragment_files);
    if (vertex_files == fragment_files) return scene::name_user_lines(log, vertex_files);
    const auto list = [](const std::vector<std::string>& files) {
      std::string s;
      for (std::size_t i = 0; i < files.size(); ++i) {
        s += (i ? ", " : "") + std::to_string(i + 1) + " " + files[i];
      }
      return s;
    };
    return std::string(log) + "\n(source strings: vertex stage " + list(vertex_files) + "; fragment stage " +
           list(fragment_files) + "; a line L of string n is written n*" + std::to_string(scene::kUserLineBlock) +
           "+L)";
  };
  return Program(sources, options);
}

namespace {

// A binding's value with its shape, ready to be matched against a GL type.
struct Resolved {
  enum class Shape { real, integer, boolean, vector, matrix };
  Shape shape = Shape::real;
  std::vector<double> v;  // vector: n components (+ a w for vec3 quantities that have one); matrix: 9 or 16
  int n = 1;              // vector: its component count
  bool has_w = false;     // vector of 3 that may feed a vec4 with v[3] as w
  bool integral = false;  // vector: every component a whole number (may feed an ivec)
  std::string what;       // for messages: "a float", "a vec3", "mat4 model"
};

const scene::BuiltinInfo& info_of(BuiltinQuantity q) {
  for (const scene::BuiltinInfo& b : scene::builtin_quantities()) {
    if (b.quantity == q) return b;
  }
  throw Error(ExitCode::internal, "builtin quantity without an entry");
}

// The lighting field `name` of `params`, as a Resolved; nullopt if it has none.
std::optional<Resolved> lighting_field(const lighting::AnyParams& params, const std::string& name) {
  lighting::AnyParams copy = params;
  std::optional<Resolved> out;
  lighting::visit_fields(copy, [&](const char* field, auto& value, auto&&...) {
    if (name != field) return;
    using T = std::decay_t<decltype(value)>;
    Resolved r;
    if constexpr (std::is_same_v<T, double>) {
      r.shape = Resolved::Shape::real, r.v = {value}, r.what = "a float (lighting." + name + ")";
    } else if constexpr (std::is_same_v<T, bool>) {
      r.shape = Resolved::Shape::boolean, r.v = {value ? 1.0 : 0.0}, r.what = "a bool (lighting." + name + ")";
    } else if constexpr (std::is_integral_v<T>) {
      r.shape = Resolved::Shape::integer, r.v = {double(value)}, r.what = "an int (lighting." + name + ")";
    } else if constexpr (std::is_same_v<T, glm::dvec3>) {
      r.shape = Resolved::Shape::vector, r.v = {value.x, value.y, value.z, 1.0}, r.n = 3, r.has_w = true;
      r.what = "a vec3 (lighting." + name + ")";
    } else if constexpr (std::is_same_v<T, glm::dvec2>) {
      r.shape = Resolved::Shape::vector, r.v = {value.x, value.y}, r.n = 2, r.what = "a vec2 (lighting." + name + ")";
    }
    out = r;
  });
  return out;
}

Resolved resolve(const UniformValue& value, const lighting::AnyParams& params, const UserFrame* frame) {
  Resolved r;
  switch (value.kind) {
    case UniformValue::Kind::number:
      r.shape = Resolved::Shape::real, r.v = value.numbers, r.what = "a float";
      break;
    case UniformValue::Kind::integer:
      r.shape = Resolved::Shape::integer, r.v = value.numbers, r.what = "an integer";
      break;
    case UniformValue::Kind::boolean:
      r.shape = Resolved::Shape::boolean, r.v = {value.boolean ? 1.0 : 0.0}, r.what = "a bool";
      break;
    case UniformValue::Kind::vector:
      r.shape = Resolved::Shape::vector, r.v = value.numbers, r.n = int(value.numbers.size());
      r.integral = std::all_of(r.v.begin(), r.v.end(), [](double x) { return x == std::floor(x); });
      r.what = "a vec" + std::to_string(r.n);
      break;
    case UniformValue::Kind::matrix:
      r.shape = Resolved::Shape::matrix, r.v = value.numbers;
      r.what = value.numbers.size() == 9 ? "a mat3" : "a mat4";
      break;
    case UniformValue::Kind::lighting_field: {
      auto f = lighting_field(params, value.field);
      if (!f) throw Error(ExitCode::internal, "lighting." + value.field + ": no such field (checked when read)");
      r = *f;
      break;
    }
    case UniformValue::Kind::builtin: {
      const scene::BuiltinInfo& info = info_of(value.builtin);
      const std::string type(info.type);
      if (frame) r.v = builtin_value(value.builtin, *frame);
      if (type == "mat4") {
        r.shape = Resolved::Shape::matrix, r.what = "mat4 " + std::string(info.name);
        if (!frame) r.v.assign(16, 0.0);
      } else if (type == "mat3") {
        r.shape = Resolved::Shape::matrix, r.what = "mat3 " + std::string(info.name);
        if (!frame) r.v.assign(9, 0.0);
      } else if (type == "float") {
        r.shape = Resolved::Shape::real, r.what = "float " + std::string(info.name);
        if (!frame) r.v.assign(1, 0.0);
      } else if (value.builtin == BuiltinQuantity::viewport_size) {
        r.shape = Resolved::Shape::vector, r.n = 2, r.integral = true, r.what = "vec2 viewport_size";
        if (!frame) r.v.assign(2, 0.0);
      } else {
        r.shape = Resolved::Shape::vector, r.n = 3, r.has_w = true, r.what = "vec3 " + std::string(info.name);
        if (!frame) r.v.assign(4, 0.0);
      }
      break;
    }
  }
  return r;
}

int vector_size(GLenum type, GLenum& base) {
  switch (type) {
    case GL_FLOAT_VEC2: base = GL_FLOAT; return 2;
    case GL_FLOAT_VEC3: base = GL_FLOAT; return 3;
    case GL_FLOAT_VEC4: base = GL_FLOAT; return 4;
    case GL_INT_VEC2: base = GL_INT; return 2;
    case GL_INT_VEC3: base = GL_INT; return 3;
    case GL_INT_VEC4: base = GL_INT; return 4;
    default: base = 0; return 0;
  }
}

// Whether `r` can set a uniform of `type`.
bool fits(GLenum type, const Resolved& r) {
  using S = Resolved::Shape;
  GLenum base = 0;
  const int n = vector_size(type, base);
  switch (type) {
    case GL_FLOAT: return r.shape == S::real || r.shape == S::integer;
    case GL_INT: return r.shape == S::integer;
    case GL_UNSIGNED_INT: return r.shape == S::integer && r.v.at(0) >= 0.0;
    case GL_BOOL: return r.shape == S::boolean;
    case GL_FLOAT_MAT3: return r.shape == S::matrix && r.v.size() == 9;
    case GL_FLOAT_MAT4: return r.shape == S::matrix && r.v.size() == 16;
    default: break;
  }
  if (n == 0 || r.shape != S::vector) return false;
  if (base == GL_INT && !r.integral) return false;
  return r.n == n || (r.has_w && n == 4);
}

void set_uniform(GLint location, GLenum type, const Resolved& r) {
  std::vector<float> f(r.v.begin(), r.v.end());
  switch (type) {
    case GL_FLOAT: glUniform1f(location, f.at(0)); return;
    case GL_INT:
    case GL_BOOL: glUniform1i(location, GLint(r.v.at(0))); return;
    case GL_UNSIGNED_INT: glUniform1ui(location, GLuint(r.v.at(0))); return;
    case GL_FLOAT_VEC2: glUniform2fv(location, 1, f.data()); return;
    case GL_FLOAT_VEC3: glUniform3fv(location, 1, f.data()); return;
    case GL_FLOAT_VEC4: glUniform4fv(location, 1, f.data()); return;
    case GL_INT_VEC2: glUniform2i(location, GLint(r.v.at(0)), GLint(r.v.at(1))); return;
    case GL_INT_VEC3: glUniform3i(location, GLint(r.v.at(0)), GLint(r.v.at(1)), GLint(r.v.at(2))); return;
    case GL_INT_VEC4:
      glUniform4i(location, GLint(r.v.at(0)), GLint(r.v.at(1)), GLint(r.v.at(2)), GLint(r.v.at(3)));
      return;
    case GL_FLOAT_MAT3: glUniformMatrix3fv(location, 1, GL_FALSE, f.data()); return;
    case GL_FLOAT_MAT4: glUniformMatrix4fv(location, 1, GL_FALSE, f.data()); return;
    default: throw Error(ExitCode::internal, "set_uniform: type " + glsl_type_name(type) + " passed the checks");
  }
}

bool supported_type(GLenum type) {
  switch (type) {
    case GL_FLOAT: case GL_FLOAT_VEC2: case GL_FLOAT_VEC3: case GL_FLOAT_VEC4:
    case GL_INT: case GL_INT_VEC2: case GL_INT_VEC3: case GL_INT_VEC4:
    case GL_UNSIGNED_INT: case GL_BOOL: case GL_FLOAT_MAT3: case GL_FLOAT_MAT4:
      return true;
    default:
      return false;
  }
}

// One element of an active uniform: "weights[2]" of "weights[0]" (size 3).
struct Element {
  std::string name;
  const ShaderVariable* uniform;
};

std::vector<Element> elements(const ProgramInterface& interface) {
  std::vector<Element> out;
  for (const ShaderVariable& u : interface.uniforms) {
    const bool array = u.name.size() > 3 && u.name.compare(u.name.size() - 3, 3, "[0]") == 0;
    if (!array) {
      out.push_back({u.name, &u});
      continue;
    }
    const std::string base = u.name.substr(0, u.name.size() - 3);
    for (int i = 0; i < u.size; ++i) out.push_back({base + "[" + std::to_string(i) + "]", &u});
  }
  return out;
}

// The binding of element `e`: by its full name, or an array's first element
// by the array's name ("weights" for "weights[0]", as glGetUniformLocation
// takes it).
const scene::UniformBinding* binding_of(const scene::UserShaderSpec& spec, const Element& e) {
  for (const scene::UniformBinding& b : spec.uniforms) {
    if (b.uniform == e.name) return &b;
  }
  if (e.name.size() > 3 && e.name.compare(e.name.size() - 3, 3, "[0]") == 0) {
    const std::string base = e.name.substr(0, e.name.size() - 3);
    for (const scene::UniformBinding& b : spec.uniforms) {
      if (b.uniform == base) return &b;
    }
  }
  return nullptr;
}

}  // namespace

std::vector<double> builtin_value(BuiltinQuantity q, const UserFrame& frame) {
  const auto mat = [](const auto& m) {
    std::vector<double> v;
    for (int c = 0; c < m.length(); ++c) {
      for (int r = 0; r < m[c].length(); ++r) v.push_back(m[c][r]);
    }
    return v;
  };
  const auto vec = [](const glm::dvec3& p, double w) { return std::vector<double>{p.x, p.y, p.z, w}; };
  const glm::dmat4& model = frame.model;
  const glm::dmat4& view = frame.camera.view;
  const glm::dmat4 model_view = view * model;
  const glm::dvec3 light_position =
      frame.scene_center + scene::kLightDistance * frame.scene_radius * frame.light_direction;
  switch (q) {
    case BuiltinQuantity::model: return mat(model);
    case BuiltinQuantity::view: return mat(view);
    case BuiltinQuantity::projection: return mat(frame.camera.projection);
    case BuiltinQuantity::model_view: return mat(model_view);
    case BuiltinQuantity::model_view_projection: return mat(frame.camera.projection * model_view);
    case BuiltinQuantity::normal_matrix_world: return mat(glm::transpose(glm::inverse(glm::dmat3(model))));
    case BuiltinQuantity::normal_matrix_eye: return mat(glm::transpose(glm::inverse(glm::dmat3(model_view))));
    case BuiltinQuantity::eye_position_world: return vec(frame.camera.eye, 1.0);
    case BuiltinQuantity::eye_position_eye: return vec(glm::dvec3(0.0), 1.0);
    case BuiltinQuantity::light_direction_world: return vec(frame.light_direction, 0.0);
    case BuiltinQuantity::light_direction_eye:
      return vec(glm::normalize(glm::dmat3(view) * frame.light_direction), 0.0);
    case BuiltinQuantity::light_position_world: return vec(light_position, 1.0);
    case BuiltinQuantity::light_position_eye: return vec(glm::dvec3(view * glm::dvec4(light_position, 1.0)), 1.0);
    case BuiltinQuantity::viewport_size: return {double(frame.width), double(frame.height)};
    case BuiltinQuantity::time: return {0.0};
  }
  return {};
}

UserProgram::UserProgram(const scene::UserShaderSpec& spec)
    : program_(link_user_program(spec.vertex_source, spec.fragment_source, spec.position_attribute,
                                 spec.normal_attribute, spec.output)),
      interface_(program_interface(program_.id())) {
  const std::string at = spec.where + ": shader " + spec.describe() + ": ";
  std::string declared;
  for (const ShaderVariable& a : interface_.attributes) declared += (declared.empty() ? "" : ", ") + a.describe();
  for (const ShaderVariable& a : interface_.attributes) {
    if (a.name == spec.position_attribute) {
      position_ = a.location;
    } else if (a.name == spec.normal_attribute) {
      normal_ = a.location;
    } else {
      throw Error(ExitCode::input,
                  at + "attribute '" + a.name + "' (" + glsl_type_name(a.type) +
                      ") is active, but the mesh feeds only positions (attributes.position = \"" +
                      spec.position_attribute + "\") and normals (attributes.normal = \"" + spec.normal_attribute +
                      "\"); the models have no texture coordinates, tangents or colours. Active attributes: " +
                      declared);
    }
  }
  if (position_ < 0) {
    throw Error(ExitCode::input, at + "no active attribute '" + spec.position_attribute +
                                     "' for the positions (attributes.position); active attributes: " +
                                     (declared.empty() ? "none" : declared));
  }
  for (const ShaderVariable& a : interface_.attributes) {
    if ((a.name == spec.position_attribute || a.name == spec.normal_attribute) && a.type != GL_FLOAT_VEC3 &&
        a.type != GL_FLOAT_VEC4) {
      throw Error(ExitCode::input, at + "attribute '" + a.name + "' is " + glsl_type_name(a.type) +
                                       "; positions and normals feed a vec3 (or a vec4, w = 1)");
    }
  }
  // The colour output: the one named, else the only one.
  std::string outputs;
  for (const ShaderVariable& o : interface_.outputs) outputs += (outputs.empty() ? "" : ", ") + o.describe();
  const ShaderVariable* colour = nullptr;
  for (const ShaderVariable& o : interface_.outputs) {
    if (spec.output.empty() ? interface_.outputs.size() == 1 : o.name == spec.output) colour = &o;
  }
  if (!colour) {
    throw Error(ExitCode::input,
                at + (spec.output.empty() ? "the fragment stage has " + std::to_string(interface_.outputs.size()) +
                                                " outputs; say which is the colour (output = \"name\")"
                                          : "no active fragment output '" + spec.output + "'") +
                    "; active outputs: " + (outputs.empty() ? "none" : outputs));
  }
  if (colour->type != GL_FLOAT_VEC4) {
    throw Error(ExitCode::input, at + "output '" + colour->name + "' is " + glsl_type_name(colour->type) +
                                     "; the colour output must be a vec4 (the target is RGBA)");
  }
  output_ = colour->location < 0 ? 0 : colour->location;
}

std::vector<std::string> UserProgram::check_bindings(const scene::UserShaderSpec& spec,
                                                     const lighting::AnyParams& lighting) const {
  const std::string at = spec.where + ": shader " + spec.describe() + ": ";
  const std::string declared = "the program's active uniforms:\n" + interface_.describe_uniforms();
  if (!interface_.uniform_blocks.empty()) {
    throw Error(ExitCode::input, at + "uniform block '" + interface_.uniform_blocks.front() +
                                     "' is not supported: gooch binds uniforms of the default block only (a block's "
                                     "layout is the engine's to fill); " + declared);
  }
  const std::vector<Element> all = elements(interface_);
  for (const Element& e : all) {
    if (!supported_type(e.uniform->type)) {
      throw Error(ExitCode::input, at + "uniform '" + e.name + "' is " + glsl_type_name(e.uniform->type) +
                                       ", which gooch cannot bind (supported: float, int, uint, bool, vec2-4, "
                                       "ivec2-4, mat3, mat4; the models have no textures); " + declared);
    }
    const scene::UniformBinding* b = binding_of(spec, e);
    if (!b) {
      throw Error(ExitCode::input, at + "uniform '" + e.name + "' (" + glsl_type_name(e.uniform->type) +
                                       ") is active but not bound: add it to shader.uniforms (gooch never leaves "
                                       "a uniform at GL's zero); " + declared);
    }
    const Resolved r = resolve(b->value, lighting, nullptr);
    if (!fits(e.uniform->type, r)) {
      throw Error(ExitCode::input, b->where + ": shader.uniforms: '" + b->uniform + "' is a " +
                                       glsl_type_name(e.uniform->type) + " in the program, bound to " + r.what +
                                       " (" + b->value.describe() + ")");
    }
  }
  std::vector<std::string> warnings;
  for (const scene::UniformBinding& b : spec.uniforms) {
    bool used = false;
    for (const Element& e : all) used = used || binding_of(spec, e) == &b;
    if (!used) {
      warnings.push_back(b.where + ": shader.uniforms: '" + b.uniform +
                         "' names no active uniform of the program (the compiler removes uniforms that do not "
                         "reach an output); the binding is ignored");
    }
  }
  return warnings;
}

void UserProgram::draw(const scene::UserShaderSpec& spec, const lighting::AnyParams& lighting, const GpuMesh& mesh,
                       const UserFrame& frame) const {
  program_.use();
  for (const Element& e : elements(interface_)) {
    const scene::UniformBinding* b = binding_of(spec, e);
    if (!b) throw Error(ExitCode::internal, "uniform " + e.name + " unbound at draw (check_bindings first)");
    const GLint location = glGetUniformLocation(program_.id(), e.name.c_str());
    set_uniform(location, e.uniform->type, resolve(b->value, lighting, &frame));
  }
  check_errors(("setting the uniforms of " + program_.name()).c_str());
  // The colour output to attachment 0 wherever its location puts it.
  std::vector<GLenum> buffers(std::size_t(output_ + 1), GL_NONE);
  buffers[std::size_t(output_)] = GL_COLOR_ATTACHMENT0;
  glDrawBuffers(GLsizei(buffers.size()), buffers.data());
  apply_depth_convention(frame.camera.reversed_depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(frame.camera.reversed_depth ? GL_GREATER : GL_LESS);
  mesh.draw_at(position_, normal_);
  const GLenum first = GL_COLOR_ATTACHMENT0;
  glDrawBuffers(1, &first);
  check_errors(("drawing " + program_.name()).c_str());
}

}  // namespace gooch::render
