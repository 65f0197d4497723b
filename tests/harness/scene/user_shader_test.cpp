// A user's shader files composed with their includes (harness/scene/user_shader.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "harness/core/error.h"
#include "harness/scene/user_shader.h"

namespace gooch::scene {
namespace {

namespace fs = std::filesystem;

class UserShader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gooch-user-shader-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    options_.display_root = dir_;
    options_.confine_to = dir_;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  UserShaderSource compose(const std::string& name) { return compose_user_shader(dir_ / name, options_); }
  std::string error_of(const std::string& name) {
    try {
      compose(name);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input);
      return e.what();
    }
    ADD_FAILURE() << name << " composed without an error";
    return "";
  }

  fs::path dir_;
  IncludeOptions options_;
};

TEST_F(UserShader, EveryIncludeFormResolves) {
  write("inc/angled.glsl", "float angled() { return 1.0; }\n");
  write("inc/pragma_bare.glsl", "float bare() { return 2.0; }\n");
  write("inc/pragma_angled.glsl", "float pragma_angled() { return 3.0; }\n");
  write("beside.glsl", "float beside() { return 4.0; }\n");
  write("sub/pragma_quoted.glsl", "float pragma_quoted() { return 5.0; }\n");
  write("s.frag",
        "#version 330 core\n"
        "#include <angled.glsl>\n"
        "  #  include \"beside.glsl\"  // a comment\n"
        "#pragma include pragma_bare.glsl\n"
        "#pragma include <pragma_angled.glsl>\n"
        "#pragma include \"sub/pragma_quoted.glsl\"\n"
        "void main() {}\n");
  options_.include_dirs = {dir_ / "inc"};
  const UserShaderSource s = compose("s.frag");
  for (const char* f : {"angled()", "bare()", "pragma_angled()", "beside()", "pragma_quoted()"}) {
    EXPECT_NE(s.text.find(f), std::string::npos) << f << "\n" << s.text;
  }
  EXPECT_EQ(s.text.find("include"), std::string::npos) << s.text;
  EXPECT_EQ(s.version, 330);
  ASSERT_EQ(s.files.size(), 6u);
  EXPECT_EQ(s.files[0], "s.frag");
  EXPECT_EQ(s.files[1], "inc/angled.glsl");
  EXPECT_EQ(s.files[5], "sub/pragma_quoted.glsl");
  // The stage file's #version stays first; the next line is numbered 2 of file 1.
  EXPECT_EQ(s.text.rfind("#version 330 core\n#line 10002 1\n", 0), 0u) << s.text.substr(0, 60);
  // After an include, numbering resumes on the stage file's next line.
  EXPECT_NE(s.text.find("#line 10003 1\n"), std::string::npos) << s.text;
  EXPECT_NE(s.text.find("#line 20001 2\n"), std::string::npos) << s.text;
}

TEST_F(UserShader, AngledIncludesSearchTheIncludeFoldersOnly) {
  write("beside.glsl", "float f() { return 1.0; }\n");
  write("s.frag", "#version 330 core\n\n#include <beside.glsl>\n");
  options_.include_dirs = {dir_ / "inc"};
  fs::create_directories(dir_ / "inc");
  const std::string e = error_of("s.frag");
  EXPECT_NE(e.find("s.frag:3: include <beside.glsl> not found (looked in: inc;"), std::string::npos) << e;
}

TEST_F(UserShader, MissingIncludeNamesTheFileAndLineThatAskedForIt) {
  write("a.glsl", "// a\n// b\n#include \"nope.glsl\"\n");
  write("s.frag", "#version 330 core\n#include \"a.glsl\"\n");
  const std::string e = error_of("s.frag");
  EXPECT_NE(e.find("a.glsl:3: include \"nope.glsl\" not found (looked in: .)"), std::string::npos) << e;
}

TEST_F(UserShader, PragmaOnceAndGuardsIncludeOnceOthersEveryTime) {
  write("once.glsl", "#pragma once\nfloat once_f() { return 1.0; }\n");
  write("guarded.glsl", "// lead\n#ifndef GUARDED\n#define GUARDED 1\nfloat guarded_f() { return 1.0; }\n#endif\n");
  write("plain.glsl", "// plain_marker\n");
  write("s.frag",
        "#version 330 core\n#include \"once.glsl\"\n#include \"once.glsl\"\n#include \"guarded.glsl\"\n"
        "#include \"guarded.glsl\"\n#include \"plain.glsl\"\n#include \"plain.glsl\"\n");
  const UserShaderSource s = compose("s.frag");
  const auto count = [&](const std::string& what) {
    int n = 0;
    for (auto at = s.text.find(what); at != std::string::npos; at = s.text.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("once_f"), 1) << s.text;
  EXPECT_EQ(count("guarded_f"), 1) << s.text;
  EXPECT_EQ(count("plain_marker"), 2) << s.text;
  EXPECT_EQ(count("#pragma once"), 0) << s.text;
}

TEST_F(UserShader, GuardedFilesMayIncludeEachOther) {
  write("a.glsl", "#pragma once\n#include \"b.glsl\"\nfloat a() { return 1.0; }\n");
  write("b.glsl", "#pragma once\n#include \"a.glsl\"\nfloat b() { return 1.0; }\n");
  write("s.frag", "#version 330 core\n#include \"a.glsl\"\n");
  EXPECT_NO_THROW(compose("s.frag"));
}

TEST_F(UserShader, AnUnguardedCycleIsAnErrorNamingTheChain) {
  write("a.glsl", "#include \"b.glsl\"\n");
  write("b.glsl", "\n#include \"a.glsl\"\n");
  write("s.frag", "#version 330 core\n#include \"a.glsl\"\n");
  const std::string e = error_of("s.frag");
  EXPECT_NE(e.find("b.glsl:2: include cycle: s.frag -> a.glsl -> b.glsl -> a.glsl"), std::string::npos) << e;
}

TEST_F(UserShader, IncludeDepthIsLimited) {
  // A chain of distinct files deeper than the limit.
  for (int i = 0; i <= kMaxIncludeDepth + 1; ++i) {
    write("d" + std::to_string(i) + ".glsl", "#include \"d" + std::to_string(i + 1) + ".glsl\"\n");
  }
  write("d" + std::to_string(kMaxIncludeDepth + 2) + ".glsl", "\n");
  write("s.frag", "#version 330 core\n#include \"d0.glsl\"\n");
  const std::string e = error_of("s.frag");
  EXPECT_NE(e.find("includes nested deeper than " + std::to_string(kMaxIncludeDepth)), std::string::npos) << e;
}

TEST_F(UserShader, RepeatedUnguardedIncludesCannotExhaustMemory) {
  // Each level includes the next twice: 2^20 copies without the size cap.
  for (int i = 0; i < 20; ++i) {
    const std::string next = "e" + std::to_string(i + 1) + ".glsl";
    write("e" + std::to_string(i) + ".glsl", "#include \"" + next + "\"\n#include \"" + next + "\"\n");
  }
  write("e20.glsl", "float x_" + std::string(200, 'a') + ";\n");
  write("s.frag", "#version 330 core\n#include \"e0.glsl\"\n");
  const std::string e = error_of("s.frag");
  EXPECT_NE(e.find("exceeds 4.0 MiB"), std::string::npos) << e;
}

TEST_F(UserShader, IncludesInsideBlockCommentsAreLeftAlone) {
  write("s.frag", "#version 330 core\n/* old:\n#include \"gone.glsl\"\n*/\nvoid main() {}\n");
  const UserShaderSource s = compose("s.frag");
  EXPECT_NE(s.text.find("#include \"gone.glsl\""), std::string::npos);
}

TEST_F(UserShader, VersionsOutsideDesktop150AndLaterAreErrorsAtTheirLine) {
  write("none.frag", "// no version\nvoid main() {}\n");
  write("old.frag", "// lead\n\n#version 120\nvoid main() {}\n");
  write("es.frag", "#version 300 es\nvoid main() {}\n");
  write("compat.frag", "#version 330 compatibility\nvoid main() {}\n");
  write("inc.glsl", "#version 330 core\n");
  write("in_include.frag", "#version 330 core\n#include \"inc.glsl\"\n");
  EXPECT_NE(error_of("none.frag").find("none.frag:2: no #version"), std::string::npos) << error_of("none.frag");
  EXPECT_NE(error_of("old.frag").find("old.frag:3: #version 120: gooch runs #version 150"), std::string::npos)
      << error_of("old.frag");
  EXPECT_NE(error_of("es.frag").find("es.frag:1: #version 300 es: OpenGL ES shaders are not run"), std::string::npos)
      << error_of("es.frag");
  EXPECT_NE(error_of("compat.frag").find("compat.frag:1: #version 330 compatibility"), std::string::npos);
  EXPECT_NE(error_of("in_include.frag").find("inc.glsl:1: #version in an included file"), std::string::npos)
      << error_of("in_include.frag");
  write("v150.frag", "#version 150\nvoid main() {}\n");
  const UserShaderSource s = compose("v150.frag");
  EXPECT_EQ(s.version, 150);
  // GLSL 1.50's #line numbers the next line one more than it says.
  EXPECT_EQ(s.text.rfind("#version 150\n#line 10001 1\n", 0), 0u) << s.text;
}

TEST_F(UserShader, FilesOutsideTheSuiteFolderAreRefused) {
  const fs::path outside = dir_.parent_path() / (dir_.filename().string() + "-outside.glsl");
  std::ofstream(outside) << "float f;\n";
  write("s.frag", "#version 330 core\n#include \"../" + outside.filename().string() + "\"\n");
  const std::string e = error_of("s.frag");
  fs::remove(outside);
  EXPECT_NE(e.find("s.frag:2: "), std::string::npos) << e;
  EXPECT_NE(e.find("resolves outside the suite folder"), std::string::npos) << e;
}

TEST_F(UserShader, AMissingStageFileIsAnInputError) {
  const std::string e = error_of("missing.frag");
  EXPECT_NE(e.find("missing.frag"), std::string::npos) << e;
  EXPECT_NE(e.find("No such file"), std::string::npos) << e;
}

TEST(UserShaderLog, DriverLogsNameTheUsersFilesAndLines) {
  const std::vector<std::string> files{"npr.frag", "include/light.glsl"};
  // Mesa: source string and line, or 0 past parsing (the block names the file).
  EXPECT_EQ(name_user_lines("2:20012(3): error: `x' undeclared", files), "include/light.glsl:12(3): error: `x' undeclared");
  EXPECT_EQ(name_user_lines("0:10007(5): error: y", files), "npr.frag:7(5): error: y");
  // NVIDIA: "N(L) : error".
  EXPECT_EQ(name_user_lines("2(20012) : error C1008: undefined variable", files),
            "include/light.glsl(12) : error C1008: undefined variable");
  // AMD and others.
  EXPECT_EQ(name_user_lines("ERROR: 1:10003: 'z' : undeclared", files), "ERROR: npr.frag:3: 'z' : undeclared");
  // Lines naming no file of the program stay as they are.
  EXPECT_EQ(name_user_lines("warning: something\n0:5(1): error", files), "warning: something\n0:5(1): error");
}

TEST_F(UserShader, DefinesFollowTheVersionLineInNameOrderAndTheUsersLinesKeepTheirNumbers) {
  write("inc/once.glsl", "#pragma once\nfloat f() { return 1.0; }\n");
  write("s.frag", "// engine header\n#version 330 core\n#include <once.glsl>\nvoid main() {}\n");
  write("v150.frag", "#version 150\nvoid main() {}\n");
  options_.include_dirs = {dir_ / "inc"};
  const ShaderDefines defines{{"ZED", "1"}, {"ALPHA", ""}, {"MID", "vec3(0.5, 0.25, 1.0)"}};
  const UserShaderSource s = compose_user_shader(dir_ / "s.frag", options_, defines);
  // Written in name order right after #version, before the #line that makes
  // the stage file's third line line 3 of source string 1 again.
  const std::string expected_head = "// engine header\n#version 330 core\n#define ALPHA\n#define MID vec3(0.5, 0.25, 1.0)\n"
                                    "#define ZED 1\n#line 10003 1\n";
  EXPECT_EQ(s.text.substr(0, expected_head.size()), expected_head) << s.text;
  EXPECT_EQ(s.version_line, 2);
  // Once per stage: not again around the included file.
  std::size_t count = 0;
  for (std::size_t at = s.text.find("#define"); at != std::string::npos; at = s.text.find("#define", at + 1)) ++count;
  EXPECT_EQ(count, 3u) << s.text;
  // GLSL 1.50 numbers the line after #line one more: the #line says one less.
  const UserShaderSource old = compose_user_shader(dir_ / "v150.frag", options_, {{"A", "2"}});
  EXPECT_EQ(old.text, "#version 150\n#define A 2\n#line 10001 1\nvoid main() {}\n");
  // Without defines the text is what it was.
  EXPECT_EQ(compose_user_shader(dir_ / "v150.frag", options_).text, "#version 150\n#line 10001 1\nvoid main() {}\n");
}

TEST(UserShaderDefines, NamesMustBeIdentifiersGlslDoesNotReserve) {
  for (const char* good : {"A", "_x", "COOL_TO_WARM", "light_count2", "GLX", "gl_x"}) {
    EXPECT_EQ(define_name_problem(good), "") << good;
  }
  const std::vector<std::pair<std::string, std::string>> bad{
      {"", "needs a name"},
      {"2D", "not a macro name"},
      {"A-B", "not a macro name"},
      {"A B", "not a macro name"},
      {"A=1", "not a macro name"},
      {"GL_core_profile", "GL_ are reserved"},
      {"GL_", "GL_ are reserved"},
      {"__LINE__", "\"__\" are reserved"},
      {"MY__NAME", "\"__\" are reserved"},
      {"defined", "preprocessor's operator"},
  };
  for (const auto& [name, why] : bad) {
    EXPECT_NE(define_name_problem(name).find(why), std::string::npos) << name << ": " << define_name_problem(name);
  }
}

TEST(UserShaderDefines, ValuesAreTheRestOfOneLine) {
  for (const char* good : {"", "1", "vec3(0.5)", "a\tb", "x /* note */ + 1", "y // trailing comment /*", "\"s\""}) {
    EXPECT_EQ(define_value_problem(good), "") << good;
  }
  const std::vector<std::pair<std::string, std::string>> bad{
      {"1\n#define B 2", "newline (byte 2)"},
      {"1\r", "carriage return (byte 2)"},
      {std::string("a\0b", 3), "control characters (U+0000 at byte 2)"},
      {"a\x1b[31m", "control characters (U+001B"},
      {"1 \\", "end in '\\'"},
      {"x /* open", "open a /* comment"},
  };
  for (const auto& [value, why] : bad) {
    EXPECT_NE(define_value_problem(value).find(why), std::string::npos) << value << ": " << define_value_problem(value);
  }
}

TEST_F(UserShader, ComposingRefusesADefineTheChecksRefuse) {
  write("s.frag", "#version 330 core\nvoid main() {}\n");
  for (const ShaderDefines& d : {ShaderDefines{{"GL_X", "1"}}, ShaderDefines{{"A", "1\n2"}}}) {
    try {
      compose_user_shader(dir_ / "s.frag", options_, d);
      ADD_FAILURE() << d.begin()->first << " composed";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::input);
      EXPECT_EQ(std::string(e.what()).rfind("define " + d.begin()->first + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(UserShaderBuiltins, EveryQuantityHasOneName) {
  std::vector<std::string> names;
  for (const BuiltinInfo& b : builtin_quantities()) {
    EXPECT_EQ(find_builtin(b.name), &b);
    names.emplace_back(b.name);
  }
  EXPECT_EQ(names.size(), 15u);
  EXPECT_EQ(find_builtin("lighting.kd"), nullptr);
}

}  // namespace
}  // namespace gooch::scene
