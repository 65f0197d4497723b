// Programs (harness/render/program.h): a uniform that is not active cannot be
// set silently, a model's fields are checked against what its program reads,
// and a driver's compile error names the embedded file and line it is in.
#include "harness/render/program.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "harness/core/error.h"
#include "harness/render/lighting_binding.h"
#include "harness/render/shade_probe.h"
#include "harness/render/shader_source.h"
#include "harness/render/surface_pass.h"
#include "tests/support/gl_test.h"

namespace gooch::render {
namespace {

// The 1-based line of the first occurrence of `text` in an embedded file.
int line_of(std::string_view file, std::string_view text) {
  const std::string_view source = embedded_shader(file);
  const std::size_t at = source.find(text);
  EXPECT_NE(at, std::string_view::npos) << text << " in " << file;
  return 1 + int(std::count(source.begin(), source.begin() + std::ptrdiff_t(at), '\n'));
}

std::string compile_error(const ProgramSources& sources) {
  try {
    Program p(sources);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kVertex = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";

TEST(ShaderLog, SourceStringNumbersBecomeEmbeddedPaths) {
  const int n = shader_file_number("lighting/gooch.glsl");
  EXPECT_EQ(shader_file_path(n), "lighting/gooch.glsl");
  EXPECT_EQ(shader_file_path(0), "");  // the composed text's own #version and #define lines
  const std::string s = std::to_string(n);
  EXPECT_EQ(name_shader_files(s + ":" + std::to_string(n * kShaderLineBlock + 12) + "(3): error: x\n" + s + "(" +
                              std::to_string(n * kShaderLineBlock + 4) + ") : error C1008: y\nERROR: " + s + ":" +
                              std::to_string(n * kShaderLineBlock + 9) + ": z\n0:1(1): w\n" + "0:" +
                              std::to_string(n * kShaderLineBlock + 5) + "(2): v"),
            "lighting/gooch.glsl:12(3): error: x\nlighting/gooch.glsl(4) : error C1008: y\n"
            "ERROR: lighting/gooch.glsl:9: z\n0:1(1): w\nlighting/gooch.glsl:5(2): v");
}

TEST(ShaderLog, ComposedTextMarksEveryFileWithItsNumber) {
  const std::string s = compose_shader("harness/render/shaders/surface.frag", {"SRGB_OUTPUT"},
                                       {{"MODEL", "lighting/lambert.glsl"}});
  const auto directive = [](std::string_view file, int line) {
    const int n = shader_file_number(file);
    return "#line " + std::to_string(n * kShaderLineBlock + line) + " " + std::to_string(n) + "\n";
  };
  EXPECT_EQ(s.rfind("#version 330 core\n#define SRGB_OUTPUT\n" + directive("harness/render/shaders/surface.frag", 2), 0),
            0u)
      << s.substr(0, 120);
  EXPECT_NE(s.find(directive("lighting/lambert.glsl", 1)), std::string::npos);
  // After the MODEL include, the stage file resumes at the line that follows it.
  const int after = line_of("harness/render/shaders/surface.frag", "#include \"MODEL\"") + 1;
  EXPECT_NE(s.find(directive("harness/render/shaders/surface.frag", after)), std::string::npos);
}

class GlProgram : public testing::GlTest {};

TEST_F(GlProgram, ACompileErrorInAnIncludedFileNamesThatFileAndLine) {
  // `ka` broken by a define: the error is on LambertParams' `float ka;` line
  // of lighting/lambert.glsl, included through MODEL into the probe.
  const std::string what = compile_error(
      {"broken", compose_shader("harness/render/shaders/shade_probe.vert"), "",
       compose_shader("harness/render/shaders/shade_probe.frag", {"ka +"}, {{"MODEL", "lighting/lambert.glsl"}})});
  const std::string where = "lighting/lambert.glsl:" + std::to_string(line_of("lighting/lambert.glsl", "float ka;"));
  EXPECT_NE(what.find(where), std::string::npos) << "expected " << where << " in:\n" << what;
  context->take_debug_messages();  // the driver's report of the error this test made
}

TEST_F(GlProgram, ACompileErrorInTheStageFileAfterItsIncludesNamesItsOwnLine) {
  // No shade() in the aliased file: the error is on the stage file's call.
  const std::string what = compile_error(
      {"no_shade", compose_shader("harness/render/shaders/surface.vert"), "",
       compose_shader("harness/render/shaders/surface.frag", {},
                      {{"MODEL", "harness/render/shaders/surface_view.glsl"}})});
  const std::string where = "harness/render/shaders/surface.frag:" +
                            std::to_string(line_of("harness/render/shaders/surface.frag", "encode_output(shade("));
  EXPECT_NE(what.find(where), std::string::npos) << "expected " << where << " in:\n" << what;
  context->take_debug_messages();
}

TEST_F(GlProgram, SettingAnInactiveUniformFailsLoudlyUnderTest) {
  ASSERT_TRUE(strict_uniforms()) << "tests run with GOOCH_STRICT_UNIFORMS=1 (test_main.cpp, CTest)";
  const Program p({"colour", kVertex, "",
                   "#version 330 core\nuniform vec4 u_color;\nuniform float u_values[4];\nout vec4 c;\n"
                   "void main() { c = u_color + vec4(u_values[2]); }\n"});
  EXPECT_TRUE(p.is_active("u_color"));
  EXPECT_TRUE(p.is_active("u_values"));  // arrays by name, without [0]
  p.use();
  p.set("u_color", glm::vec4(1.0f));
  try {
    p.set("u_colour", glm::vec4(1.0f));  // a renamed uniform
    FAIL() << "set() of an inactive uniform did not throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::internal);
    EXPECT_NE(std::string(e.what()).find("program 'colour': uniform 'u_colour' is not active"), std::string::npos)
        << e.what();
  }
  p.set_if_active("u_colour", glm::vec4(1.0f));  // for what a variant may drop: no error
}

TEST_F(GlProgram, EveryModelsFieldsAreReadByItsProgramsAndARenameIsCaught) {
  // Built for every model, per pixel, per vertex and in the probe: each
  // build checks the model's visit() list (require_model_uniforms).
  ShadeProbe probe;
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    const lighting::AnyParams params = lighting::default_params(m.name);
    EXPECT_NO_THROW(build_model_program(params)) << m.name;
    EXPECT_NO_THROW(build_model_program(params, {.per_vertex = true})) << m.name;
    EXPECT_NO_THROW(probe.evaluate(params, {})) << m.name;
  }
  // Lambert's kd renamed in the GLSL only: the program no longer reads lambert.kd.
  std::string fragment = compose_shader("harness/render/shaders/surface.frag", {"FACE_NORMAL_FALLBACK"},
                                        {{"MODEL", "lighting/lambert.glsl"}});
  for (const std::string from : {"vec3 kd;", "lambert.kd"}) {
    const std::string to = from == "vec3 kd;" ? "vec3 diffuse;" : "lambert.diffuse";
    for (std::size_t at = fragment.find(from); at != std::string::npos; at = fragment.find(from, at)) {
      fragment.replace(at, from.size(), to);
    }
  }
  const Program renamed({"renamed", compose_shader("harness/render/shaders/surface.vert"), "", fragment});
  try {
    require_model_uniforms(renamed, lighting::default_params("lambert"));
    FAIL() << "a renamed field passed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not read lambert.kd of lighting/lambert.glsl"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gooch::render
