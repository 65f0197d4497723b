#pragma once
// A linked GL program built from composed shader sources. Compile and link
// failures throw gooch::Error with the program's name, the stage and the
// driver's info log. Uniform locations are cached by name; setting a uniform
// the program does not have is a no-op (GL's rule for location -1), which
// lets one parameter struct feed several variants.

#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "harness/core/error.h"

#include "harness/gl/gl.h"
#include "harness/gl/gl_object.h"

namespace gooch::render {

struct ProgramSources {
  std::string name;      // for messages, e.g. "surface[gooch]"
  std::string vertex;    // composed text
  std::string geometry;  // optional
  std::string fragment;
};

// How a program is built beyond its sources (a user's program needs these;
// gooch's own use the defaults).
struct ProgramBuildOptions {
  // Locations given before linking (glBindAttribLocation,
  // glBindFragDataLocation); a layout(location) in the GLSL wins over them.
  std::vector<std::pair<std::string, GLuint>> attribute_locations, output_locations;
  // How compile and link logs are shown: turns a driver's log of `stage`
  // ("vertex", "geometry", "fragment", or "link") into one naming files and
  // lines (user shaders: scene::name_user_lines); empty: the log as it is.
  // `failure` is the exit code of a failed build: a bug for gooch's own
  // shaders, the user's input for theirs.
  std::function<std::string(std::string_view log, std::string_view stage)> name_files;
  ExitCode failure = ExitCode::internal;
};

class Program {
 public:
  // Compiles and links; the shaders and the program are owned from the call
  // that makes them, so a compile or link failure leaks nothing. Move-only.
  explicit Program(const ProgramSources& sources, const ProgramBuildOptions& options = {});

  void use() const;
  GLuint id() const { return program_.id(); }
  const std::string& name() const { return name_; }
  GLint location(const std::string& uniform) const;

  void set(const std::string& uniform, float v) const;
  void set(const std::string& uniform, int v) const;
  void set(const std::string& uniform, bool v) const;
  void set(const std::string& uniform, const glm::vec2& v) const;
  void set(const std::string& uniform, const glm::vec3& v) const;
  void set(const std::string& uniform, const glm::vec4& v) const;
  void set(const std::string& uniform, const glm::mat3& v) const;
  void set(const std::string& uniform, const glm::mat4& v) const;
  void set(const std::string& uniform, const float* values, int count) const;  // float array

 private:
  gl::ProgramObject program_;
  std::string name_;
  mutable std::unordered_map<std::string, GLint> locations_;
};

}  // namespace gooch::render
