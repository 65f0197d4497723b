#pragma once
// A linked GL program built from composed shader sources. Compile and link
// failures throw gooch::Error with the program's name, the stage and the
// driver's info log. Uniform locations are cached by name.
//
// Setting a uniform that is not active in the program (GL's location -1) is
// an error where it matters: a renamed GLSL field would otherwise silently
// stop being set. set() throws gooch::Error(ExitCode::internal) naming the
// program and the uniform in debug builds and wherever GOOCH_STRICT_UNIFORMS
// is set (every CTest test sets it); in a release build outside the tests it
// is GL's no-op. set_if_active() is for a uniform that a variant may
// legitimately lose to the compiler (a model that ignores the view direction
// makes u_gaze dead). Model parameters are checked once per program against
// the model's visit() list (require_model_uniforms, lighting_binding.h).

#include <functional>
#include <glm/glm.hpp>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "harness/core/error.h"

#include "harness/gl/gl.h"
#include "harness/gl/gl_object.h"

namespace gooch::render {

// Whether Program::set on an inactive uniform throws: in debug builds, and
// where the environment sets GOOCH_STRICT_UNIFORMS (not "0"). Read once.
bool strict_uniforms();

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
  // Whether `uniform` is active, as GL names it after linking ("gooch.kd",
  // arrays without their "[0]"); the names are queried once, at link.
  bool is_active(const std::string& uniform) const { return active_.count(uniform) != 0; }

  void set(const std::string& uniform, float v) const;
  void set(const std::string& uniform, int v) const;
  void set(const std::string& uniform, bool v) const;
  void set(const std::string& uniform, const glm::vec2& v) const;
  void set(const std::string& uniform, const glm::vec3& v) const;
  void set(const std::string& uniform, const glm::vec4& v) const;
  void set(const std::string& uniform, const glm::mat3& v) const;
  void set(const std::string& uniform, const glm::mat4& v) const;
  void set(const std::string& uniform, const float* values, int count) const;  // float array

  template <typename T>
  void set_if_active(const std::string& uniform, const T& value) const {
    if (is_active(uniform)) set(uniform, value);
  }

 private:
  // The location of a uniform to set: throws (see the file comment) when it
  // is not active and set() is strict.
  GLint settable(const std::string& uniform) const;
  gl::ProgramObject program_;
  std::string name_;
  std::set<std::string> active_;
  mutable std::unordered_map<std::string, GLint> locations_;
};

}  // namespace gooch::render
