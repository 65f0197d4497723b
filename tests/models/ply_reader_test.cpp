// The binary PLY reader (models/ply_reader.h) against assimp, the reader it
// stands in for: every file it takes must give the mesh assimp's path gave,
// bit for bit (positions, normals, indices, transform, warnings, the import
// report), and every file it does not take must still reach assimp.
// GOOCH_REAL_MESHES may name a folder of real scanned and CAD meshes; its
// .ply files are compared too, and the committed real meshes always are.
#include "models/ply_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/core/error.h"
#include "models/mesh_import.h"
#include "models/procedural.h"

namespace gooch::models {
namespace {

namespace fs = std::filesystem;

struct PlyLayout {
  bool big_endian = false;
  bool normals = false;
  bool doubles = false;           // positions (and normals) as double
  bool extra_properties = false;  // confidence and intensity around x, y, z (as scanners write)
  std::string count_type = "uchar", index_type = "int";
  std::string comment;            // a comment line (the header is then not canonical)
};

template <typename T>
void put(std::string& out, T v, bool big_endian) {
  auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(v);
  if (big_endian) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), bytes.size());
}

void put_index(std::string& out, std::uint32_t v, const std::string& type, bool big_endian) {
  if (type == "uchar") put(out, std::uint8_t(v), big_endian);
  else if (type == "ushort") put(out, std::uint16_t(v), big_endian);
  else if (type == "uint") put(out, std::uint32_t(v), big_endian);
  else put(out, std::int32_t(v), big_endian);
}

std::string binary_ply(const Mesh& m, const PlyLayout& l) {
  std::ostringstream h;
  h << "ply\nformat " << (l.big_endian ? "binary_big_endian" : "binary_little_endian") << " 1.0\n";
  if (!l.comment.empty()) h << "comment " << l.comment << "\n";
  const char* real = l.doubles ? "double" : "float";
  h << "element vertex " << m.positions.size() << "\n";
  if (l.extra_properties) h << "property uchar intensity\n";
  h << "property " << real << " x\nproperty " << real << " y\nproperty " << real << " z\n";
  if (l.extra_properties) h << "property float confidence\n";
  if (l.normals) h << "property " << real << " nx\nproperty " << real << " ny\nproperty " << real << " nz\n";
  h << "element face " << m.triangle_count() << "\nproperty list " << l.count_type << " " << l.index_type
    << " vertex_indices\nend_header\n";
  std::string out = h.str();
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    if (l.extra_properties) put(out, std::uint8_t(i), l.big_endian);
    for (int k = 0; k < 3; ++k) {
      if (l.doubles) put(out, double(m.positions[i][k]) + 1e-9, l.big_endian);  // not a float: rounded on reading
      else put(out, m.positions[i][k], l.big_endian);
    }
    if (l.extra_properties) put(out, 0.5f, l.big_endian);
    if (l.normals) {
      for (int k = 0; k < 3; ++k) {
        if (l.doubles) put(out, double(m.normals[i][k]), l.big_endian);
        else put(out, m.normals[i][k], l.big_endian);
      }
    }
  }
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    put_index(out, 3, l.count_type, l.big_endian);
    for (int k = 0; k < 3; ++k) put_index(out, m.indices[3 * t + std::size_t(k)], l.index_type, l.big_endian);
  }
  return out;
}

class PlyReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch_ply_reader_" + std::to_string(::getpid()));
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

void expect_same_mesh(const Mesh& a, const Mesh& b, const std::string& what) {
  ASSERT_EQ(a.positions.size(), b.positions.size()) << what;
  ASSERT_EQ(a.normals.size(), b.normals.size()) << what;
  ASSERT_EQ(a.indices, b.indices) << what;
  EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(glm::vec3)), 0) << what;
  EXPECT_EQ(std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * sizeof(glm::vec3)), 0) << what;
  EXPECT_EQ(a.source_transform, b.source_transform) << what;
  EXPECT_EQ(a.warnings, b.warnings) << what;
  EXPECT_EQ(a.name, b.name) << what;
}

// Imports `file` both ways; the reader must have taken it.
void expect_same_import(const fs::path& file, ImportOptions options = {}) {
  ImportReport fast_report, assimp_report;
  const Mesh fast = import_mesh(file, options, &fast_report);
  EXPECT_FALSE(fast_report.read_by_assimp) << file << ": the PLY reader left it to assimp";
  options.assimp_only = true;
  const Mesh slow = import_mesh(file, options, &assimp_report);
  EXPECT_TRUE(assimp_report.read_by_assimp);
  expect_same_mesh(fast, slow, file.string());
  EXPECT_EQ(fast_report.source_meshes, assimp_report.source_meshes);
  EXPECT_EQ(fast_report.degenerate_triangles_dropped, assimp_report.degenerate_triangles_dropped);
  // Exact duplicates: assimp joined them, the weld after the PLY reader does
  // (vertices_welded counts them there instead).
  EXPECT_GE(fast_report.vertices_welded, assimp_report.vertices_welded) << file;
  EXPECT_EQ(fast_report.normals_generated, assimp_report.normals_generated);
  EXPECT_EQ(fast_report.sanity.triangles, assimp_report.sanity.triangles);
  EXPECT_EQ(fast_report.sanity.boundary_edges, assimp_report.sanity.boundary_edges);
  EXPECT_EQ(fast_report.sanity.signed_volume, assimp_report.sanity.signed_volume);
}

std::vector<std::pair<std::string, Mesh>> shapes() {
  return {{"uv_sphere", uv_sphere(24, 12)},   {"icosphere", icosphere(3)},  {"torus", torus(24, 12)},
          {"cube", cube(2)},                 {"cylinder", open_cylinder(16, 2)}, {"part", flanged_shaft(16)},
          {"teapot", teapot(4)}};
}

TEST_F(PlyReader, GivesAssimpsMeshForEveryShapeAndLayout) {
  std::vector<PlyLayout> layouts(9);
  layouts[1].big_endian = true;
  layouts[2].normals = true;
  layouts[3].doubles = true;
  layouts[4].extra_properties = true;
  layouts[5].count_type = "uint";
  layouts[5].index_type = "uint";
  layouts[6].comment = "made by a test";
  layouts[7].big_endian = layouts[7].normals = layouts[7].extra_properties = true;
  layouts[8].index_type = "ushort";
  for (const auto& [name, mesh] : shapes()) {
    for (std::size_t l = 0; l < layouts.size(); ++l) {
      const fs::path file = write(name + "-" + std::to_string(l) + ".ply", binary_ply(mesh, layouts[l]));
      SCOPED_TRACE(file.string());
      expect_same_import(file);
      ImportOptions fix;
      fix.fix_winding = true;
      expect_same_import(file, fix);
    }
  }
}

// A soup (three vertices a triangle, as a converted STL holds them), with a
// vertex no face uses and faces in reverse winding: assimp joins the
// duplicates, the reader leaves that to the weld after it.
TEST_F(PlyReader, GivesAssimpsMeshForSoupsUnusedVerticesAndInwardFaces) {
  Mesh soup;
  const Mesh t = torus(16, 8);
  for (std::uint32_t i : t.indices) {
    soup.indices.push_back(std::uint32_t(soup.positions.size()));
    soup.positions.push_back(t.positions[i]);
    soup.normals.push_back(t.normals[i]);
  }
  soup.positions.push_back(glm::vec3(40.0f, 0.0f, 0.0f));  // used by no face (assimp drops it: not in the bounds)
  soup.normals.push_back(glm::vec3(0.0f, 0.0f, 1.0f));
  expect_same_import(write("soup.ply", binary_ply(soup, {})));
  PlyLayout with_normals;
  with_normals.normals = true;
  expect_same_import(write("soup-normals.ply", binary_ply(soup, with_normals)));
  Mesh inward = t;
  for (std::size_t i = 0; i + 2 < inward.indices.size(); i += 3) std::swap(inward.indices[i + 1], inward.indices[i + 2]);
  ImportOptions fix;
  fix.fix_winding = true;
  expect_same_import(write("inward.ply", binary_ply(inward, {})), fix);
}

TEST_F(PlyReader, LeavesOtherShapesOfFileToAssimp) {
  const Mesh m = cube(1);
  const auto through_assimp = [&](const std::string& name, const std::string& bytes) {
    ImportReport report;
    (void)import_mesh(write(name, bytes), {}, &report);
    EXPECT_TRUE(report.read_by_assimp) << name;
  };
  std::ostringstream ascii;
  ascii << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  through_assimp("ascii.ply", ascii.str());
  // A quad: assimp triangulates it.
  std::string quad = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) put(quad, v, false);
  put(quad, std::uint8_t(4), false);
  for (std::int32_t i : {0, 1, 2, 3}) put(quad, i, false);
  through_assimp("quad.ply", quad);
  // Vertex colours (assimp's join compares them).
  {
    std::ostringstream h;
    h << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    std::string c = h.str();
    for (int v = 0; v < 3; ++v) {
      for (float x : {v == 1 ? 1.f : 0.f, v == 2 ? 1.f : 0.f, 0.f}) put(c, x, false);
      put(c, std::uint8_t(200), false);
    }
    put(c, std::uint8_t(3), false);
    for (std::int32_t i : {0, 1, 2}) put(c, i, false);
    through_assimp("coloured.ply", c);
  }
  // A face property beside the indices.
  std::string flagged = binary_ply(m, {});
  {
    const std::size_t at = flagged.find("end_header\n");
    std::string body = flagged.substr(at + 11);
    flagged = flagged.substr(0, at) + "property uchar flags\nend_header\n";
    const std::size_t faces_at = body.size() - 13 * m.triangle_count();
    flagged += body.substr(0, faces_at);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) flagged += body.substr(faces_at + 13 * t, 13) + '\x01';
  }
  through_assimp("flagged.ply", flagged);
}

TEST_F(PlyReader, ABadIndexStillGetsAssimpsError) {
  Mesh m = cube(1);
  m.indices[4] = 99;
  const fs::path file = write("bad-index.ply", binary_ply(m, {}));
  std::string fast, slow;
  try {
    (void)import_mesh(file);
  } catch (const Error& e) {
    fast = e.what();
  }
  ImportOptions assimp;
  assimp.assimp_only = true;
  try {
    (void)import_mesh(file, assimp);
  } catch (const Error& e) {
    slow = e.what();
  }
  EXPECT_FALSE(fast.empty());
  EXPECT_EQ(fast, slow);
}

TEST_F(PlyReader, TheCapsGiveTheMessagesOfTheAssimpPath) {
  const fs::path file = write("cube.ply", binary_ply(cube(1), {}));
  ImportOptions caps;
  caps.max_triangles = 11;
  try {
    (void)import_mesh(file, caps);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::unsupported);
    // The header's face count is checked before either reader runs.
    EXPECT_NE(std::string(e.what()).find("cube.ply: 12 faces declared by its PLY header, above the cap of 11 triangles"),
              std::string::npos)
        << e.what();
  }
  // cube(1) has 24 vertices (split normals), 8 positions: joined, 8.
  caps.max_triangles = 12;
  caps.max_vertices = 7;
  try {
    (void)import_mesh(file, caps);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::unsupported);
    EXPECT_NE(std::string(e.what()).find("12 triangles and 8 vertices after import, above the caps"), std::string::npos)
        << e.what();
  }
  caps.max_vertices = 8;
  EXPECT_NO_THROW((void)import_mesh(file, caps));
}

TEST_F(PlyReader, RealMeshesInTheTreeAndInGoochRealMeshes) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(GOOCH_SOURCE_DIR) / "tests/models/meshes")) {
    if (entry.path().extension() == ".ply") files.push_back(entry.path());
  }
  ASSERT_FALSE(files.empty()) << "tests/models/meshes holds no PLY";
  if (const char* real = std::getenv("GOOCH_REAL_MESHES"); real && *real) {
    for (const auto& entry : fs::directory_iterator(real)) {
      if (entry.path().extension() == ".ply") files.push_back(entry.path());
    }
  }
  for (const fs::path& f : files) {
    ImportReport report;
    (void)import_mesh(f, {}, &report);
    if (report.read_by_assimp) continue;  // ASCII and polygon files: nothing to compare
    SCOPED_TRACE(f.string());
    expect_same_import(f);
  }
}

}  // namespace
}  // namespace gooch::models
