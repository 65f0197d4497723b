// One mesh in every format CAD tools write (tests/support/cad_mesh_files.h)
// through `gooch render` with all edges on: each format's image must be the
// indexed PLY's, pixel for pixel. An STL stores one normal per facet; taken
// as authored, they made every edge a crease line and shaded every face
// flat, which `normals = "file"` still asks for (and must look different).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness/image_io/image_io.h"
#include "tests/reliability/gooch_process.h"
#include "tests/support/cad_mesh_files.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

class GlMeshFormats : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    work = fs::temp_directory_path() / ("gooch-mesh-formats-" + std::to_string(getpid()));
    fs::remove_all(work);
    fs::create_directories(work / "suite");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(work, ec);
    testing::GlTest::TearDown();
  }
  void write(const std::string& name, const std::string& bytes) {
    std::ofstream(work / "suite" / name, std::ios::binary) << bytes;
  }
  fs::path work;
};

TEST_F(GlMeshFormats, EveryFormatRendersAsTheIndexedPly) {
  const testing::LatticePrism prism;
  write("prism.ply", prism.binary_ply());
  write("prism.stl", prism.binary_stl());
  write("prism_ascii.stl", prism.ascii_stl());
  write("prism.obj", prism.obj(testing::LatticePrism::ObjNormals::none));
  write("prism_vn.obj", prism.obj(testing::LatticePrism::ObjNormals::per_face));
  std::string suite = R"([defaults]
resolution = 96
samples = 1
lighting = { model = "gooch" }
camera = { view_direction = [-1, -0.8, -0.6] }
edges = true
)";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"ply", "prism.ply"},           {"stl", "prism.stl"}, {"ascii-stl", "prism_ascii.stl"},
      {"obj", "prism.obj"},           {"obj-vn", "prism_vn.obj"}};
  for (const auto& [name, file] : cases) {
    suite += "[[case]]\nname = \"" + name + "\"\nmodel = { file = \"" + file + "\" }\n";
  }
  suite += "[[case]]\nname = \"stl-file-normals\"\nmodel = { file = \"prism.stl\", normals = \"file\" }\n";
  std::ofstream(work / "suite" / "suite.toml") << suite;

  const fs::path out = work / "render";
  const testing::GoochRun r = testing::run_gooch({"render", (work / "suite").string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const ImageF ply = read_image((out / "ply.png").string());
  for (const auto& [name, file] : cases) {
    SCOPED_TRACE(name);
    EXPECT_EQ(read_image((out / (name + ".png")).string()).pixels, ply.pixels);
  }
  // The facet normals shade flat and line every edge: many pixels differ.
  const ImageF facets = read_image((out / "stl-file-normals.png").string());
  ASSERT_EQ(facets.pixels.size(), ply.pixels.size());
  int differ = 0;
  for (std::size_t i = 0; i < ply.pixels.size(); ++i) differ += std::abs(facets.pixels[i] - ply.pixels[i]) > 0.1f ? 1 : 0;
  EXPECT_GT(differ, 300);
}

}  // namespace
}  // namespace gooch
