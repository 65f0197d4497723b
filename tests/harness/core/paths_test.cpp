// harness/core/paths.h: names from suites become file names injectively and
// never leave their folder; where commands may write.
#include "harness/core/paths.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <set>

#include "harness/core/error.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

TEST(FileStem, KeepsOrdinaryNamesAndEscapesEverythingElse) {
  EXPECT_EQ(file_stem("sphere-gooch"), "sphere-gooch");
  EXPECT_EQ(file_stem("part_tone.v2"), "part_tone.v2");
  EXPECT_EQ(file_stem("a b"), "a~20b");
  EXPECT_EQ(file_stem("a_b"), "a_b");
  EXPECT_EQ(file_stem("caf\xC3\xA9"), "caf~C3~A9");  // café
  EXPECT_EQ(file_stem("caf\xC3\xA8"), "caf~C3~A8");  // cafè
  EXPECT_EQ(file_stem("../x"), "~2E.~2Fx");
  EXPECT_EQ(file_stem("."), "~2E");
  EXPECT_EQ(file_stem(".."), "~2E.");
  EXPECT_EQ(file_stem(".hidden"), "~2Ehidden");
  EXPECT_EQ(file_stem("a/b\\c"), "a~2Fb~5Cc");
  EXPECT_EQ(file_stem("~"), "~7E");
  EXPECT_EQ(file_stem("~20"), "~7E20");  // the escape character is escaped too
  EXPECT_EQ(file_stem(std::string("a\0b", 3)), "a~00b");
}

// Distinct names never share a file: checked over the names the issue
// found sharing one, and over random byte strings, by inverting each stem.
TEST(FileStem, IsInjectiveAndReversible) {
  std::vector<std::string> names = {"caf\xC3\xA9", "caf\xC3\xA8", "a b", "a_b", "a~20b", "a%20b", "../x", "..~2Fx",
                                    ".", "..", "~2E", "~2E.", "x", "X", "", "-", std::string(1, '\0'),
                                    std::string(300, 'n')};
  std::mt19937 rng(11);
  for (int i = 0; i < 5000; ++i) {
    std::string s(std::size_t(rng() % 12), '\0');
    for (char& c : s) c = char(rng() % 4 == 0 ? rng() % 256 : "._-~a/ "[rng() % 7]);
    names.push_back(s);
  }
  std::set<std::string> unique_names(names.begin(), names.end());
  std::set<std::string> stems;
  for (const std::string& n : unique_names) {
    const std::string stem = file_stem(n);
    EXPECT_TRUE(stems.insert(stem).second) << "two names share the stem " << stem;
    EXPECT_EQ(name_of_file_stem(stem), n) << stem;
    EXPECT_EQ(stem.find('/'), std::string::npos) << stem;
    EXPECT_EQ(stem.find('\0'), std::string::npos) << stem;
    if (!n.empty()) {
      EXPECT_NE(stem.front(), '.') << stem;
    }
  }
  // Strings file_stem never makes are not stems.
  for (const char* not_a_stem : {".x", "a b", "~41", "~2e", "~2", "a/b", "~7"}) {
    EXPECT_EQ(name_of_file_stem(not_a_stem), "") << not_a_stem;
  }
}

TEST(NameProblem, ControlCharactersAndLengthAreNamedWithTheirPlace) {
  EXPECT_EQ(name_problem("sphere-gooch"), "");
  EXPECT_EQ(name_problem("caf\xC3\xA9 au lait"), "");
  EXPECT_EQ(name_problem(""), "expected a non-empty name");
  EXPECT_EQ(name_problem(std::string("ab\0c", 4)), "a name must not contain control characters (U+0000 at byte 3)");
  EXPECT_EQ(name_problem("a\tb"), "a name must not contain control characters (U+0009 at byte 2)");
  EXPECT_EQ(name_problem("\x7F"), "a name must not contain control characters (U+007F at byte 1)");
  EXPECT_EQ(name_problem("x\xC2\x85"), "a name must not contain control characters (U+0085 at byte 2)");
  EXPECT_EQ(name_problem(std::string(kMaxFileStemBytes, 'n')), "");
  EXPECT_NE(name_problem(std::string(kMaxFileStemBytes + 1, 'n')).find("too long"), std::string::npos);
  // 67 two-byte letters: 134 bytes of name, 402 of stem.
  std::string accents;
  for (int i = 0; i < 67; ++i) accents += "\xC3\xA9";
  EXPECT_NE(name_problem(accents).find("a 402-byte stem, at most 200"), std::string::npos) << name_problem(accents);
  EXPECT_EQ(path_problem("meshes/part.obj"), "");
  EXPECT_NE(path_problem(std::string("part.obj\0.png", 13)).find("U+0000"), std::string::npos);
}

TEST(OutputFile, StaysInItsFolder) {
  EXPECT_EQ(output_file("out", "../../etc/passwd", ".png"), fs::path("out/~2E.~2F..~2Fetc~2Fpasswd.png"));
  EXPECT_EQ(output_file("out/images", "a", ".reference.png"), fs::path("out/images/a.reference.png"));
  for (const char* evil : {"..", ".", "/", "../", "/etc/x", "a/../../b"}) {
    const fs::path p = output_file("/work/out", evil, ".png");
    EXPECT_EQ(p.parent_path(), fs::path("/work/out")) << evil;
  }
}

class PathsOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch-paths-" + std::to_string(getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "suite" / "meshes");
    fs::create_directories(dir / "elsewhere");
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(PathsOnDisk, InsideMeansInsideOnceLinksAreFollowed) {
  const fs::path suite = dir / "suite";
  fs::create_symlink(dir / "elsewhere", suite / "out-link");
  fs::create_symlink(suite / "meshes", dir / "elsewhere" / "back-in");
  EXPECT_TRUE(resolves_inside(suite / "a.png", suite));
  EXPECT_TRUE(resolves_inside(suite / "meshes" / "new" / "x.obj", suite));  // need not exist
  EXPECT_TRUE(resolves_inside(suite, suite));
  EXPECT_TRUE(resolves_inside(dir / "elsewhere" / "back-in" / "x.obj", suite));
  EXPECT_FALSE(resolves_inside(suite / ".." / "x.png", suite));
  EXPECT_FALSE(resolves_inside(suite / "out-link" / "x.png", suite));
  EXPECT_FALSE(resolves_inside(dir / "suite-sibling", suite));
  EXPECT_FALSE(resolves_inside("/etc/passwd", suite));
}

TEST_F(PathsOnDisk, AnUnresolvablePathIsAnInputErrorNamingIt) {
  fs::create_symlink(dir / "loop-b", dir / "suite" / "loop-a");
  fs::create_symlink(dir / "suite" / "loop-a", dir / "loop-b");
  try {
    (void)resolves_inside(dir / "suite" / "loop-a" / "x.png", dir / "suite");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find((dir / "suite" / "loop-a" / "x.png").string() + ": cannot resolve the path: "),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("Too many levels of symbolic links"), std::string::npos) << e.what();
  }
}

TEST_F(PathsOnDisk, OutputFoldersInsideTheSuiteAreRefused) {
  const fs::path suite = dir / "suite";
  fs::create_symlink(suite / "meshes", dir / "link-into-suite");
  for (const fs::path& out : {suite, suite / "out", suite / "meshes" / "..", dir / "link-into-suite" / "x"}) {
    try {
      refuse_output_inside_suite(out, suite, "render");
      ADD_FAILURE() << out << " was allowed";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::usage);
      EXPECT_EQ(std::string(e.what()), "--out " + out.string() + " lies inside the suite folder " + suite.string() +
                                           "; render never writes there (only bless writes references and "
                                           "provenance)");
    }
  }
  EXPECT_NO_THROW(refuse_output_inside_suite(dir / "out", suite, "render"));
  EXPECT_NO_THROW(refuse_output_inside_suite(dir, suite, "render"));  // the suite inside --out is fine
  EXPECT_NO_THROW(refuse_output_inside_suite(dir / "suite2", suite, "render"));
}

TEST_F(PathsOnDisk, BlessMayWriteOnlyInsideTheSuite) {
  const fs::path suite = dir / "suite";
  EXPECT_NO_THROW(require_inside(suite / "a.png", suite, "bless"));
  try {
    require_inside(dir / "elsewhere" / "a.png", suite, "bless");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::output);
    EXPECT_EQ(std::string(e.what()), (dir / "elsewhere" / "a.png").string() +
                                         ": bless writes only inside the suite folder " + suite.string() +
                                         ", and this path resolves outside it");
  }
}

}  // namespace
}  // namespace gooch
