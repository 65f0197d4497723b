// Mesh sanity end to end (models/mesh_sanity.h): the corpus meshes of
// corpus/meshes/ through `gooch render` and `gooch check`. The warnings must
// reach the console, results.json, junit.xml and index.html of exactly the
// cases they belong to; fix_winding must render an inward-wound cube as its
// outward twin renders, and without it the cube must render differently
// (cool and warm swapped). Broken files must be refused naming the cause.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "harness/image_io/image_io.h"
#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"
#include "tests/support/slurp.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

const char* kSuite = R"(# Corpus meshes of tests/reliability/corpus/meshes (see mesh_warnings_test.cpp).
[defaults]
resolution = 48
samples = 1
lighting = { model = "gooch" }
camera = { view_direction = [-1, -0.7, -0.5] }

[[case]]
name = "cube-outward"
model = { file = "cube_outward.obj" }

[[case]]
name = "cube-inward"
model = { file = "cube_inward.obj" }

[[case]]
name = "cube-inward-fixed"
model = { file = "cube_inward.obj", fix_winding = true }

[[case]]
name = "cube-flipped-face"
model = { file = "cube_one_face_flipped.obj", fix_winding = true }

[[case]]
name = "cube-fin"
model = { file = "cube_with_fin.obj" }

[[case]]
name = "torus-doubled"
model = { file = "torus_doubled.stl" }
edges = true
)";

class GlMeshWarnings : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    work = fs::temp_directory_path() / ("gooch-mesh-warnings-" + std::to_string(getpid()));
    fs::remove_all(work);
    fs::create_directories(work / "suite");
    for (const auto& e : fs::directory_iterator(fs::path(GOOCH_SOURCE_DIR) / "tests/reliability/corpus/meshes")) {
      fs::copy_file(e.path(), work / "suite" / e.path().filename());
    }
    std::ofstream(work / "suite" / "suite.toml") << kSuite;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(work, ec);
    testing::GlTest::TearDown();
  }
  fs::path work;
};

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const char* kInward = "faces are wound inward (a closed mesh, signed volume -1 of its bounding box)";
const char* kReversed = "faces were wound inward (a closed mesh, signed volume -1 of its bounding box): reversed";
const char* kDoubled = "576 of 1152 triangles have a copy with the opposite winding";
const char* kFin = "1 edge has more than two faces (non-manifold)";
const char* kFlipped = "3 edges join two faces wound opposite ways";
const char* kNotFixed = "fix_winding: left as it is, since its faces do not agree on a winding";

TEST_F(GlMeshWarnings, FixWindingRendersTheInwardCubeAsItsOutwardTwin) {
  const fs::path out = work / "render";
  const testing::GoochRun r = testing::run_gooch({"render", (work / "suite").string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const ImageF outward = read_image((out / "cube-outward.png").string());
  const ImageF inward = read_image((out / "cube-inward.png").string());
  const ImageF fixed = read_image((out / "cube-inward-fixed.png").string());
  EXPECT_EQ(fixed.pixels, outward.pixels);
  // Unfixed, the generated normals point inside: the lit (warm) faces render
  // cool. Count the pixels that differ by more than a tenth.
  int swapped = 0;
  for (std::size_t i = 0; i < outward.pixels.size(); ++i) {
    swapped += std::abs(outward.pixels[i] - inward.pixels[i]) > 0.1f ? 1 : 0;
  }
  EXPECT_GT(swapped, 500) << "the inward cube should render with cool and warm swapped";
  // The console says why, under the case it belongs to.
  EXPECT_NE(r.out.find("cube-inward  "), std::string::npos) << r.out;
  EXPECT_EQ(count(r.out, kInward), 1u) << r.out;
  EXPECT_EQ(count(r.out, kReversed), 1u) << r.out;
}

TEST_F(GlMeshWarnings, WarningsReachEveryReportOfTheirCaseOnly) {
  const fs::path out = work / "check";
  const testing::GoochRun r = testing::run_gooch({"check", (work / "suite").string(), "--out", out.string()});
  EXPECT_EQ(r.code, 3) << r.err;  // missing references: every case rendered, none compared
  for (const char* w : {kInward, kReversed, kDoubled, kFin, kFlipped, kNotFixed}) {
    EXPECT_EQ(count(r.out, w), 1u) << w << "\n" << r.out;
  }

  const nlohmann::json results = nlohmann::json::parse(testing::slurp(out / "results.json"));
  std::map<std::string, std::vector<std::string>> warnings;
  for (const auto& c : results["cases"]) warnings[c["name"]] = c["warnings"].get<std::vector<std::string>>();
  ASSERT_EQ(warnings.size(), 6u);
  EXPECT_TRUE(warnings["cube-outward"].empty());
  ASSERT_EQ(warnings["cube-inward"].size(), 1u);
  EXPECT_EQ(warnings["cube-inward"][0].rfind(kInward, 0), 0u) << warnings["cube-inward"][0];
  ASSERT_EQ(warnings["cube-inward-fixed"].size(), 1u);
  EXPECT_EQ(warnings["cube-inward-fixed"][0].rfind(kReversed, 0), 0u);
  ASSERT_EQ(warnings["cube-flipped-face"].size(), 2u);
  EXPECT_EQ(warnings["cube-flipped-face"][0].rfind(kFlipped, 0), 0u);
  EXPECT_EQ(warnings["cube-flipped-face"][1].rfind(kNotFixed, 0), 0u);
  ASSERT_EQ(warnings["cube-fin"].size(), 1u);
  EXPECT_EQ(warnings["cube-fin"][0].rfind(kFin, 0), 0u);
  ASSERT_EQ(warnings["torus-doubled"].size(), 2u);
  EXPECT_EQ(warnings["torus-doubled"][0].rfind(kDoubled, 0), 0u);
  EXPECT_NE(warnings["torus-doubled"][1].find("864 edges have more than two faces"), std::string::npos);

  const std::string junit = testing::slurp(out / "junit.xml");
  EXPECT_EQ(count(junit, "<system-err>"), 5u) << junit;
  EXPECT_EQ(count(junit, std::string("warning: ") + kInward), 1u);
  EXPECT_EQ(count(junit, std::string("warning: ") + kDoubled), 1u);

  const std::string html = testing::slurp(out / "index.html");
  EXPECT_EQ(count(html, "<ul class=\"warnings\">"), 5u);
  EXPECT_EQ(count(html, std::string("<li>warning: ") + kFin), 1u);
  EXPECT_NE(html.find("5 cases carry warnings"), std::string::npos);
}

TEST_F(GlMeshWarnings, BrokenMeshesAreRefusedNamingTheRealCause) {
  std::ofstream(work / "suite" / "suite.toml") << R"([defaults]
resolution = 16
samples = 1
lighting = { model = "lambert" }
[[case]]
name = "e38"
model = { file = "coordinates_1e38.obj" }
[[case]]
name = "short"
model = { file = "ply_body_short.ply" }
[[case]]
name = "long"
model = { file = "ply_body_long.ply" }
[[case]]
name = "huge"
model = { file = "ply_binary_huge_count.ply" }
[[case]]
name = "unended"
model = { file = "ply_header_without_end.ply" }
[[case]]
name = "mixed"
model = { file = "ply_magic_mixed_case.ply" }
)";
  const fs::path out = work / "render";
  const testing::GoochRun r = testing::run_gooch({"render", (work / "suite").string(), "--out", out.string()});
  EXPECT_EQ(r.code, 4) << r.err;  // a case that cannot be rendered
  for (const char* expected :
       {"coordinates_1e38.obj: vertex 1 at (1e+38, 0, 0) has a coordinate beyond +-1e18: squared distances overflow "
        "single precision",
        "ply_body_short.ply: the PLY header declares 4 vertex and 2 face elements, but the body ends inside face 2 of 2",
        "ply_body_long.ply: the PLY header declares 3 vertex and 1 face elements, but 9 more values follow the last",
        "ply_binary_huge_count.ply: the PLY header declares 4000000000 vertex and 1 face elements, which need at least "
        "44.7 GiB",
        // Found by fuzz_mesh_import: assimp itself crashed (SIGSEGV) on it.
        "ply_header_without_end.ply: the PLY header has no end_header line",
        // Found by fuzz_mesh_import: magic "Ply", which assimp takes but the
        // header check took for no PLY; assimp crashed (SIGSEGV) on it.
        "ply_magic_mixed_case.ply: the PLY header has no end_header line"}) {
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  }
  EXPECT_EQ(r.out.find("every one of the file's triangles has zero area"), std::string::npos) << r.out;
  for (const char* name : {"e38", "short", "long", "huge", "unended", "mixed"}) {
    EXPECT_FALSE(fs::exists(out / (std::string(name) + ".png"))) << name;  // nothing rendered
  }
}

}  // namespace
}  // namespace gooch
