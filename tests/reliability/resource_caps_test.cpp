// Image headers before pixels, and the resource caps (exit 9), end to end.
// - corpus/images/declares_16384x16384.png: a 165-byte PNG whose header
//   declares 16384x16384 RGB and whose pixel data is cut off. Were it
//   decoded, 1 GiB of 8-bit RGBA and 4 GiB of float would be allocated
//   before the decoder found the cut; `check` must call the case a size
//   mismatch read from the header,
//   `bless` must rewrite it as failing, both in a small peak memory.
// - a mesh over the import caps (models/mesh.h) ends a run with exit 9
//   before any case renders or anything is written.
// - a figure's contact sheet over its caps is exit 9 naming the figure.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/core/error.h"
#include "harness/image_io/image_io.h"
#include "models/mesh.h"
#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

class GlResourceCaps : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    work = fs::temp_directory_path() / ("gooch-resource-caps-" + std::to_string(getpid()));
    fs::remove_all(work);
    fs::create_directories(work / "suite");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(work, ec);
    testing::GlTest::TearDown();
  }
  fs::path work;
};

const char* kOneCase = "[[case]]\nname = \"c\"\nmodel = \"sphere\"\nresolution = 16\nsamples = 1\n"
                       "lighting = { model = \"lambert\" }\n";

TEST_F(GlResourceCaps, AReferenceDeclaringAnotherSizeIsAMismatchReadFromItsHeader) {
  std::ofstream(work / "suite" / "suite.toml") << kOneCase;
  const fs::path corpus = fs::path(GOOCH_SOURCE_DIR) / "tests/reliability/corpus/images/declares_16384x16384.png";
  fs::copy_file(corpus, work / "suite" / "c.png");
  // The header as declared (libspng reads only IHDR; the cut pixel data is never reached).
  const ImageFileInfo h = read_image_info((work / "suite" / "c.png").string());
  EXPECT_EQ(h.format, "png");
  EXPECT_EQ(h.width, 16384);
  EXPECT_EQ(h.height, 16384);
  EXPECT_EQ(h.channels, 3);

  const fs::path out = work / "check";
  testing::GoochRun r = testing::run_gooch({"check", (work / "suite").string(), "--out", out.string()});
  EXPECT_EQ(r.code, 2) << r.err << r.out;  // fail: the sizes differ
  EXPECT_NE(r.out.find("FAIL  suite/c"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("actual 16x16 vs reference 16384x16384 (from its header; not decoded)"), std::string::npos)
      << r.out;
  EXPECT_LT(r.max_rss_kb, 1L << 20) << "check took " << r.max_rss_kb << " KB at its peak";
  const nlohmann::json results = nlohmann::json::parse(testing::slurp(out / "results.json"));
  EXPECT_EQ(results["cases"][0]["metrics"]["size_mismatch"], true);
  EXPECT_EQ(results["cases"][0]["status"], "fail");

  r = testing::run_gooch({"bless", (work / "suite").string()});
  EXPECT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("blessed (was failing: actual 16x16 vs reference 16384x16384 (from its header; not decoded))"),
            std::string::npos) << r.out;
  EXPECT_LT(r.max_rss_kb, 1L << 20);
  EXPECT_EQ(read_image_info((work / "suite" / "c.png").string()).width, 16);
}

TEST_F(GlResourceCaps, AMeshOverTheCapEndsTheRunBeforeAnythingRenders) {
  // A binary PLY whose header declares kMaxMeshTriangles + 1 faces, with
  // three vertices and one face of body (under 200 bytes): import_mesh
  // applies the cap to the header's count before any face is read, so the
  // file need not hold the 218 MB of faces it declares (which took assimp
  // about 14 s to parse when this test wrote them all). The cap as counted
  // after assimp's import (faces as read, triangles after triangulation) is
  // tested in tests/models/mesh_import_test.cpp with lowered caps.
  const std::size_t faces = models::kMaxMeshTriangles + 1;
  {
    std::ofstream ply(work / "suite" / "many.ply", std::ios::binary);
    ply << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face "
        << faces << "\nproperty list uchar int vertex_indices\nend_header\n";
    const float vertices[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    ply.write(reinterpret_cast<const char*>(vertices), sizeof vertices);
    std::string face(13, '\0');
    face[0] = 3;
    const std::int32_t corners[3] = {0, 1, 2};
    std::memcpy(face.data() + 1, corners, sizeof corners);
    ply.write(face.data(), std::streamsize(face.size()));
    ASSERT_TRUE(ply.good());
  }
  ASSERT_LT(fs::file_size(work / "suite" / "many.ply"), 512u);
  std::ofstream(work / "suite" / "suite.toml")
      << "[defaults]\nresolution = 16\nsamples = 1\nlighting = { model = \"lambert\" }\n"
         "[[case]]\nname = \"a-sphere\"\nmodel = \"sphere\"\n"
         "[[case]]\nname = \"b-many\"\nmodel = { file = \"many.ply\" }\n";
  const fs::path out = work / "render";
  const testing::GoochRun r = testing::run_gooch({"render", (work / "suite").string(), "--out", out.string()});
  EXPECT_EQ(r.code, 9) << r.err << r.out;
  EXPECT_NE(r.err.find("case b-many: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("many.ply: 16777217 faces declared by its PLY header, above the cap of 16777216 triangles"),
            std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("PASS"), std::string::npos) << "a case rendered: " << r.out;
  EXPECT_FALSE(fs::exists(out / "a-sphere.png"));
}

// A figure whose sheet would pass the caps (harness/runner/contact_sheet.h):
// one row of 2000 cells of a 16-pixel case is over 32768 pixels wide. exit 9
// naming the figure and the size; no sheet is written.
TEST_F(GlResourceCaps, AFigureSheetOverTheCapIsRefusedNamingTheFigure) {
  std::string row;
  for (int i = 0; i < 2000; ++i) row += std::string(i ? "," : "") + "\"c\"";
  std::ofstream(work / "suite" / "suite.toml") << kOneCase << "[[figure]]\nname = \"wide\"\nrows = [[" << row
                                               << "]]\n";
  const fs::path out = work / "figures";
  const testing::GoochRun r = testing::run_gooch({"figures", "--suite", (work / "suite").string(), "--out", out.string()});
  EXPECT_EQ(r.code, 9) << r.err << r.out;
  EXPECT_NE(r.err.find("figure 'wide': the contact sheet would be at least "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("above the cap of 32768 a side and 67108864 in all"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "wide.png"));
}

}  // namespace
}  // namespace gooch
