// The manifest's hashes: SHA-256 itself, a case's spec hash (what it renders,
// not how it is judged, not where the suite lies) and the suite's hash.
#include "harness/accept/manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/slurp.h"

namespace gooch::accept {
namespace {

namespace fs = std::filesystem;

TEST(Sha256, MatchesTheStandardsExamples) {
  // FIPS 180-2, appendix B.1 and B.2.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

class SpecHash : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch-spec-hash-" + std::to_string(getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "a");
    std::ofstream(dir / "a" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  }
  void TearDown() override { fs::remove_all(dir); }
  suite::Suite load(const std::string& folder, const std::string& case_extra) {
    std::ofstream(dir / folder / "suite.toml")
        << "name = \"h\"\n[defaults]\nresolution = 32\nlighting = { model = \"gooch\" }\n[[case]]\nname = \"mesh\"\nmodel = { file = \"tri.obj\" }\n"
        << case_extra << "[[case]]\nname = \"sphere\"\nmodel = { procedural = \"sphere\" }\n";
    return suite::load_suite(dir / folder);
  }
  fs::path dir;
};

TEST_F(SpecHash, ChangesWithWhatIsRenderedOnly) {
  const suite::Suite plain = load("a", "");
  const std::string base = spec_hash(plain.cases[0], plain.dir);
  EXPECT_EQ(base.size(), 64u);
  EXPECT_NE(base, spec_hash(plain.cases[1], plain.dir));
  // How it is judged, its caption: the same image.
  EXPECT_EQ(spec_hash(load("a", "tolerance = { threshold = 0.5 }\ncaption = \"x\"\n").cases[0], plain.dir), base);
  // What it renders: another.
  EXPECT_NE(spec_hash(load("a", "background = [0.5, 0.5, 0.5, 1.0]\n").cases[0], plain.dir), base);
  // The mesh file's bytes, not only its name.
  std::ofstream(dir / "a" / "tri.obj") << "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_NE(spec_hash(load("a", "").cases[0], plain.dir), base);
}

TEST_F(SpecHash, IsTheSameForTheSuiteInAnotherFolder) {
  const suite::Suite here = load("a", "");
  fs::create_directories(dir / "elsewhere");
  fs::copy(dir / "a", dir / "elsewhere" / "a", fs::copy_options::recursive);
  const suite::Suite there = suite::load_suite(dir / "elsewhere" / "a");
  EXPECT_EQ(spec_hash(here.cases[0], here.dir), spec_hash(there.cases[0], there.dir));
  EXPECT_EQ(suite_hash(here), suite_hash(there));
}

TEST_F(SpecHash, TheSuiteHashChangesWithItsCasesNotWithTheirSpecs) {
  const suite::Suite plain = load("a", "");
  const std::string base = suite_hash(plain);
  EXPECT_EQ(suite_hash(load("a", "background = [0.5, 0.5, 0.5, 1.0]\n")), base);
  std::ofstream(dir / "a" / "suite.toml", std::ios::app) << "[[case]]\nname = \"more\"\nmodel = { procedural = \"cube\" }\n";
  EXPECT_NE(suite_hash(suite::load_suite(dir / "a")), base);
}

TEST_F(SpecHash, TheImagesRendererKeyComesFromTheProvenanceBesideIt) {
  EXPECT_EQ(image_renderer_key(dir / "a", "mesh"), "");
  std::ofstream(dir / "a" / "mesh.provenance.json") << R"({"renderer_key": "llvmpipe-256-avx2-mesa22.3.6"})";
  EXPECT_EQ(image_renderer_key(dir / "a", "mesh"), "llvmpipe-256-avx2-mesa22.3.6");
  std::ofstream(dir / "a" / "mesh.provenance.json") << R"({"renderer_key": "../x"})";
  EXPECT_THROW(image_renderer_key(dir / "a", "mesh"), Error);
  std::ofstream(dir / "a" / "mesh.provenance.json") << "{not json";
  EXPECT_THROW(image_renderer_key(dir / "a", "mesh"), Error);
}

}  // namespace
}  // namespace gooch::accept
