// References that travel, end to end through the gooch binary: the crash
// guard (a test-only crash inside a case's render, and zink's real one while
// the context is made), flaky cases under --retries, and the suite's policy
// for cases a renderer cannot run (softpipe: GL_MAX_SAMPLES 1).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "harness/core/error.h"
#include "tests/support/slurp.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out, err;
};

using testing::slurp;

// `env` goes before the command (VAR=value ...).
Result gooch(const std::string& args, const std::string& env = "") {
  const fs::path dir = fs::temp_directory_path();
  const std::string out = (dir / ("gooch-baselines-out-" + std::to_string(getpid()))).string();
  const std::string err = (dir / ("gooch-baselines-err-" + std::to_string(getpid()))).string();
  const std::string cmd = env + " " + std::string(GOOCH_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  fs::remove(out);
  fs::remove(err);
  return r;
}

class GlBaselinesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("gooch-baselines-" + std::to_string(getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "suite");
  }
  void TearDown() override { fs::remove_all(dir); }
  // Three small cases; `extra` goes into [defaults].
  void write_suite(const std::string& extra = "", int samples = 1) {
    std::ofstream(dir / "suite" / "suite.toml")
        << "name = \"mini\"\n[defaults]\nresolution = 32\nsamples = " << samples << "\n" << extra
        << "tolerance = { threshold = 0.0118, shift_radius = 1 }\n"
        << "[[case]]\nname = \"first\"\nmodel = { procedural = \"sphere\", tessellation = 2 }\n"
        << "lighting = { model = \"lambert\" }\n"
        << "[[case]]\nname = \"middle\"\nmodel = { procedural = \"sphere\", tessellation = 2 }\n"
        << "lighting = { model = \"gooch\" }\n"
        << "[[case]]\nname = \"last\"\nmodel = { procedural = \"cube\", tessellation = 1 }\n"
        << "lighting = { model = \"gooch\" }\n";
  }
  std::string suite() const { return (dir / "suite").string(); }
  std::string out(const std::string& name) const { return (dir / name).string(); }
  nlohmann::json results(const std::string& name) const { return nlohmann::json::parse(slurp(dir / name / "results.json")); }
  static const nlohmann::json* find_case(const nlohmann::json& r, const std::string& name) {
    for (const auto& c : r["cases"]) {
      if (c["name"] == name) return &c;
    }
    return nullptr;
  }
  fs::path dir;
};

TEST_F(GlBaselinesCli, ACrashInsideACaseIsThatCasesErrorAndTheOthersAreKeptWithIsolate) {
  write_suite();
  ASSERT_EQ(gooch("bless " + suite()).code, 0);
  const Result r = gooch("check " + suite() + " --isolate --test-crash-case middle --out " + out("iso"));
  EXPECT_EQ(r.code, int(ExitCode::case_error)) << r.out << r.err;
  EXPECT_NE(r.out.find("ERROR mini/middle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SIGSEGV (signal 11)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS  mini/first"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS  mini/last"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("isolated: 2 child processes"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("gooch: fatal: SIGSEGV (signal 11) in the GL driver while rendering case mini/middle"),
            std::string::npos)
      << r.err;
  const nlohmann::json j = results("iso");
  ASSERT_EQ(j["cases"].size(), 3u);
  EXPECT_EQ((*find_case(j, "first"))["status"], "pass");
  EXPECT_EQ((*find_case(j, "last"))["status"], "pass");
  EXPECT_EQ((*find_case(j, "middle"))["status"], "error");
  EXPECT_NE((*find_case(j, "middle"))["message"].get<std::string>().find("crashed with SIGSEGV"), std::string::npos);
  // The same run without a crash: one child, every case passes, and the
  // reports are those of a run in one process.
  const Result clean = gooch("check " + suite() + " --isolate --out " + out("clean"));
  EXPECT_EQ(clean.code, 0) << clean.out << clean.err;
  EXPECT_NE(clean.out.find("isolated: 1 child process"), std::string::npos) << clean.out;
  EXPECT_NE(clean.out.find("3 passed"), std::string::npos) << clean.out;
  EXPECT_EQ(results("clean")["cases"].size(), 3u);
}

TEST_F(GlBaselinesCli, WithoutIsolateACrashIsNamedAndExitsFour) {
  write_suite();
  ASSERT_EQ(gooch("bless " + suite()).code, 0);
  const Result r = gooch("check " + suite() + " --test-crash-case middle --out " + out("one"));
  EXPECT_EQ(r.code, int(ExitCode::case_error)) << r.out << r.err;
  EXPECT_NE(r.err.find("gooch: fatal: SIGSEGV (signal 11) in the GL driver while rendering case mini/middle"),
            std::string::npos)
      << r.err;
  // No report claims anything: the process ended there.
  EXPECT_FALSE(fs::exists(dir / "one" / "results.json"));
}

TEST_F(GlBaselinesCli, TheTestHooksAreHiddenFromHelp) {
  const Result r = gooch("check --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--isolate"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--retries"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("--test-crash-case"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("--test-flaky-case"), std::string::npos) << r.out;
}

// Mesa's zink without a Vulkan device crashes (SIGSEGV) inside
// eglInitialize; the process must not die with it.
TEST_F(GlBaselinesCli, ADriverThatCrashesMakingTheContextIsNoContextNamingIt) {
  Result r = gooch("info", "GALLIUM_DRIVER=zink");
  if (r.code == 0) {
    // A Vulkan device exists here, so zink made a context: then it must be
    // zink's, the variable honoured rather than ignored.
    EXPECT_NE(r.out.find("zink"), std::string::npos) << r.out;
    return;
  }
  EXPECT_EQ(r.code, int(ExitCode::no_context)) << r.out << r.err;
  EXPECT_NE(r.err.find("GALLIUM_DRIVER=zink"), std::string::npos) << r.err;
  write_suite();
  r = gooch("check " + suite() + " --isolate --out " + out("zink"), "GALLIUM_DRIVER=zink");
  EXPECT_EQ(r.code, int(ExitCode::no_context)) << r.out << r.err;
  EXPECT_NE(r.err.find("crashed with SIGSEGV (signal 11) while creating a context (GALLIUM_DRIVER=zink)"),
            std::string::npos)
      << r.err;
  r = gooch("check " + suite() + " --out " + out("zink1"), "GALLIUM_DRIVER=zink");
  EXPECT_EQ(r.code, int(ExitCode::no_context)) << r.out << r.err;
  EXPECT_NE(r.err.find("while creating a GL context"), std::string::npos) << r.err;
}

TEST_F(GlBaselinesCli, AFlakyCaseIsFlakyWithRetriesAndFailsWithout) {
  write_suite();
  ASSERT_EQ(gooch("bless " + suite()).code, 0);
  Result r = gooch("check " + suite() + " --test-flaky-case middle --out " + out("no-retries"));
  EXPECT_EQ(r.code, int(ExitCode::fail)) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL  mini/middle"), std::string::npos) << r.out;
  r = gooch("check " + suite() + " --test-flaky-case middle --retries 2 --out " + out("retries"));
  EXPECT_EQ(r.code, int(ExitCode::warn)) << r.out << r.err;  // flaky maps onto exit 1
  EXPECT_NE(r.out.find("FLAKY mini/middle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 flaky"), std::string::npos) << r.out;
  const nlohmann::json j = results("retries");
  EXPECT_EQ((*find_case(j, "middle"))["status"], "flaky");
  EXPECT_NE((*find_case(j, "middle"))["message"].get<std::string>().find("attempts fail, pass"), std::string::npos);
  EXPECT_EQ(j["summary"]["counts"]["flaky"], 1);
  EXPECT_NE(slurp(dir / "retries" / "junit.xml").find("<flakyFailure"), std::string::npos);
  EXPECT_NE(slurp(dir / "retries" / "index.html").find("FLAKY"), std::string::npos);
  // The failing attempt's images stay in the report.
  EXPECT_TRUE(fs::exists(dir / "retries" / "images" / "middle.diff.png"));
  // A real failure stays a failure however often it is retried.
  fs::copy_file(dir / "suite" / "first.png", dir / "suite" / "last.png", fs::copy_options::overwrite_existing);
  r = gooch("check " + suite() + " --case last --retries 2 --out " + out("real"));
  EXPECT_EQ(r.code, int(ExitCode::fail)) << r.out << r.err;
  EXPECT_NE(r.out.find("attempts fail, fail, fail"), std::string::npos) << r.out;
}

TEST_F(GlBaselinesCli, ACaseTheRendererCannotRunFollowsTheSuitesPolicy) {
  write_suite("requires = { gl = \"9.9\" }\n");
  Result r = gooch("check " + suite() + " --out " + out("error"));
  EXPECT_EQ(r.code, int(ExitCode::case_error)) << r.out << r.err;
  EXPECT_NE(r.out.find("cannot run as written on"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("needs GL 9.9"), std::string::npos) << r.out;
  write_suite("requires = { gl = \"9.9\" }\nunsupported = \"skip\"\n");
  r = gooch("check " + suite() + " --out " + out("skip"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("SKIP  mini/first"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 skipped"), std::string::npos) << r.out;
  const nlohmann::json j = results("skip");
  EXPECT_EQ((*find_case(j, "first"))["status"], "skip");
  EXPECT_NE((*find_case(j, "first"))["message"].get<std::string>().find("needs GL 9.9"), std::string::npos);
  EXPECT_NE(slurp(dir / "skip" / "junit.xml").find("<skipped message=\"skipped on"), std::string::npos);
  write_suite("requires = { extensions = [\"GL_GOOCH_no_such_extension\"] }\nunsupported = \"skip\"\n");
  r = gooch("check " + suite() + " --out " + out("ext"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("needs GL_GOOCH_no_such_extension"), std::string::npos) << r.out;
}

// softpipe (Mesa's other software rasteriser) has GL_MAX_SAMPLES 1.
TEST_F(GlBaselinesCli, ReducedSamplesAreSaidAndJudgedOnlyByAKeyedBaseline) {
  const std::string softpipe = "GALLIUM_DRIVER=softpipe";
  const Result info = gooch("info", softpipe);
  if (info.out.find("GL renderer     softpipe") == std::string::npos) {
    GTEST_SKIP() << "no Mesa softpipe here (gooch info under GALLIUM_DRIVER=softpipe: " << info.out << info.err << ")";
  }
  write_suite("", 4);
  ASSERT_EQ(gooch("bless " + suite()).code, 0);  // llvmpipe, 4 samples: the defaults
  const std::string first_before = slurp(dir / "suite" / "first.png");
  // As written: the case's error, today's behaviour.
  Result r = gooch("check " + suite() + " --out " + out("as-written"), softpipe);
  EXPECT_EQ(r.code, int(ExitCode::case_error)) << r.out << r.err;
  EXPECT_NE(r.out.find("samples 4 exceeds GL_MAX_SAMPLES 1"), std::string::npos) << r.out;
  // reduce_samples: rendered with 1 sample, said everywhere, and never judged by the default.
  write_suite("unsupported = \"reduce_samples\"\n", 4);
  r = gooch("check " + suite() + " --out " + out("reduced"), softpipe);
  EXPECT_EQ(r.code, int(ExitCode::missing_reference)) << r.out << r.err;
  EXPECT_NE(r.out.find("changed: samples 4 -> 1: GL_MAX_SAMPLES is 1 on softpipe"), std::string::npos) << r.out;
  nlohmann::json j = results("reduced");
  EXPECT_NE((*find_case(j, "first"))["adjustments"][0].get<std::string>().find("samples 4 -> 1"), std::string::npos);
  EXPECT_NE(slurp(dir / "reduced" / "index.html").find("changed: samples 4 -&gt; 1"), std::string::npos);
  EXPECT_NE(slurp(dir / "reduced" / "junit.xml").find("name=\"changed\""), std::string::npos);
  // A plain bless refuses to write a default from it; bless --for-renderer writes the keyed files only.
  r = gooch("bless " + suite(), softpipe);
  EXPECT_EQ(r.code, int(ExitCode::case_error)) << r.out << r.err;
  EXPECT_EQ(slurp(dir / "suite" / "first.png"), first_before);
  r = gooch("bless " + suite() + " --for-renderer softpipe", softpipe);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(dir / "suite" / "first@softpipe.png"));
  EXPECT_EQ(slurp(dir / "suite" / "first.png"), first_before);
  r = gooch("check " + suite() + " --out " + out("keyed"), softpipe);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("renderer key softpipe-mesa"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 of 3 cases judged by a keyed baseline"), std::string::npos) << r.out;
  j = results("keyed");
  EXPECT_EQ((*find_case(j, "first"))["baseline"]["file"], "first@softpipe.png");
  // llvmpipe still judges by the default, with its 4 samples.
  r = gooch("check " + suite() + " --out " + out("llvmpipe"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("0 of 3 cases judged by a keyed baseline"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace gooch
