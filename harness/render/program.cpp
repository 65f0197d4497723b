#include "harness/render/program.h"

#include <algorithm>
#include <cstdlib>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "harness/core/error.h"
#include "harness/render/shader_source.h"

namespace gooch::render {

using namespace gooch::gl;

namespace {

std::string info_log(GLuint object, bool is_program) {
  GLint n = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &n);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &n);
  }
  std::vector<char> log(size_t(n > 0 ? n : 1), '\0');
  if (is_program) {
    glGetProgramInfoLog(object, n, nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, n, nullptr, log.data());
  }
  return std::string(log.data());
}

std::string shown(const ProgramBuildOptions& options, const std::string& log, std::string_view stage) {
  return options.name_files ? options.name_files(log, stage) : name_shader_files(log);
}

gl::Shader compile(GLenum stage, const std::string& source, const std::string& program,
                   const ProgramBuildOptions& options, const char* stage_name) {
  gl::Shader s = gl::Shader::create(stage);
  const char* text = source.c_str();
  glShaderSource(s.id(), 1, &text, nullptr);
  glCompileShader(s.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(s.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    throw Error(options.failure, "glCompileShader(" + std::string(stage_name) + ") of program '" + program +
                                     "' failed:\n" + shown(options, info_log(s.id(), false), stage_name));
  }
  return s;
}

std::set<std::string> active_uniform_names(GLuint program) {
  std::set<std::string> names;
  GLint count = 0, longest = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
  std::vector<char> buffer(std::size_t(std::max(longest, 1)));
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, GLuint(i), GLsizei(buffer.size()), &length, &size, &type, buffer.data());
    std::string name(buffer.data(), std::size_t(length));
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0) name.resize(name.size() - 3);
    names.insert(std::move(name));
  }
  check_errors("glGetActiveUniform");
  return names;
}

}  // namespace

bool strict_uniforms() {
#ifndef NDEBUG
  return true;
#else
  static const bool strict = [] {
    const char* value = std::getenv("GOOCH_STRICT_UNIFORMS");
    return value != nullptr && *value != '\0' && std::string(value) != "0";
  }();
  return strict;
#endif
}

Program::Program(const ProgramSources& sources, const ProgramBuildOptions& options) : name_(sources.name) {
  std::vector<gl::Shader> shaders;
  shaders.push_back(compile(GL_VERTEX_SHADER, sources.vertex, name_, options, "vertex"));
  if (!sources.geometry.empty()) {
    shaders.push_back(compile(GL_GEOMETRY_SHADER, sources.geometry, name_, options, "geometry"));
  }
  shaders.push_back(compile(GL_FRAGMENT_SHADER, sources.fragment, name_, options, "fragment"));
  gl::ProgramObject program = gl::ProgramObject::create();
  for (const gl::Shader& s : shaders) glAttachShader(program.id(), s.id());
  for (const auto& [name, location] : options.attribute_locations) {
    glBindAttribLocation(program.id(), location, name.c_str());
  }
  for (const auto& [name, location] : options.output_locations) {
    glBindFragDataLocation(program.id(), location, name.c_str());
  }
  glLinkProgram(program.id());
  for (const gl::Shader& s : shaders) glDetachShader(program.id(), s.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    throw Error(options.failure,
                "glLinkProgram of program '" + name_ + "' failed:\n" + shown(options, info_log(program.id(), true), "link"));
  }
  check_errors(("building program " + name_).c_str());
  program_ = std::move(program);
  active_ = active_uniform_names(program_.id());
}

void Program::use() const { glUseProgram(program_.id()); }

GLint Program::location(const std::string& uniform) const {
  auto it = locations_.find(uniform);
  if (it != locations_.end()) return it->second;
  const GLint loc = glGetUniformLocation(program_.id(), uniform.c_str());
  locations_.emplace(uniform, loc);
  return loc;
}

GLint Program::settable(const std::string& uniform) const {
  const GLint loc = location(uniform);
  if (loc == -1 && strict_uniforms()) {
    throw Error(ExitCode::internal, "program '" + name_ + "': uniform '" + uniform +
                                        "' is not active (a name the GLSL does not have, or one this variant does "
                                        "not read: set_if_active)");
  }
  return loc;
}

// glProgramUniform* (GL 4.1) would avoid binding, but 3.3 is the floor, so
// these set uniforms on the program in use; callers use() first.
void Program::set(const std::string& u, float v) const { glUniform1f(settable(u), v); }
void Program::set(const std::string& u, int v) const { glUniform1i(settable(u), v); }
void Program::set(const std::string& u, bool v) const { glUniform1i(settable(u), v ? 1 : 0); }
void Program::set(const std::string& u, const glm::vec2& v) const { glUniform2fv(settable(u), 1, glm::value_ptr(v)); }
void Program::set(const std::string& u, const glm::vec3& v) const { glUniform3fv(settable(u), 1, glm::value_ptr(v)); }
void Program::set(const std::string& u, const glm::vec4& v) const { glUniform4fv(settable(u), 1, glm::value_ptr(v)); }
void Program::set(const std::string& u, const glm::mat3& v) const {
  glUniformMatrix3fv(settable(u), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const std::string& u, const glm::mat4& v) const {
  glUniformMatrix4fv(settable(u), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const std::string& u, const float* values, int count) const {
  glUniform1fv(settable(u), count, values);
}

}  // namespace gooch::render
