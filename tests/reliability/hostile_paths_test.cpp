// Names and paths from a suite never make gooch write outside its folders:
// each class of what issue 11 found, through the gooch command. Every test
// checks what must NOT exist (or must be unchanged) afterwards, not only the
// exit code.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;
using testing::run_gooch;
using testing::slurp;
using testing::snapshot;

// A suite folder `work/suite` written by each test, run from `work`.
class HostilePathsBase {
 protected:
  void make_work() {
    work = fs::temp_directory_path() / ("gooch-hostile-paths-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work);
    fs::create_directories(work / "suite");
  }
  void write_suite(const std::string& cases) {
    std::ofstream(work / "suite" / "suite.toml")
        << "name = \"hostile\"\n[defaults]\nresolution = 8\nsamples = 1\n"
        << "model = { procedural = \"sphere\", tessellation = 2 }\nlighting = { model = \"lambert\" }\n"
        << cases;
  }
  static std::string a_case(const std::string& name_toml, const std::string& extra = "") {
    return "[[case]]\nname = " + name_toml + "\n" + extra;
  }
  testing::GoochRun gooch(const std::vector<std::string>& args) {
    testing::GoochOptions o;
    o.cwd = work;
    return run_gooch(args, o);
  }
  fs::path suite() const { return work / "suite"; }
  fs::path work;
};

class HostilePaths : public ::testing::Test, public HostilePathsBase {
 protected:
  void SetUp() override { make_work(); }
  void TearDown() override { fs::remove_all(work); }
};

class GlHostilePaths : public testing::GlTest, public HostilePathsBase {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    make_work();
  }
  void TearDown() override {
    fs::remove_all(work);
    testing::GlTest::TearDown();
  }
};

// Before: a case named "../x" made bless write x.png and x.provenance.json
// beside the suite folder, and render/truth outside --out.
TEST_F(GlHostilePaths, ANameWithDotDotStaysInsideEveryFolder) {
  write_suite(a_case("\"../x\"") + a_case("\"..\"") + a_case("\".\""));
  testing::GoochRun r = gooch({"bless", suite().string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(work / "x.png"));
  EXPECT_FALSE(fs::exists(work / "x.provenance.json"));
  EXPECT_TRUE(fs::exists(suite() / "~2E.~2Fx.png"));
  EXPECT_TRUE(fs::exists(suite() / "~2E.~2Fx.provenance.json"));
  EXPECT_TRUE(fs::exists(suite() / "~2E..png"));
  EXPECT_TRUE(fs::exists(suite() / "~2E.png"));

  r = gooch({"render", suite().string(), "--out", (work / "out" / "render").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(work / "out" / "x.png"));
  EXPECT_TRUE(fs::exists(work / "out" / "render" / "~2E.~2Fx.png"));

  r = gooch({"truth", suite().string(), "--spp", "1", "--out", (work / "out" / "truth").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(work / "out" / "x.exr"));
  EXPECT_TRUE(fs::exists(work / "out" / "truth" / "~2E.~2Fx.exr"));
  // The truth cache (out/truth-cache) holds the case's entry under its stem too.
  for (const auto& e : fs::directory_iterator(work / "out")) {
    EXPECT_NE(e.path().filename().string().rfind("x-", 0), 0u) << e.path();
  }
  bool cached = false;
  for (const auto& e : fs::directory_iterator(work / "out" / "truth-cache")) {
    cached = cached || e.path().filename().string().rfind("~2E.~2Fx-", 0) == 0;
  }
  EXPECT_TRUE(cached);
}

// Before: café/cafè and "a b"/"a_b" shared one output image each.
TEST_F(GlHostilePaths, DistinctNamesNeverShareAFile) {
  write_suite(a_case("\"caf\xC3\xA9\"") + a_case("\"caf\xC3\xA8\"") + a_case("\"a b\"") + a_case("\"a_b\"") +
              a_case("\"a~20b\""));
  const fs::path out = work / "render";
  const testing::GoochRun r = gooch({"render", suite().string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto files = snapshot(out);
  EXPECT_EQ(files.size(), 10u);  // each case's image and the provenance beside it
  for (const char* f : {"caf~C3~A9", "caf~C3~A8", "a~20b", "a_b", "a~7E20b"}) {
    EXPECT_TRUE(files.count(std::string(f) + ".png")) << f;
    EXPECT_TRUE(files.count(std::string(f) + ".provenance.json")) << f;
  }
}

// Before: a NUL cut the path short, and bless overwrote the mesh with provenance JSON.
TEST_F(HostilePaths, ANulOrControlCharacterInANameIsAParseError) {
  std::ofstream(suite() / "mesh.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (const std::string& name : {std::string("\"mesh.obj\\u0000\""), std::string("\"a\\u001bb\""),
                                  std::string("\"a\\tb\""), std::string("\"a\\u0085\"")}) {
    write_suite(a_case(name));
    const std::string toml = slurp(suite() / "suite.toml");
    const testing::GoochRun r = gooch({"bless", suite().string()});
    EXPECT_EQ(r.code, 6) << name << r.err;
    EXPECT_NE(r.err.find((suite() / "suite.toml").string() + ":8:8: case 1: name: a name must not contain "
                                                                "control characters (U+"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(slurp(suite() / "mesh.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(snapshot(suite()).size(), 2u) << "bless wrote something";
  }
}

TEST_F(HostilePaths, FigureNamesFollowTheSameRules) {
  write_suite(a_case("\"a\"") + "[[figure]]\nname = \"bad\\u0000\"\nrows = [[\"a\"]]\n");
  testing::GoochRun r = gooch({"figures", "--suite", suite().string(), "--out", (work / "figs").string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("suite.toml:10:8: figure: name: a name must not contain control characters (U+0000 at byte 4)"),
            std::string::npos)
      << r.err;
  write_suite(a_case("\"a\"") + "[[figure]]\nname = \"f\"\nrows = [[\"a\"]]\n[[figure]]\nname = \"F\"\nrows = [[\"a\"]]\n");
  r = gooch({"figures", "--suite", suite().string(), "--out", (work / "figs").string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("suite.toml:13:8: figure: name: 'F' differs from figure 'f' only in letter case"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(work / "figs"));
}

TEST_F(GlHostilePaths, AFigureNameWithDotDotStaysInsideOut) {
  write_suite(a_case("\"../a\"") + "[[figure]]\nname = \"../../sheet\"\nrows = [[\"../a\"]]\n");
  const fs::path out = work / "deep" / "figs";
  const testing::GoochRun r = gooch({"figures", "--suite", suite().string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(work / "sheet.png"));
  EXPECT_FALSE(fs::exists(work / "deep" / "a.png"));
  EXPECT_TRUE(fs::exists(out / "~2E.~2F..~2Fsheet.png"));
  EXPECT_TRUE(fs::exists(out / "cases" / "~2E.~2Fa.png"));
}

TEST_F(HostilePaths, NamesTooLongOrDifferingOnlyInCaseAreParseErrors) {
  write_suite(a_case("\"" + std::string(201, 'n') + "\""));
  testing::GoochRun r = gooch({"render", suite().string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("suite.toml:8:8: case 1: name: too long: its file names would start with a 201-byte stem, "
                       "at most 200"),
            std::string::npos)
      << r.err;
  write_suite(a_case("\"Sphere\"") + a_case("\"sphere\""));
  r = gooch({"render", suite().string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("suite.toml:10:8: case 'sphere': name: differs from case 'Sphere' only in letter case"),
            std::string::npos)
      << r.err;
  write_suite(a_case("\"a\"") + a_case("\"b\"", "reference = \"a.png\"\n"));
  r = gooch({"render", suite().string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("case 'b': reference: " + (suite() / "a.png").string() + " is case 'a''s reference too"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(work / "out"));
}

// Before: reference = "../../x.png" let bless --all overwrite a file outside the suite.
TEST_F(GlHostilePaths, AReferenceOutsideTheSuiteIsRefusedAndNeverWritten) {
  fs::create_directories(work / "victim");
  std::ofstream(work / "victim" / "x.png") << "not to be overwritten";
  write_suite(a_case("\"a\"", "reference = \"../victim/x.png\"\n"));
  testing::GoochRun r = gooch({"bless", suite().string(), "--all"});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find((suite() / "suite.toml").string() + ":9:13: case 'a': reference: " +
                       (work / "victim" / "x.png").string() + " resolves outside the suite folder " +
                       suite().string()),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--read-outside-suite"), std::string::npos) << r.err;

  // Allowed for reading: check compares with it (here: not an image)...
  r = gooch({"check", suite().string(), "--read-outside-suite", "--out", (work / "check").string()});
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.out.find((work / "victim" / "x.png").string() + ": cannot read image"), std::string::npos) << r.out;
  // ...but bless never writes outside the suite folder, even when allowed to read there.
  r = gooch({"bless", suite().string(), "--all", "--read-outside-suite"});
  EXPECT_EQ(r.code, 7) << r.err;
  EXPECT_NE(r.err.find((work / "victim" / "x.png").string() + ": bless (case 'a') writes only inside the suite folder"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(work / "victim" / "x.png"), "not to be overwritten");
  EXPECT_FALSE(fs::exists(work / "victim" / "x.provenance.json"));
}

TEST_F(HostilePaths, ASymbolicLinkOutOfTheSuiteIsOutside) {
  fs::create_directories(work / "victim");
  std::ofstream(work / "victim" / "a.png") << "not to be overwritten";
  fs::create_symlink(work / "victim" / "a.png", suite() / "a.png");  // the default reference of case 'a'
  fs::create_symlink(work / "victim", suite() / "meshes");
  write_suite(a_case("\"a\""));
  testing::GoochRun r = gooch({"bless", suite().string(), "--all"});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("suite.toml:8:8: case 'a': name: " + (suite() / "a.png").string() +
                       " resolves outside the suite folder"),
            std::string::npos)
      << r.err;
  write_suite(a_case("\"b\"", "model = { file = \"meshes/part.obj\" }\n"));
  std::ofstream(work / "victim" / "part.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  r = gooch({"render", suite().string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("case 'b': model: file: " + (suite() / "meshes" / "part.obj").string() +
                       " resolves outside the suite folder"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(work / "victim" / "a.png"), "not to be overwritten");
}

TEST_F(GlHostilePaths, AMeshOutsideTheSuiteIsReadOnlyWhenAllowed) {
  fs::create_directories(work / "shared");
  std::ofstream(work / "shared" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  write_suite(a_case("\"tri\"", "model = { file = \"../shared/tri.obj\" }\n"));
  const fs::path out = work / "render";
  testing::GoochRun r = gooch({"render", suite().string(), "--out", out.string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("resolves outside the suite folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "tri.png"));
  r = gooch({"render", suite().string(), "--out", out.string(), "--read-outside-suite"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "tri.png"));
}

// corpus/suite_paths/: names and paths the path policy refuses when the
// suite is read, each file stating its exit code and message. Each is run
// as the suite.toml of a scratch folder by bless (the command that writes
// into the suite's folder) and render: nothing may be written anywhere.
TEST_F(HostilePaths, EveryCorpusSuiteIsRefusedWhenReadAndNothingIsWritten) {
  const std::vector<fs::path> files = testing::corpus_files("suite_paths");
  ASSERT_GE(files.size(), 14u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const testing::CorpusExpectation want = testing::corpus_expectation(file);
    ASSERT_NE(want.exit_code, -1) << "no '# expect-exit:' line";
    ASSERT_FALSE(want.messages.empty()) << "no '# expect-message:' line";
    fs::remove_all(work);
    fs::create_directories(work / "nested" / "suite");
    fs::copy_file(file, work / "nested" / "suite" / "suite.toml");
    const auto before = snapshot(work);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"bless", (work / "nested" / "suite").string(), "--all"},
          std::vector<std::string>{"render", (work / "nested" / "suite").string(), "--out",
                                   (work / "render").string()}}) {
      const testing::GoochRun r = gooch(args);
      EXPECT_EQ(r.code, want.exit_code) << args[0] << ": " << r.err;
      for (const std::string& m : want.messages) {
        EXPECT_NE(r.err.find(m), std::string::npos) << args[0] << " should say\n  " << m << "\nbut said\n  " << r.err;
      }
    }
    EXPECT_TRUE(snapshot(work) == before) << "a refused suite wrote a file";
    EXPECT_FALSE(fs::exists(work / "render"));
    EXPECT_FALSE(fs::exists(work / "out"));
    EXPECT_FALSE(fs::exists(work / "x.png"));
  }
}

// Before: `render SUITE --out SUITE` overwrote the suite's references.
TEST_F(HostilePaths, NoCommandButBlessWritesIntoTheSuiteFolder) {
  write_suite(a_case("\"a\"") + "[[figure]]\nname = \"f\"\nrows = [[\"a\"]]\n");
  std::ofstream(suite() / "a.png") << "the reference";
  const auto before = snapshot(suite());
  const std::string s = suite().string();
  const std::vector<std::vector<std::string>> commands = {
      {"render", s, "--out", s},
      {"render", s, "--out", s + "/sub"},
      {"check", s, "--out", s + "/."},
      {"truth", s, "--out", s},
      {"figures", "--suite", s, "--out", s},
      {"bench", s, "--quick", "--out", s + "/bench"},
  };
  for (const auto& args : commands) {
    const testing::GoochRun r = gooch(args);
    EXPECT_EQ(r.code, 5) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(" lies inside the suite folder " + s + "; " + args[0] + " never writes there"),
              std::string::npos)
        << r.err;
  }
  // The default output folder, run from inside the suite folder.
  testing::GoochOptions inside;
  inside.cwd = suite();
  const testing::GoochRun r = run_gooch({"render", "."}, inside);
  EXPECT_EQ(r.code, 5) << r.err;
  EXPECT_NE(r.err.find("the default output folder out/render/hostile lies inside the suite folder"), std::string::npos)
      << r.err;
  EXPECT_TRUE(snapshot(suite()) == before) << "something was written into the suite folder";
}

}  // namespace
}  // namespace gooch
