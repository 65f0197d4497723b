#include <gtest/gtest.h>

#include <algorithm>

#include "harness/core/error.h"
#include "harness/render/shader_source.h"

namespace gooch::render {
namespace {

TEST(ShaderSource, EmbedsTheFilesOfTheTree) {
  EXPECT_NE(embedded_shader("lighting/lambert.glsl").find("uniform LambertParams lambert"), std::string::npos);
  EXPECT_THROW(embedded_shader("lighting/nope.glsl"), Error);
}

TEST(ShaderSource, ComposeResolvesIncludesAliasesAndDefines) {
  const std::string s =
      compose_shader("harness/render/shaders/surface.frag", {"SRGB_OUTPUT", "FOO 3"}, {{"MODEL", "lighting/lambert.glsl"}});
  EXPECT_EQ(s.rfind("#version 330 core\n#define SRGB_OUTPUT\n#define FOO 3\n", 0), 0u) << s.substr(0, 80);
  EXPECT_NE(s.find("vec3 safe_normalize"), std::string::npos);
  EXPECT_NE(s.find("uniform LambertParams lambert"), std::string::npos);
  EXPECT_EQ(s.find("#include"), std::string::npos);
}

TEST(ShaderSource, MissingIncludeNamesFileAndLine) {
  // The line of the MODEL include, counted in the embedded source itself.
  const std::string_view source = embedded_shader("harness/render/shaders/surface.frag");
  const std::size_t at = source.find("#include \"MODEL\"");
  ASSERT_NE(at, std::string_view::npos);
  const std::string line = std::to_string(1 + std::count(source.begin(), source.begin() + std::ptrdiff_t(at), '\n'));
  try {
    compose_shader("harness/render/shaders/surface.frag", {}, {{"MODEL", "lighting/missing.glsl"}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("surface.frag:" + line + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lighting/missing.glsl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gooch::render
