// Suite files: the `shader` table of a case (the user's own GLSL), what is
// checked when the suite is read, with the suite's file:line:column.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "harness/core/error.h"
#include "harness/core/fields.h"
#include "harness/suite/suite_file.h"

namespace gooch::suite {
namespace {

namespace fs = std::filesystem;

class SuiteShader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gooch-suite-shader-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "inc");
    write("s.vert", "#version 330 core\nin vec3 p;\nin vec3 n;\nvoid main() { gl_Position = vec4(p, 1.0); }\n");
    write("s.frag", "#version 330 core\n#include <tone.glsl>\nout vec4 c;\nvoid main() { c = vec4(tone(), 1.0); }\n");
    write("inc/tone.glsl", "uniform vec3 u_kd;\nvec3 tone() { return u_kd; }\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  Suite parse(const std::string& shader_table) {
    const std::string text = "[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"gooch\" }\n" +
                             shader_table;
    return parse_suite(text, dir_ / "suite.toml");
  }
  std::string error_of(const std::string& shader_table) {
    try {
      parse(shader_table);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input);
      return e.what();
    }
    ADD_FAILURE() << "parsed: " << shader_table;
    return "";
  }
  fs::path dir_;
  const std::string table_ =
      "[case.shader]\nvertex = \"s.vert\"\nfragment = \"s.frag\"\ninclude = [\"inc\"]\n"
      "attributes = { position = \"p\", normal = \"n\" }\noutput = \"c\"\n";
};

TEST_F(SuiteShader, ReadsTheFilesIncludesAttributesAndEveryKindOfBinding) {
  const Suite s = parse(table_ +
                        "[case.shader.uniforms]\nu_kd = \"lighting.kd\"\nu_mvp = \"model_view_projection\"\n"
                        "u_f = 0.5\nu_i = 2\nu_b = true\nu_v = [1.0, 2.0, 3.0]\n"
                        "u_m = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n\"lights[0].position\" = \"light_position_eye\"\n");
  ASSERT_TRUE(s.cases[0].shader.has_value());
  const scene::UserShaderSpec& sh = *s.cases[0].shader;
  EXPECT_EQ(sh.position_attribute, "p");
  EXPECT_EQ(sh.output, "c");
  ASSERT_EQ(sh.fragment_source.files.size(), 2u);
  EXPECT_EQ(sh.fragment_source.files[1], "inc/tone.glsl");
  EXPECT_NE(sh.fragment_source.text.find("vec3 tone()"), std::string::npos);
  ASSERT_EQ(sh.uniforms.size(), 8u);
  const auto kind = [&](const std::string& name) {
    for (const auto& b : sh.uniforms) {
      if (b.uniform == name) return b.value.kind;
    }
    ADD_FAILURE() << name;
    return scene::UniformValue::Kind::number;
  };
  using K = scene::UniformValue::Kind;
  EXPECT_EQ(kind("u_kd"), K::lighting_field);
  EXPECT_EQ(kind("u_mvp"), K::builtin);
  EXPECT_EQ(kind("u_f"), K::number);
  EXPECT_EQ(kind("u_i"), K::integer);
  EXPECT_EQ(kind("u_b"), K::boolean);
  EXPECT_EQ(kind("u_v"), K::vector);
  EXPECT_EQ(kind("u_m"), K::matrix);
  EXPECT_EQ(kind("lights[0].position"), K::builtin);
  // The binding keeps the suite's position for the checks GL makes later.
  for (const auto& b : sh.uniforms) {
    if (b.uniform == "u_kd") {
      EXPECT_NE(b.where.find("suite.toml:12:8: case 'c'"), std::string::npos) << b.where;
    }
  }
  // The report's parameters show the files and bindings.
  const auto d = s.cases[0].describe();
  EXPECT_EQ(d.at("shader.fragment"), "s.frag, inc/tone.glsl");
  EXPECT_EQ(d.at("shader.uniforms.u_kd"), "lighting.kd");
}

TEST_F(SuiteShader, AMissingStageFileIsNamedAtItsKey) {
  const std::string e = error_of("[case.shader]\nvertex = \"s.vert\"\nfragment = \"nope.frag\"\n");
  EXPECT_NE(e.find("suite.toml:7:12: case 'c': shader: fragment: no such shader file: "), std::string::npos) << e;
}

TEST_F(SuiteShader, AMissingIncludeNamesTheSuiteAndTheUsersFileAndLine) {
  const std::string e = error_of("[case.shader]\nvertex = \"s.vert\"\nfragment = \"s.frag\"\n");
  EXPECT_NE(e.find("suite.toml:5:1: case 'c': shader: s.frag:2: include <tone.glsl> not found"), std::string::npos)
      << e;
}

TEST_F(SuiteShader, BindingsOfUnknownNamesOrFieldsAreErrorsAtTheirPosition) {
  std::string e = error_of(table_ + "[case.shader.uniforms]\nu_kd = \"light_dir\"\n");
  EXPECT_NE(e.find("suite.toml:12:8: case 'c': shader: uniforms: 'u_kd': \"light_dir\" is neither a built-in"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("light_direction_world"), std::string::npos) << e;
  e = error_of(table_ + "[case.shader.uniforms]\nu_kd = \"lighting.ka\"\n");
  EXPECT_NE(e.find("suite.toml:12:8: case 'c': shader.uniforms: 'u_kd': lighting.ka is not a field of model 'gooch'"),
            std::string::npos)
      << e;
  e = error_of(table_ + "[case.shader.uniforms]\nu_v = [1.0]\n");
  EXPECT_NE(e.find("'u_v': a vector has 2, 3 or 4 numbers"), std::string::npos) << e;
}

TEST_F(SuiteShader, TextureCoordinatesAreRefusedBecauseNoModelHasThem) {
  const std::string e =
      error_of("[case.shader]\nvertex = \"s.vert\"\nfragment = \"s.frag\"\ninclude = [\"inc\"]\n"
               "attributes = { position = \"p\", texcoord = \"uv\" }\n");
  EXPECT_NE(e.find("attributes: texcoord: the models have no texture coordinates"), std::string::npos) << e;
}

TEST_F(SuiteShader, AShaderOutsideTheSuiteFolderIsRefused) {
  const std::string e = error_of("[case.shader]\nvertex = \"../x.vert\"\nfragment = \"s.frag\"\n");
  EXPECT_NE(e.find("resolves outside the suite folder"), std::string::npos) << e;
}

TEST_F(SuiteShader, DefinesMergeOverTheDefaultsByNameAndReachBothStages) {
  const std::string text =
      "[defaults.shader]\nvertex = \"s.vert\"\nfragment = \"s.frag\"\ninclude = [\"inc\"]\n"
      "defines = { LIGHT_COUNT = \"2\", TONE = \"cool\" }\n"
      "[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"gooch\" }\n"
      "[case.shader]\ndefines = { TONE = \"warm\", BARE = \"\" }\n"
      "[[case]]\nname = \"d\"\nmodel = \"sphere\"\nlighting = { model = \"gooch\" }\n";
  const Suite s = parse_suite(text, dir_ / "suite.toml");
  ASSERT_EQ(s.cases.size(), 2u);
  const scene::ShaderDefines merged{{"BARE", ""}, {"LIGHT_COUNT", "2"}, {"TONE", "warm"}};
  EXPECT_EQ(s.cases[0].shader->defines, merged);
  EXPECT_EQ(s.cases[1].shader->defines, (scene::ShaderDefines{{"LIGHT_COUNT", "2"}, {"TONE", "cool"}}));
  for (const scene::UserShaderSource* src : {&s.cases[0].shader->vertex_source, &s.cases[0].shader->fragment_source}) {
    EXPECT_NE(src->text.find("#version 330 core\n#define BARE\n#define LIGHT_COUNT 2\n#define TONE warm\n#line "),
              std::string::npos)
        << src->text;
  }
  // The report's parameters show them as the suite wrote them.
  const auto d = s.cases[0].describe();
  EXPECT_EQ(d.at("shader.defines.TONE"), "\"warm\"");
  EXPECT_EQ(d.at("shader.defines.BARE"), "\"\"");
  EXPECT_EQ(s.cases[1].describe().count("shader.defines.BARE"), 0u);
}

// What feed_fields() gives the case hash, as bytes.
struct ByteSink {
  std::string bytes_fed;
  void bytes(const void* data, std::size_t size) { bytes_fed.append(static_cast<const char*>(data), size); }
};

TEST_F(SuiteShader, DefinesArePartOfWhatTheCaseHashReads) {
  const auto fed = [&](const std::string& defines) {
    ByteSink sink;
    feed_fields(sink, parse(table_ + defines).cases[0]);
    return sink.bytes_fed;
  };
  const std::string a = fed("defines = { N = \"1\" }\n");
  EXPECT_EQ(a, fed("defines = { N = \"1\" }\n"));
  EXPECT_NE(a, fed("defines = { N = \"2\" }\n"));
  EXPECT_NE(a, fed("defines = { M = \"1\" }\n"));
  EXPECT_NE(a, fed(""));
}

TEST_F(SuiteShader, ABadDefineNameIsAnErrorAtItsKey) {
  // Line 11 of the suite; `defines = { ` is 12 columns wide.
  std::string e = error_of(table_ + "defines = { GL_X = \"1\" }\n");
  EXPECT_NE(e.find("suite.toml:11:13: case 'c': shader: defines: 'GL_X': names starting with GL_ are reserved"),
            std::string::npos)
      << e;
  e = error_of(table_ + "defines = { OK = \"1\", \"2D\" = \"\" }\n");
  EXPECT_NE(e.find("suite.toml:11:23: case 'c': shader: defines: '2D' is not a macro name"), std::string::npos) << e;
  e = error_of(table_ + "defines = { A__B = \"1\" }\n");
  EXPECT_NE(e.find("suite.toml:11:13: case 'c': shader: defines: 'A__B': names holding \"__\" are reserved"),
            std::string::npos)
      << e;
  // In the defaults too.
  const std::string text = "[defaults.shader]\ndefines = { __X = \"\" }\n[[case]]\nname = \"c\"\nmodel = \"sphere\"\n";
  try {
    parse_suite(text, dir_ / "suite.toml");
    ADD_FAILURE() << "parsed";
  } catch (const Error& err) {
    EXPECT_EQ(err.code(), ExitCode::input);
    EXPECT_NE(std::string(err.what()).find("suite.toml:2:13: defaults (for case 'c'): shader: defines: '__X'"), std::string::npos)
        << err.what();
  }
}

TEST_F(SuiteShader, ADefineValueWithANewlineOrOfAnotherTypeIsAnErrorAtTheValue) {
  std::string e = error_of(table_ + "defines = { A = \"1\\n#define B 2\" }\n");
  EXPECT_NE(e.find("suite.toml:11:17: case 'c': shader: defines: 'A': a value is the rest of one #define line: it "
                   "may not hold a newline (byte 2)"),
            std::string::npos)
      << e;
  e = error_of(table_ + "[case.shader.defines]\nA = \"\"\"\nx\ny\"\"\"\n");
  EXPECT_NE(e.find("suite.toml:12:5: case 'c': shader: defines: 'A': a value is the rest of one #define line"),
            std::string::npos)
      << e;
  e = error_of(table_ + "defines = { N = 3 }\n");
  EXPECT_NE(e.find("suite.toml:11:17: case 'c': shader: defines: 'N': expected a string"), std::string::npos) << e;
  e = error_of(table_ + "defines = [\"N\"]\n");
  EXPECT_NE(e.find("suite.toml:11:11: case 'c': shader: defines: expected a table"), std::string::npos) << e;
}

TEST_F(SuiteShader, CasesWithoutAShaderHashAsBefore) {
  // The shader field is visited only where a case has one.
  const Suite with = parse(table_);
  const Suite without = parse("");
  int a = 0, b = 0;
  with.cases[0].visit([&](const char*, const auto&) { ++a; });
  without.cases[0].visit([&](const char*, const auto&) { ++b; });
  EXPECT_EQ(a, b + 1);
}

}  // namespace
}  // namespace gooch::suite
