// The gooch command end to end: documented exit codes and messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "harness/core/error.h"
#include "harness/image_io/image_io.h"
#include "tests/support/gl_test.h"
#include "tests/support/slurp.h"

namespace gooch {
namespace {

struct Result {
  int code;
  std::string out, err;
};

Result run_gooch(const std::string& args) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path();
  const std::string out = (dir / ("gooch-cli-out-" + std::to_string(getpid()))).string();
  const std::string err = (dir / ("gooch-cli-err-" + std::to_string(getpid()))).string();
  const std::string cmd = std::string(GOOCH_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, testing::slurp(out), testing::slurp(err)};
  fs::remove(out);
  fs::remove(err);
  return r;
}

TEST(Cli, HelpListsSubcommandsAndExitCodes) {
  const Result r = run_gooch("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("info"), std::string::npos);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
  EXPECT_NE(r.out.find("no-context"), std::string::npos);
}

TEST(Cli, UnknownBackendIsUsage) {
  const Result r = run_gooch("info --backend vulkan");
  EXPECT_EQ(r.code, int(ExitCode::usage)) << r.err;
  EXPECT_NE(r.err.find("vulkan"), std::string::npos) << r.err;
}

TEST(GlCli, UnknownDeviceIsUsage) {
  const Result r = run_gooch("info --backend egl-device --device 42");
  EXPECT_EQ(r.code, int(ExitCode::usage)) << r.err;
  EXPECT_NE(r.err.find("device 42 does not exist"), std::string::npos) << r.err;
}

TEST(GlCli, ImpossibleSampleCountAndSizeAreUnsupported) {
  Result r = run_gooch("sample --samples 16 --out /tmp/gooch-never.png");
  EXPECT_EQ(r.code, int(ExitCode::unsupported)) << r.err;
  EXPECT_NE(r.err.find("sample count 16"), std::string::npos) << r.err;
  r = run_gooch("sample --size 9000 --out /tmp/gooch-never.png");
  EXPECT_EQ(r.code, int(ExitCode::unsupported)) << r.err;
  EXPECT_NE(r.err.find("9000x9000"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists("/tmp/gooch-never.png"));
}

TEST(GlCli, UnwritableOutputIsOutputError) {
  const Result r = run_gooch("sample --size 16 --out /proc/gooch/x.png");
  EXPECT_EQ(r.code, int(ExitCode::output)) << r.err;
  EXPECT_NE(r.err.find("/proc/gooch/x.png"), std::string::npos) << r.err;
}

TEST(GlCli, InfoJsonReportsTheDevice) {
  const Result r = run_gooch("info --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["gl"]["renderer"].get<std::string>().empty());
  EXPECT_GE(j["gl"]["max_samples"].get<int>(), 1);
  if (testing::running_in_ci()) {
    // CI runs on llvmpipe through the EGL device platform (issue 2's "done when").
    EXPECT_EQ(j["backend"], "egl-device");
    EXPECT_NE(j["gl"]["renderer"].get<std::string>().find("llvmpipe"), std::string::npos);
  }
}

TEST(GlCli, SampleWritesAnImage) {
  const std::string path = "/tmp/gooch-cli-sample-" + std::to_string(getpid()) + ".png";
  const Result r = run_gooch("sample --size 32 --samples 1 --out " + path);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(path), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(path));
  std::filesystem::remove(path);
}

// A --case that selects nothing is the same usage error (exit 5, README's
// exit codes) in every command that takes one, worded once
// (suite::require_cases), before anything is rendered or timed.
TEST(GlCli, ACaseMatchingNothingIsUsageNamingThePatternAndTheSuite) {
  const std::string paper = std::string(GOOCH_SOURCE_DIR) + "/references/paper";
  const std::string out = "/tmp/gooch-cli-no-case-" + std::to_string(getpid());
  const std::string message = "--case 'no-such-*,nor-this' matches no case of suite 'paper'";
  // bless takes no --out: it writes only into the suite, and here nothing at all.
  for (const std::string command : {"render", "check", "truth", "bench", "bench --scale", "bless"}) {
    const std::string where = command == "bless" ? "" : " --out " + out;
    const Result r = run_gooch(command + " " + paper + " --case 'no-such-*,nor-this'" + where);
    EXPECT_EQ(r.code, int(ExitCode::usage)) << command << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << command << ": " << r.err;
  }
  std::filesystem::remove_all(out);
}

// --shard auto reads the CI's variables; where they are missing, half set,
// out of range or disagree, it is the usage error (exit 5) naming them,
// before anything renders or is written; so is a --ci value it does not know.
TEST(Cli, ShardAutoWithoutUsableVariablesIsUsageNamingThem) {
  const std::string paper = std::string(GOOCH_SOURCE_DIR) + "/references/paper";
  const std::string out = "/tmp/gooch-cli-shard-auto-" + std::to_string(getpid());
  const std::string clean =
      "env -u GOOCH_SHARD -u CI_NODE_INDEX -u CI_NODE_TOTAL -u CIRCLE_NODE_INDEX -u CIRCLE_NODE_TOTAL "
      "-u BUILDKITE_PARALLEL_JOB -u BUILDKITE_PARALLEL_JOB_COUNT ";
  const std::string command = std::string(GOOCH_BINARY) + " check " + paper + " --shard auto --out " + out;
  const auto run_env = [&](const std::string& vars) {
    const std::string err = out + ".err";
    const int status = std::system((clean + vars + " " + command + " >/dev/null 2>" + err).c_str());
    Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, "", testing::slurp(err)};
    std::filesystem::remove(err);
    return r;
  };
  Result r = run_env("");
  EXPECT_EQ(r.code, int(ExitCode::usage)) << r.err;
  EXPECT_NE(r.err.find("none of GOOCH_SHARD"), std::string::npos) << r.err;
  r = run_env("CI_NODE_TOTAL=3");
  EXPECT_EQ(r.code, int(ExitCode::usage)) << r.err;
  EXPECT_NE(r.err.find("CI_NODE_INDEX is not set"), std::string::npos) << r.err;
  r = run_env("CIRCLE_NODE_INDEX=3 CIRCLE_NODE_TOTAL=3");
  EXPECT_EQ(r.code, int(ExitCode::usage)) << r.err;
  EXPECT_NE(r.err.find("CIRCLE_NODE_INDEX out of range: CircleCI counts from 0, so expected 0..2"), std::string::npos)
      << r.err;
  r = run_env("GOOCH_SHARD=1/2 BUILDKITE_PARALLEL_JOB=1 BUILDKITE_PARALLEL_JOB_COUNT=2");
  EXPECT_EQ(r.code, int(ExitCode::usage)) << r.err;
  EXPECT_NE(r.err.find("the environment disagrees"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const Result ci = run_gooch("check " + paper + " --ci travis --out " + out);
  EXPECT_EQ(ci.code, int(ExitCode::usage)) << ci.err;
  EXPECT_NE(ci.err.find("--ci"), std::string::npos) << ci.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// gooch shader-info: the interface of a user's program, as a suite binds it.
TEST(GlCli, ShaderInfoListsTheActiveInterfaceInTextAndJson) {
  const std::string dir = std::string(GOOCH_SOURCE_DIR_FALLBACK) + "/references/user-shaders/shaders/eye/";
  const std::string args = "shader-info " + dir + "gooch.vert " + dir + "gooch.frag -I " + dir + "include";
  const Result text = run_gooch(args);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("location 2   vec3 a_normal"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("float u_material.blue"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\"u_material.diffuse\" = \"?\"  # vec3"), std::string::npos) << text.out;
  const Result json = run_gooch(args + " --json");
  ASSERT_EQ(json.code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j["outputs"].size(), 2u);
  EXPECT_EQ(j["outputs"][0]["name"], "o_color");
  EXPECT_EQ(j["outputs"][1]["location"], 1);
  EXPECT_EQ(j["fragment"]["files"].size(), 3u);
  bool found = false;
  for (const auto& u : j["uniforms"]) found = found || (u["name"] == "u_lightDirection" && u["type"] == "vec3");
  EXPECT_TRUE(found) << j.dump(2);
}

TEST(GlCli, ShaderInfoOfABrokenShaderNamesTheFileAndLine) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gooch-cli-shader-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "x.vert") << "#version 330 core\nin vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n";
  std::ofstream(dir / "x.frag") << "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(1.0)\n}\n";
  const Result r = run_gooch("shader-info " + (dir / "x.vert").string() + " " + (dir / "x.frag").string());
  EXPECT_EQ(r.code, int(ExitCode::input)) << r.err;
  EXPECT_NE(r.err.find("x.frag:5("), std::string::npos) << r.err;  // the missing ';' shows at the brace
  const Result missing = run_gooch("shader-info " + (dir / "x.vert").string() + " " + (dir / "nope.frag").string());
  EXPECT_EQ(missing.code, int(ExitCode::input)) << missing.err;
  EXPECT_NE(missing.err.find("nope.frag"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}


// One file, two variants: -D picks the variant whose interface is listed.
TEST(GlCli, ShaderInfoListsTheInterfaceOfTheVariantItsDefinesPick) {
  const std::string dir = std::string(GOOCH_SOURCE_DIR_FALLBACK) + "/references/user-shaders/shaders/variants/";
  const std::string files = "shader-info " + dir + "material.vert " + dir + "material.frag";
  const auto uniforms = [&](const std::string& defines) {
    const Result r = run_gooch(files + " --json " + defines);
    EXPECT_EQ(r.code, 0) << r.err;
    std::map<std::string, int> sizes;
    if (r.code != 0) return sizes;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const auto& u : j["uniforms"]) {
      sizes[u["name"].get<std::string>()] = u["array_size"].get<int>();
    }
    return sizes;
  };
  const auto phong = uniforms("-D LIGHT_COUNT=1");
  EXPECT_EQ(phong.count("ambientStrength"), 1u);
  EXPECT_EQ(phong.count("coolBlue"), 0u);
  const auto gooch = uniforms("-DLIGHT_COUNT=3 -D COOL_TO_WARM");
  EXPECT_EQ(gooch.count("ambientStrength"), 0u);
  EXPECT_EQ(gooch.count("coolBlue"), 1u);
  EXPECT_EQ(gooch.count("warmMix"), 1u);
  EXPECT_EQ(gooch.at("lightDirections[0]"), 3);
  // The text names the defines and writes them into the table to fill in.
  const Result text = run_gooch(files + " -D LIGHT_COUNT=2 -D COOL_TO_WARM=");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("defines   #define COOL_TO_WARM\ndefines   #define LIGHT_COUNT 2\n"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("defines = { COOL_TO_WARM = \"\", LIGHT_COUNT = \"2\" }\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\"lightDirections[1]\" = \"?\"  # vec3"), std::string::npos) << text.out;
  // Without the define the file's own #error stops it, named at its line.
  const Result none = run_gooch(files);
  EXPECT_EQ(none.code, int(ExitCode::input)) << none.err;
  EXPECT_NE(none.err.find("material.vert:6("), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("the engine sets LIGHT_COUNT"), std::string::npos) << none.err;
  // A name the suite would refuse is a usage error.
  const Result bad = run_gooch(files + " -D GL_ARB_x");
  EXPECT_EQ(bad.code, int(ExitCode::usage)) << bad.err;
  EXPECT_NE(bad.err.find("-D GL_ARB_x: 'GL_ARB_x': names starting with GL_ are reserved"), std::string::npos)
      << bad.err;
}

// A copy of references/user-shaders to change: its suite, shaders and references.
class GlUserShaderCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    namespace fs = std::filesystem;
    dir_ = fs::temp_directory_path() / ("gooch-user-suite-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy(std::string(GOOCH_SOURCE_DIR_FALLBACK) + "/references/user-shaders", dir_ / "suite",
             fs::copy_options::recursive);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string read(const std::string& name) { return testing::slurp(dir_ / "suite" / name); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / "suite" / name) << text; }
  void replace(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = read(name);
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    write(name, text.replace(at, from.size(), to));
  }
  // The 1-based line of `what` in the suite file.
  int line_of(const std::string& what) {
    const std::string text = read("suite.toml");
    const auto at = text.find(what);
    return at == std::string::npos ? -1 : 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
  }
  Result check(const std::string& extra = "") {
    return run_gooch("check " + (dir_ / "suite").string() + " --out " + (dir_ / "out").string() + " " + extra);
  }
  bool rendered_anything() {
    return std::filesystem::exists(dir_ / "out" / "images") && !std::filesystem::is_empty(dir_ / "out" / "images");
  }
  std::filesystem::path dir_;
};

TEST_F(GlUserShaderCheck, AnUnboundUniformIsExitSixNamingItAndRendersNothing) {
  const int line = line_of("[case.shader]");  // the first case's shader table
  replace("suite.toml", "uLightCount = 1\n", "");
  const Result r = check();
  EXPECT_EQ(r.code, int(ExitCode::input)) << r.err;
  EXPECT_NE(r.err.find("suite.toml:" + std::to_string(line) + ":1: case 'world-point-lights': shader"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("uniform 'uLightCount' (int) is active but not bound"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("  vec3 lights[0].position\n"), std::string::npos) << r.err;
  EXPECT_FALSE(rendered_anything());
}

TEST_F(GlUserShaderCheck, AWrongTypeIsExitSixAtTheBindingsLine) {
  replace("suite.toml", "uCoolBlue = \"lighting.b\"", "uCoolBlue = \"lighting.kd\"");
  const int line = line_of("uCoolBlue = ");
  const Result r = check();
  EXPECT_EQ(r.code, int(ExitCode::input)) << r.err;
  EXPECT_NE(r.err.find("suite.toml:" + std::to_string(line) + ":13: case 'world-point-lights': shader.uniforms: "
                       "'uCoolBlue' is a float in the program, bound to a vec3 (lighting.kd)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(rendered_anything());
}

TEST_F(GlUserShaderCheck, ABindingOfNoActiveUniformIsAWarningOfTheCase) {
  replace("suite.toml", "uLightCount = 1\n", "uLightCount = 1\nuExposure = 2.0\n");
  const Result r = check("--case world-point-lights");
  EXPECT_EQ(r.code, 0) << r.err << r.out;
  std::ifstream f(dir_ / "out" / "results.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  const std::string warnings = j["cases"][0]["warnings"].dump();
  EXPECT_NE(warnings.find("'uExposure' names no active uniform"), std::string::npos) << warnings;
  // The report shows the user's files and bindings beside the lighting parameters the truth uses.
  const std::string html = testing::slurp(dir_ / "out" / "index.html");
  for (const char* row : {"shader.fragment", "shaders/world/npr.frag, shaders/world/lighting.glsl",
                          "shader.uniforms.lights[0].position", "light_position_world", "lighting.kd"}) {
    EXPECT_NE(html.find(row), std::string::npos) << row;
  }
}

TEST_F(GlUserShaderCheck, ASyntaxErrorInAnIncludedFileNamesItsLine) {
  replace("shaders/world/lighting.glsl", "    float t = 0.5 * (1.0 + dot(N, L));\n",
          "    float t = 0.5 * (1.0 + dot(N, L))\n");
  const std::string text = read("shaders/world/lighting.glsl");
  const int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(text.find("    vec3 base")), '\n'));
  const Result r = check();
  EXPECT_EQ(r.code, int(ExitCode::input)) << r.err;
  EXPECT_NE(r.err.find("shaders/world/lighting.glsl:" + std::to_string(line) + "("), std::string::npos) << r.err;
  EXPECT_FALSE(rendered_anything());
}

TEST_F(GlUserShaderCheck, AMissingIncludeIsExitSixAtTheDirective) {
  std::filesystem::rename(dir_ / "suite/shaders/eye/include/common/highlight.glsl",
                          dir_ / "suite/shaders/eye/include/common/highlights.glsl");
  const Result r = check();
  EXPECT_EQ(r.code, int(ExitCode::input)) << r.err;
  EXPECT_NE(r.err.find("shaders/eye/include/common/gooch.glsl:19: include \"highlight.glsl\" not found"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(rendered_anything());
}

TEST_F(GlUserShaderCheck, ChangingAnIncludedFileRendersTheCaseAgain) {
  Result r = check("--incremental");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  r = check("--incremental");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("SAME  user-shaders/world-point-lights"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SAME  user-shaders/eye-directional"), std::string::npos) << r.out;
  // A comment in the world shader's included lighting file: only that case renders again.
  write("shaders/world/lighting.glsl", read("shaders/world/lighting.glsl") + "// edited\n");
  r = check("--incremental");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_EQ(r.out.find("SAME  user-shaders/world-point-lights"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS  user-shaders/world-point-lights"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SAME  user-shaders/eye-directional"), std::string::npos) << r.out;
}


// The sample suite's two variants of one file (references/user-shaders,
// variant-phong and variant-cool-to-warm): each passes against the truth of
// the model it computes, and the two differ where the models do. The light
// is perpendicular to the gaze, so half of the sphere's disc (67% of the
// image) is turned from it: there Phong gives ka*kd, blue 0.1*0.30 = 0.03,
// and eq. 3 at least the blend at the terminator, blue (k_cool + k_warm)/2 =
// ((0.4 + 0.2*0.30) + 0.6*0.30)/2 = 0.32. More than a quarter of the image
// (a third less its rim) is bluer by over 0.25.
TEST_F(GlUserShaderCheck, TheTwoVariantsOfOneFileRenderDifferentlyAndEachMatchesItsTruth) {
  Result r = check("--against truth --case 'variant-*'");
  EXPECT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("PASS  user-shaders/variant-phong"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS  user-shaders/variant-cool-to-warm"), std::string::npos) << r.out;
  // The report's parameters table says which variant each case ran.
  const std::string html = testing::slurp(dir_ / "out" / "index.html");
  for (const char* row : {"shader.defines.COOL_TO_WARM", "shader.defines.LIGHT_COUNT", "&quot;1&quot;"}) {
    EXPECT_NE(html.find(row), std::string::npos) << row;
  }
  r = run_gooch("render " + (dir_ / "suite").string() + " --case 'variant-*' --out " + (dir_ / "render").string());
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const ImageF phong = read_image((dir_ / "render" / "variant-phong.png").string());
  const ImageF cool_warm = read_image((dir_ / "render" / "variant-cool-to-warm.png").string());
  ASSERT_EQ(phong.width, cool_warm.width);
  ASSERT_EQ(phong.height, cool_warm.height);
  std::size_t bluer = 0;
  for (int y = 0; y < phong.height; ++y) {
    for (int x = 0; x < phong.width; ++x) bluer += cool_warm.at(x, y, 2) - phong.at(x, y, 2) > 0.25f;
  }
  EXPECT_GT(double(bluer), 0.25 * double(phong.width) * double(phong.height));
}

TEST_F(GlUserShaderCheck, ABadDefineNameOrANewlineInAValueIsExitSixAtItsPosition) {
  const std::string defines = "defines = { LIGHT_COUNT = \"1\", COOL_TO_WARM = \"\" }";
  const int line = line_of(defines);
  replace("suite.toml", defines, "defines = { LIGHT_COUNT = \"1\", __COOL_TO_WARM = \"\" }");
  Result r = check();
  EXPECT_EQ(r.code, int(ExitCode::input)) << r.err;
  EXPECT_NE(r.err.find("suite.toml:" + std::to_string(line) + ":32: case 'variant-cool-to-warm': shader: defines: "
                       "'__COOL_TO_WARM': names holding \"__\" are reserved"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(rendered_anything());
  replace("suite.toml", "__COOL_TO_WARM = \"\"", "COOL_TO_WARM = \"1\\n#undef LIGHT_COUNT\"");
  r = check();
  EXPECT_EQ(r.code, int(ExitCode::input)) << r.err;
  EXPECT_NE(r.err.find("suite.toml:" + std::to_string(line) + ":47: case 'variant-cool-to-warm': shader: defines: "
                       "'COOL_TO_WARM': a value is the rest of one #define line: it may not hold a newline"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(rendered_anything());
}

TEST_F(GlUserShaderCheck, ChangingADefineRendersOnlyThatCaseAgain) {
  Result r = check("--incremental");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  r = check("--incremental");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  for (const char* c : {"variant-phong", "variant-cool-to-warm", "eye-directional"}) {
    EXPECT_NE(r.out.find(std::string("SAME  user-shaders/") + c), std::string::npos) << c << "\n" << r.out;
  }
  // COOL_TO_WARM gets a value: the same variant (#ifdef), other text, so the case renders again and passes.
  replace("suite.toml", "COOL_TO_WARM = \"\"", "COOL_TO_WARM = \"1\"");
  r = check("--incremental");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("PASS  user-shaders/variant-cool-to-warm"), std::string::npos) << r.out;
  for (const char* c : {"variant-phong", "world-point-lights", "eye-directional", "gouraud-per-vertex",
                        "additive-highlight", "part-eye-edges"}) {
    EXPECT_NE(r.out.find(std::string("SAME  user-shaders/") + c), std::string::npos) << c << "\n" << r.out;
  }
}

// The deliberately wrong variants of the engine-style shaders
// (tests/regression/user-shaders-wrong) each fail against the truth, and the
// message names the region holding most of the error; the report shows the
// FLIP heatmap and the truth's region map beside the difference.
TEST(GlCli, WrongShaderVariantsFailAgainstTheTruthNamingTheirRegion) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("gooch-wrong-shaders-" + std::to_string(getpid()));
  const Result r = run_gooch("check " + std::string(GOOCH_SOURCE_DIR_FALLBACK) +
                             "/tests/regression/user-shaders-wrong --against truth --out " + out.string());
  EXPECT_EQ(r.code, int(ExitCode::fail)) << r.err << r.out;
  std::ifstream f(out / "results.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  std::map<std::string, std::string> lead = {
      {"cool-warm-swapped", "fails on the dark side"},  // swapped: both sides, the dark one a little more
      {"alpha-kd-left-out", "fails on the dark side (l.n <= 0)"},
      {"highlight-overflows", "fails on the highlight"},
      {"light-as-position", "fails on the lit side"},
  };
  ASSERT_EQ(j["cases"].size(), lead.size());
  for (const auto& c : j["cases"]) {
    const std::string name = c["name"];
    const std::string message = c["message"];
    EXPECT_EQ(c["status"], "fail") << name;
    EXPECT_NE(message.find(lead.at(name)), std::string::npos) << name << ": " << message;
    EXPECT_TRUE(c["images"].contains("flip")) << name;
    EXPECT_TRUE(c["images"].contains("regions")) << name;
  }
  // The overflowing highlight departs nowhere else.
  for (const auto& c : j["cases"]) {
    if (c["name"] == "highlight-overflows") {
      EXPECT_NE(std::string(c["message"]).find("highlight (ks (r.v)^p >= 1/255): 99% of failing pixels, 100% of their error"),
                std::string::npos)
          << c["message"];
    }
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace gooch
