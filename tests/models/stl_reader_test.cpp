// The binary STL reader (models/stl_reader.h) against assimp, the reader it
// stands in for: every binary STL must import to the mesh assimp's path
// gives, bit for bit (positions, normals, indices, transform, warnings), and
// every file that is not a binary STL must still reach assimp.
#include "models/stl_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "harness/core/error.h"
#include "models/mesh_import.h"
#include "models/procedural.h"
#include "tests/support/cad_mesh_files.h"

namespace gooch::models {
namespace {

namespace fs = std::filesystem;

template <typename T>
void put(std::string& out, T v) {
  const auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(v);
  out.append(bytes.data(), bytes.size());
}

// `m` as a binary STL: each triangle its face normal and its corners.
std::string binary_stl(const Mesh& m) {
  std::string s(80, ' ');
  put(s, std::uint32_t(m.triangle_count()));
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (const glm::vec3& v : {n, a, b, c}) {
      put(s, v.x);
      put(s, v.y);
      put(s, v.z);
    }
    put(s, std::uint16_t(0));
  }
  return s;
}

class StlReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch_stl_reader_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  fs::path dir;
};

// Imports `file` both ways; the reader must have taken it.
void expect_same_import(const fs::path& file) {
  SCOPED_TRACE(file.filename().string());
  ImportOptions options;
  ImportReport fast_report, assimp_report;
  const Mesh fast = import_mesh(file, options, &fast_report);
  EXPECT_FALSE(fast_report.read_by_assimp) << "the STL reader left it to assimp";
  options.assimp_only = true;
  const Mesh slow = import_mesh(file, options, &assimp_report);
  EXPECT_TRUE(assimp_report.read_by_assimp);
  ASSERT_EQ(fast.positions.size(), slow.positions.size());
  ASSERT_EQ(fast.indices, slow.indices);
  EXPECT_EQ(std::memcmp(fast.positions.data(), slow.positions.data(), fast.positions.size() * sizeof(glm::vec3)), 0);
  EXPECT_EQ(std::memcmp(fast.normals.data(), slow.normals.data(), fast.normals.size() * sizeof(glm::vec3)), 0);
  EXPECT_EQ(fast.source_transform, slow.source_transform);
  EXPECT_EQ(fast.warnings, slow.warnings);
  EXPECT_EQ(fast.closed_outward, slow.closed_outward);
  EXPECT_EQ(fast_report.normals, NormalsSource::stl_facets);
  EXPECT_EQ(assimp_report.normals, NormalsSource::stl_facets);
  EXPECT_EQ(fast_report.degenerate_triangles_dropped, assimp_report.degenerate_triangles_dropped);
  EXPECT_EQ(fast_report.sanity.boundary_edges, assimp_report.sanity.boundary_edges);
  EXPECT_EQ(fast_report.sanity.signed_volume, assimp_report.sanity.signed_volume);
}

TEST_F(StlReader, GivesAssimpsMeshForEveryShape) {
  const std::vector<std::pair<std::string, Mesh>> shapes = {
      {"uv_sphere", uv_sphere(24, 12)}, {"icosphere", icosphere(3)}, {"torus", torus(24, 12)},
      {"cube", cube(2)},                {"cylinder", open_cylinder(16, 2)}, {"part", flanged_shaft(16)},
      {"teapot", teapot(4)}};
  for (const auto& [name, mesh] : shapes) expect_same_import(write(name + ".stl", binary_stl(mesh)));
  expect_same_import(write("prism.stl", testing::LatticePrism().binary_stl()));
  // A real mesh (tests/models/meshes/README.md), as CAD tools would export it.
  ImportOptions raw;
  raw.normalize = false;
  expect_same_import(
      write("spot.stl", binary_stl(import_mesh(fs::path(GOOCH_SOURCE_DIR) / "tests/models/meshes/spot.ply", raw))));
}

TEST_F(StlReader, MinusZeroIsTheSamePointAsZero) {
  // Every zero coordinate of every other triangle written as -0: the corners
  // then differ in bits only. The reader keeps both, and the weld after it
  // joins them, as it did after assimp.
  std::string bytes = binary_stl(cube(2));  // its subdivision puts points at 0
  const float minus_zero = -0.0f;
  int flipped = 0;
  for (std::size_t at = 84 + 50; at + 50 <= bytes.size(); at += 100) {
    for (std::size_t f = 3; f < 12; ++f) {
      float v;
      std::memcpy(&v, bytes.data() + at + 4 * f, 4);
      if (v == 0.0f) {
        std::memcpy(bytes.data() + at + 4 * f, &minus_zero, 4);
        ++flipped;
      }
    }
  }
  ASSERT_GT(flipped, 10);
  const fs::path file = write("cube.stl", bytes);
  expect_same_import(file);
  EXPECT_TRUE(import_mesh(file).warnings.empty());  // closed: -0 and 0 are one point
}

TEST_F(StlReader, LeavesWhatIsNotABinaryStlToAssimp) {
  const std::string good = testing::LatticePrism().binary_stl();
  EXPECT_TRUE(read_binary_stl(good, "good", 1000, 1000).has_value());
  EXPECT_FALSE(read_binary_stl(testing::LatticePrism().ascii_stl(), "ascii", 1000, 1000).has_value());
  EXPECT_FALSE(read_binary_stl(good.substr(0, good.size() - 1), "short", 1000, 1000).has_value());
  EXPECT_FALSE(read_binary_stl(good + "x", "long", 1000, 1000).has_value());
  EXPECT_FALSE(read_binary_stl(good.substr(0, 83), "header", 1000, 1000).has_value());
  std::string none = good.substr(0, 84);
  std::memset(none.data() + 80, 0, 4);
  EXPECT_FALSE(read_binary_stl(none, "none", 1000, 1000).has_value());
  // The ASCII file still imports, through assimp.
  ImportReport report;
  const Mesh m = import_mesh(write("ascii.stl", testing::LatticePrism().ascii_stl()), {}, &report);
  EXPECT_TRUE(report.read_by_assimp);
  EXPECT_EQ(m.triangle_count(), testing::LatticePrism::kTriangles);
}

TEST_F(StlReader, CapsAreUnsupportedNamingTheFile) {
  const std::string good = testing::LatticePrism().binary_stl();
  const auto code_and_message = [&](std::size_t max_triangles, std::size_t max_vertices) {
    try {
      read_binary_stl(good, "prism.stl", max_triangles, max_vertices);
    } catch (const Error& e) {
      return std::make_pair(e.code(), std::string(e.what()));
    }
    return std::make_pair(ExitCode::ok, std::string());
  };
  const auto [tri_code, tri] = code_and_message(testing::LatticePrism::kTriangles - 1, 1000);
  EXPECT_EQ(tri_code, ExitCode::unsupported);
  EXPECT_NE(tri.find("prism.stl: 128 triangles declared by its binary STL header, above the cap of 127"),
            std::string::npos)
      << tri;
  // 66 distinct positions: 32 a rim, two centres.
  const auto [vert_code, vert] = code_and_message(1000, 65);
  EXPECT_EQ(vert_code, ExitCode::unsupported);
  EXPECT_NE(vert.find("prism.stl: more than 65 distinct vertex positions"), std::string::npos) << vert;
  EXPECT_EQ(code_and_message(1000, 66).first, ExitCode::ok);
}

}  // namespace
}  // namespace gooch::models
