// A user's own program (harness/render/user_program.h): compile errors with
// the user's file:line through includes, the interface as GL reports it,
// the bindings' checks, and the attribute and output locations a user's
// layout(location) picks reaching the mesh and the target.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "harness/core/error.h"
#include "harness/render/render_target.h"
#include "harness/render/user_program.h"
#include "lighting/gooch.h"
#include "models/procedural.h"
#include "tests/support/gl_test.h"

namespace gooch::render {
namespace {

namespace fs = std::filesystem;
using namespace gooch::gl;

fs::path source_dir() {
  const char* dir = std::getenv("GOOCH_SOURCE_DIR");
  return dir ? fs::path(dir) : fs::path(GOOCH_SOURCE_DIR_FALLBACK);
}

fs::path shaders() { return source_dir() / "references/user-shaders/shaders"; }

class GlUserProgram : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    dir_ = fs::temp_directory_path() / ("gooch-user-program-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::remove_all(dir_);
    testing::GlTest::TearDown();
  }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  scene::UserShaderSource compose(const fs::path& p, const std::vector<fs::path>& include = {}) {
    scene::IncludeOptions o;
    o.include_dirs = include;
    o.display_root = p.parent_path();
    return scene::compose_user_shader(p, o);
  }
  // A spec of the two files with the position fed to `position`, as a suite's
  // [case.shader] at suite.toml:1:1 would give it.
  scene::UserShaderSpec spec_of(const fs::path& vert, const fs::path& frag, const char* position) {
    scene::UserShaderSpec s;
    s.vertex_source = compose(vert);
    s.fragment_source = compose(frag);
    s.position_attribute = position;
    s.where = "suite.toml:1:1";
    return s;
  }
  // The world-space engine shader (references/user-shaders/shaders/world).
  scene::UserShaderSpec world_spec() {
    scene::UserShaderSpec s;
    s.vertex = shaders() / "world/npr.vert";
    s.fragment = shaders() / "world/npr.frag";
    s.vertex_source = compose(s.vertex);
    s.fragment_source = compose(s.fragment);
    s.position_attribute = "inPosition";
    s.normal_attribute = "inNormal";
    s.where = "suite.toml:3:1";
    const auto bind = [&](const char* name, scene::UniformValue v) {
      s.uniforms.push_back({name, std::move(v), std::string("suite.toml:9:") + name});
    };
    const auto builtin = [](scene::BuiltinQuantity q) {
      scene::UniformValue v;
      v.kind = scene::UniformValue::Kind::builtin;
      v.builtin = q;
      return v;
    };
    const auto field = [](const char* f) {
      scene::UniformValue v;
      v.kind = scene::UniformValue::Kind::lighting_field;
      v.field = f;
      return v;
    };
    const auto number = [](double x, bool integer = false) {
      scene::UniformValue v;
      v.kind = integer ? scene::UniformValue::Kind::integer : scene::UniformValue::Kind::number;
      v.numbers = {x};
      return v;
    };
    scene::UniformValue zero3;
    zero3.kind = scene::UniformValue::Kind::vector;
    zero3.numbers = {0.0, 0.0, 0.0};
    bind("uModel", builtin(scene::BuiltinQuantity::model));
    bind("uNormalMatrix", builtin(scene::BuiltinQuantity::normal_matrix_world));
    bind("uViewProj", builtin(scene::BuiltinQuantity::model_view_projection));
    bind("lights[0].position", builtin(scene::BuiltinQuantity::light_position_world));
    bind("lights[0].color", zero3);
    bind("lights[0].intensity", number(1.0));
    bind("lights[1].position", zero3);
    bind("lights[1].color", zero3);
    bind("lights[1].intensity", number(0.0));
    bind("uLightCount", number(1, true));
    bind("uCameraPos", builtin(scene::BuiltinQuantity::eye_position_world));
    bind("uBaseColor", field("kd"));
    bind("uCoolBlue", field("b"));
    bind("uWarmYellow", field("y"));
    bind("uAlpha", field("alpha"));
    bind("uBeta", field("beta"));
    bind("uSpecular", field("ks"));
    bind("uShininess", field("exponent"));
    return s;
  }
  // Draws `p` over the unit quad (z = 0, normals +z, covering the centre)
  // into an 8x8 RGBA8 target cleared to opaque black, and reads it back.
  Image8 draw_on_unit_quad(const UserProgram& p, const scene::UserShaderSpec& s, const UserFrame& frame) {
    models::Mesh quad;
    quad.name = "quad";
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.normals.assign(4, glm::vec3(0, 0, 1));
    quad.indices = {0, 1, 2, 0, 2, 3};
    const GpuMesh mesh(quad);
    RenderTarget t({8, 8, scene::ColorFormat::rgba8, scene::DepthFormat::d24, 1});
    t.bind_for_drawing();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    p.draw(s, gooch_params, mesh, frame);
    return t.read_8bit();
  }
  std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return "";
  }
  fs::path dir_;
  lighting::AnyParams gooch_params = lighting::GoochParams{};
};

TEST_F(GlUserProgram, ACompileErrorNamesTheUsersFileAndLineThroughIncludes) {
  write("inc/light.glsl", "// light\nvec3 light() {\n  return vec3(1.0) + undeclared_thing;\n}\n");
  const fs::path vert = write("a.vert", "#version 330 core\nin vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n");
  const fs::path frag = write("a.frag",
                              "#version 330 core\n#include <light.glsl>\nout vec4 c;\nvoid main() {\n"
                              "  c = vec4(light(), 1.0);\n  not_declared_either;\n}\n");
  const std::string e =
      error_of([&] { link_user_program(compose(vert), compose(frag, {dir_ / "inc"}), "p", "", ""); });
  // The driver reported the failed compile through KHR_debug too, as expected here.
  (void)context->take_debug_messages();
  EXPECT_NE(e.find("inc/light.glsl:3("), std::string::npos) << e;
  EXPECT_NE(e.find("a.frag:6("), std::string::npos) << e;
  EXPECT_NE(e.find("undeclared_thing"), std::string::npos) << e;
}

// A variant is the same file with other defines: its errors name the user's
// file and line, not the composed text's (the defines shift every line after #version).
TEST_F(GlUserProgram, ACompileErrorInOneVariantNamesTheUsersFileAndLine) {
  const fs::path vert = write("v.vert", "#version 330 core\nin vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n");
  const fs::path frag = write("v.frag",
                              "#version 330 core\nout vec4 c;\nvoid main() {\n#ifdef BROKEN\n"
                              "  c = vec4(undeclared_in_variant, 1.0);\n#else\n  c = TINT;\n#endif\n}\n");
  scene::IncludeOptions o;
  o.display_root = dir_;
  const auto variant = [&](const scene::ShaderDefines& d) {
    return link_user_program(scene::compose_user_shader(vert, o, d), scene::compose_user_shader(frag, o, d), "p", "",
                             "");
  };
  EXPECT_NE(variant({{"TINT", "vec4(1.0)"}}).id(), 0u);
  std::string e = error_of([&] { variant({{"BROKEN", ""}, {"A", "1"}, {"B", "2"}}); });
  (void)context->take_debug_messages();
  EXPECT_NE(e.find("v.frag:5("), std::string::npos) << e;
  EXPECT_NE(e.find("undeclared_in_variant"), std::string::npos) << e;
  // A value that does not compile shows where the macro is used.
  e = error_of([&] { variant({{"TINT", "vec4(nowhere)"}}); });
  (void)context->take_debug_messages();
  EXPECT_NE(e.find("v.frag:7("), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere"), std::string::npos) << e;
}

TEST_F(GlUserProgram, TheInterfaceNamesStructArrayMembersWithTheirTypes) {
  const UserProgram p(world_spec());
  const ProgramInterface& in = p.interface();
  const auto find = [&](const std::string& name) -> const ShaderVariable* {
    for (const ShaderVariable& u : in.uniforms) {
      if (u.name == name) return &u;
    }
    return nullptr;
  };
  ASSERT_NE(find("lights[1].position"), nullptr) << in.describe_uniforms();
  EXPECT_EQ(glsl_type_name(find("lights[1].position")->type), "vec3");
  EXPECT_EQ(glsl_type_name(find("lights[0].intensity")->type), "float");
  EXPECT_EQ(glsl_type_name(find("uLightCount")->type), "int");
  EXPECT_EQ(glsl_type_name(find("uNormalMatrix")->type), "mat3");
  ASSERT_EQ(in.outputs.size(), 1u);
  EXPECT_EQ(in.outputs[0].name, "fragColor");
  ASSERT_EQ(in.attributes.size(), 2u);
  EXPECT_TRUE(p.check_bindings(world_spec(), gooch_params).empty());
}

TEST_F(GlUserProgram, AnUnboundUniformIsAnErrorListingWhatTheShaderDeclares) {
  scene::UserShaderSpec s = world_spec();
  s.uniforms.erase(std::remove_if(s.uniforms.begin(), s.uniforms.end(),
                                  [](const auto& b) { return b.uniform == "lights[1].color"; }),
                   s.uniforms.end());
  const UserProgram p(s);
  const std::string e = error_of([&] { (void)p.check_bindings(s, gooch_params); });
  EXPECT_NE(e.find("suite.toml:3:1: shader "), std::string::npos) << e;
  EXPECT_NE(e.find("uniform 'lights[1].color' (vec3) is active but not bound"), std::string::npos) << e;
  EXPECT_NE(e.find("  float uShininess\n"), std::string::npos) << e;
}

TEST_F(GlUserProgram, AWrongTypeIsAnErrorAtTheBinding) {
  scene::UserShaderSpec s = world_spec();
  for (auto& b : s.uniforms) {
    if (b.uniform == "uCoolBlue") b.value.field = "kd";  // a vec3 for a float
  }
  const UserProgram p(s);
  const std::string e = error_of([&] { (void)p.check_bindings(s, gooch_params); });
  EXPECT_NE(e.find("suite.toml:9:uCoolBlue: shader.uniforms: 'uCoolBlue' is a float in the program, bound to a vec3 "
                   "(lighting.kd)"),
            std::string::npos)
      << e;
}

TEST_F(GlUserProgram, ABindingOfNoActiveUniformIsAWarning) {
  scene::UserShaderSpec s = world_spec();
  scene::UniformValue v;
  v.numbers = {1.0};
  s.uniforms.push_back({"uExposure", v, "suite.toml:20:1"});
  const UserProgram p(s);
  const std::vector<std::string> w = p.check_bindings(s, gooch_params);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("suite.toml:20:1: shader.uniforms: 'uExposure' names no active uniform"), std::string::npos)
      << w[0];
}

// Each refusal alone in its program, so that each is reached: a block is
// checked before the default block's uniforms, and would hide a sampler.
TEST_F(GlUserProgram, UniformBlocksAreRefusedByName) {
  const fs::path vert = write("b.vert", "#version 330 core\nin vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n");
  const fs::path frag = write("b.frag",
                              "#version 330 core\nlayout(std140) uniform Material { vec4 tint; };\n"
                              "out vec4 c;\nvoid main() { c = tint; }\n");
  scene::UserShaderSpec s = spec_of(vert, frag, "p");
  const UserProgram p(s);
  const std::string e = error_of([&] { (void)p.check_bindings(s, gooch_params); });
  EXPECT_NE(e.find("uniform block 'Material' is not supported"), std::string::npos) << e;
}

TEST_F(GlUserProgram, SamplersAreRefusedByName) {
  const fs::path vert = write("s.vert", "#version 330 core\nin vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n");
  const fs::path frag = write("s.frag",
                              "#version 330 core\nuniform sampler2D ramp;\nout vec4 c;\n"
                              "void main() { c = texture(ramp, vec2(0.5)); }\n");
  scene::UserShaderSpec s = spec_of(vert, frag, "p");
  const UserProgram p(s);
  const std::string e = error_of([&] { (void)p.check_bindings(s, gooch_params); });
  EXPECT_NE(e.find("uniform 'ramp' is sampler2D, which gooch cannot bind"), std::string::npos) << e;
}

TEST_F(GlUserProgram, AttributesTheMeshCannotFeedAreErrors) {
  const fs::path vert = write("t.vert",
                              "#version 330 core\nin vec3 p;\nin vec2 uv;\nout vec2 t;\n"
                              "void main() { t = uv; gl_Position = vec4(p, 1.0); }\n");
  const fs::path frag = write("t.frag", "#version 330 core\nin vec2 t;\nout vec4 c;\nvoid main() { c = vec4(t, 0, 1); }\n");
  scene::UserShaderSpec s = spec_of(vert, frag, "p");
  const std::string e = error_of([&] { UserProgram p(s); });
  EXPECT_NE(e.find("attribute 'uv' (vec2) is active, but the mesh feeds only positions"), std::string::npos) << e;
}

// A user's layout(location) for an attribute and for the colour output:
// the normal arrives at location 2 and the colour, at output location 1,
// is what the target holds.
TEST_F(GlUserProgram, LocationsTheUserFixedReachTheMeshAndTheTarget) {
  const fs::path vert = write("l.vert",
                              "#version 330 core\nlayout(location = 3) in vec3 pos;\nlayout(location = 2) in vec3 nrm;\n"
                              "out vec3 n;\nvoid main() { n = nrm; gl_Position = vec4(pos.xy * 0.5, 0.0, 1.0); }\n");
  const fs::path frag = write("l.frag",
                              "#version 330 core\nin vec3 n;\nlayout(location = 0) out vec4 other;\n"
                              "layout(location = 1) out vec4 colour;\n"
                              "void main() { other = vec4(1, 0, 0, 1); colour = vec4(abs(n.z), 0.25, 0.75, 1); }\n");
  scene::UserShaderSpec s = spec_of(vert, frag, "pos");
  s.normal_attribute = "nrm";
  s.output = "colour";
  const UserProgram p(s);
  EXPECT_TRUE(p.check_bindings(s, gooch_params).empty());
  const Image8 img = draw_on_unit_quad(p, s, UserFrame{});
  EXPECT_EQ(img.at(4, 4, 0), 255);  // |n.z| = 1 from location 2
  EXPECT_EQ(img.at(4, 4, 1), 64);
  EXPECT_EQ(img.at(4, 4, 2), 191);
  EXPECT_EQ(img.at(0, 0, 1), 0);  // outside the quad: the clear
}

// Every element of a basic-type array is bound by its name, and constants,
// ivec2 and bool reach the program as the suite wrote them.
TEST_F(GlUserProgram, ArrayElementsIntegerVectorsBooleansAndMatricesAreSet) {
  const fs::path vert = write("k.vert", "#version 330 core\nin vec3 p;\nvoid main() { gl_Position = vec4(p.xy, 0.0, 1.0); }\n");
  const fs::path frag = write("k.frag",
                              "#version 330 core\nuniform float w[3];\nuniform ivec2 vp;\nuniform bool flag;\n"
                              "uniform mat3 m;\nout vec4 c;\n"
                              "void main() { c = vec4(w[0] + w[1] + w[2], float(vp.x) / 100.0, flag ? 1.0 : 0.0, m[1][0]); }\n");
  scene::UserShaderSpec s = spec_of(vert, frag, "p");
  const auto number = [](double x) {
    scene::UniformValue v;
    v.numbers = {x};
    return v;
  };
  scene::UniformValue vp, flag, m;
  vp.kind = scene::UniformValue::Kind::builtin;
  vp.builtin = scene::BuiltinQuantity::viewport_size;
  flag.kind = scene::UniformValue::Kind::boolean;
  flag.boolean = true;
  m.kind = scene::UniformValue::Kind::matrix;
  m.numbers = {1, 0, 0, 0.5, 1, 0, 0, 0, 1};  // columns: m[1][0] = 0.5
  s.uniforms = {{"w[0]", number(0.1), "suite.toml:2:1"}, {"w[1]", number(0.2), "suite.toml:3:1"},
                {"vp", vp, "suite.toml:5:1"}, {"flag", flag, "suite.toml:6:1"}, {"m", m, "suite.toml:7:1"}};
  const UserProgram p(s);
  // w[2] is not bound yet: an error naming the element.
  const std::string e = error_of([&] { (void)p.check_bindings(s, gooch_params); });
  EXPECT_NE(e.find("uniform 'w[2]' (float) is active but not bound"), std::string::npos) << e;
  EXPECT_NE(e.find("float w[0] (array of 3)"), std::string::npos) << e;
  s.uniforms.push_back({"w[2]", number(0.3), "suite.toml:4:1"});
  EXPECT_TRUE(p.check_bindings(s, gooch_params).empty());
  UserFrame frame;
  frame.width = 8;  // the target's size: the viewport_size builtin
  frame.height = 8;
  const Image8 img = draw_on_unit_quad(p, s, frame);
  EXPECT_EQ(img.at(4, 4, 0), 153);  // 0.6
  EXPECT_EQ(img.at(4, 4, 1), 20);   // 8 / 100
  EXPECT_EQ(img.at(4, 4, 2), 255);  // true
  EXPECT_EQ(img.at(4, 4, 3), 128);  // 0.5
}

TEST(UserProgramBuiltins, LightPositionLiesFarAlongTheDirection) {
  UserFrame f;
  f.scene_center = {1, 2, 3};
  f.scene_radius = 2.0;
  f.light_direction = glm::normalize(glm::dvec3(1, 1, 0));
  const std::vector<double> p = builtin_value(scene::BuiltinQuantity::light_position_world, f);
  ASSERT_EQ(p.size(), 4u);
  const glm::dvec3 d = glm::dvec3(p[0], p[1], p[2]) - f.scene_center;
  EXPECT_NEAR(glm::length(d), scene::kLightDistance * 2.0, 1e-6);
  EXPECT_NEAR(glm::dot(glm::normalize(d), f.light_direction), 1.0, 1e-12);
  EXPECT_EQ(p[3], 1.0);
  // Seen from a point one radius off the centre, the direction is within r/D.
  const glm::dvec3 x = f.scene_center + glm::dvec3(0, 0, 2.0);
  const double angle = std::acos(glm::dot(glm::normalize(glm::dvec3(p[0], p[1], p[2]) - x), f.light_direction));
  EXPECT_LE(angle, 1.0 / scene::kLightDistance * 1.0001);
}

}  // namespace
}  // namespace gooch::render
