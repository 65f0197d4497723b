// Import through assimp: fixtures written by the test round-trip, broken
// files give a clear input error naming the file, and no crash.
#include "models/mesh_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/core/error.h"
#include "models/procedural.h"

namespace gooch::models {
namespace {

namespace fs = std::filesystem;

// The cube [-1,1]^3 scaled by (2, 1, 0.5) and moved to (3, 0, 0), as 8
// shared vertices and 12 triangles, without normals.
Mesh fixture() {
  Mesh m = cube(1);
  weld_vertices(m, {1e-6f, false, 1.0f});
  for (glm::vec3& p : m.positions) p = p * glm::vec3(2.0f, 1.0f, 0.5f) + glm::vec3(3.0f, 0.0f, 0.0f);
  m.normals.clear();
  return m;
}

class MeshImport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch_mesh_import_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir;
};

std::string obj_text(const Mesh& m) {
  std::ostringstream s;
  for (const glm::vec3& p : m.positions) s << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    s << "f " << m.indices[3 * t] + 1 << " " << m.indices[3 * t + 1] + 1 << " " << m.indices[3 * t + 2] + 1 << "\n";
  }
  return s.str();
}

std::string ply_text(const Mesh& m) {
  std::ostringstream s;
  s << "ply\nformat ascii 1.0\nelement vertex " << m.positions.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangle_count()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const glm::vec3& p : m.positions) s << p.x << " " << p.y << " " << p.z << "\n";
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    s << "3 " << m.indices[3 * t] << " " << m.indices[3 * t + 1] << " " << m.indices[3 * t + 2] << "\n";
  }
  return s.str();
}

std::string stl_text(const Mesh& m) {
  std::ostringstream s;
  s << "solid fixture\n";
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    s << "facet normal " << n.x << " " << n.y << " " << n.z << "\n outer loop\n";
    for (const glm::vec3& p : {a, b, c}) s << "  vertex " << p.x << " " << p.y << " " << p.z << "\n";
    s << " endloop\nendfacet\n";
  }
  s << "endsolid fixture\n";
  return s.str();
}

void expect_round_trip(const fs::path& file, const Mesh& source) {
  SCOPED_TRACE(file.string());
  ImportOptions keep;
  keep.normalize = false;
  ImportReport report;
  const Mesh m = import_mesh(file, keep, &report);
  EXPECT_EQ(m.triangle_count(), source.triangle_count());
  const Bounds a = m.bounds(), b = source.bounds();
  EXPECT_NEAR(glm::distance(a.min, b.min), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(a.max, b.max), 0.0f, 1e-5f);
  EXPECT_EQ(m.normals.size(), m.positions.size());
  // Crease normals (generated, or the STL's facet normals): flat faces, so
  // every corner normal is its face's normal.
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::vec3 p0 = m.positions[m.indices[3 * t]], p1 = m.positions[m.indices[3 * t + 1]],
                    p2 = m.positions[m.indices[3 * t + 2]];
    const glm::vec3 face = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    for (int k = 0; k < 3; ++k) EXPECT_GT(glm::dot(m.normals[m.indices[3 * t + std::size_t(k)]], face), 0.999f);
  }

  // Normalised: unit box at the origin; source_transform gives the file's placement back.
  const Mesh unit = import_mesh(file);
  EXPECT_NEAR(unit.bounds().size().x, 1.0f, 1e-6f);  // the largest extent, 4
  EXPECT_NEAR(unit.bounds().size().z, 0.25f, 1e-6f);
  const glm::dvec4 corner = unit.source_transform * glm::dvec4(glm::dvec3(unit.bounds().max), 1.0);
  EXPECT_NEAR(corner.x, 5.0, 1e-5);
  EXPECT_NEAR(corner.y, 1.0, 1e-5);
  EXPECT_NEAR(corner.z, 0.5, 1e-5);
}

TEST_F(MeshImport, ObjPlyAndStlRoundTrip) {
  const Mesh source = fixture();
  expect_round_trip(write("cube.obj", obj_text(source)), source);
  expect_round_trip(write("cube.ply", ply_text(source)), source);
  expect_round_trip(write("cube.stl", stl_text(source)), source);
}

TEST_F(MeshImport, MissingNormalsAreGeneratedSplitAtCreases) {
  ImportReport report;
  const Mesh m = import_mesh(write("cube.obj", obj_text(fixture())), {}, &report);
  EXPECT_TRUE(report.normals_generated);
  EXPECT_EQ(m.positions.size(), 24u);  // each of the 8 corners split three ways
}

void expect_input_error(const fs::path& file, const std::string& expected) {
  SCOPED_TRACE(file.string());
  try {
    import_mesh(file);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(expected), std::string::npos) << what;
  }
}

TEST_F(MeshImport, BrokenFilesGiveAClearErrorAndNoCrash) {
  expect_input_error(dir / "absent.obj", "cannot read the mesh file: No such file or directory");
  expect_input_error(write("mesh.xyzzy", "v 0 0 0\n"), "unsupported mesh format");
  const std::string ply = ply_text(fixture());
  expect_input_error(write("truncated.ply", ply.substr(0, ply.size() / 2)), "assimp");
  // A binary STL header promising 1000 triangles, followed by none.
  std::string stl(80, 'x');
  const std::uint32_t count = 1000;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  expect_input_error(write("truncated.stl", stl), "assimp");
  expect_input_error(write("garbage.ply", "this is not a ply file at all\n\x01\x02\x03"), "assimp");
  expect_input_error(write("empty.obj", "# nothing here\n"), "");
}

// glTF 2.0 with the buffer embedded as a base64 data URI (RFC 4648 encoding
// written out here: the fixture must not depend on the code under test).
std::string base64(const std::string& bytes) {
  static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](size_t k) { return k < bytes.size() ? std::uint32_t(std::uint8_t(bytes[k])) : 0u; };
    const std::uint32_t v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += digits[v >> 18 & 63];
    out += digits[v >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

TEST_F(MeshImport, GltfQuadImportsWithItsBounds) {
  // A 2 x 1 quad in z = 0: four float positions, six uint16 indices.
  const float positions[] = {0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0};
  const std::uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::string buffer(reinterpret_cast<const char*>(positions), sizeof positions);
  buffer.append(reinterpret_cast<const char*>(indices), sizeof indices);
  std::ostringstream gltf;
  gltf << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
       << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
       << R"("buffers":[{"byteLength":)" << buffer.size()
       << R"(,"uri":"data:application/octet-stream;base64,)" << base64(buffer) << R"("}],)"
       << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48,"target":34962},)"
       << R"({"buffer":0,"byteOffset":48,"byteLength":12,"target":34963}],)"
       << R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[2,1,0]},)"
       << R"({"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]})";
  ImportReport report;
  const Mesh m = import_mesh(write("quad.gltf", gltf.str()), {}, &report);
  EXPECT_EQ(m.triangle_count(), 2u);
  EXPECT_TRUE(report.normals_generated);  // the file has none
  // Normalised to a unit box: the largest extent (2) becomes 1.
  EXPECT_NEAR(m.bounds().size().x, 1.0f, 1e-6f);
  EXPECT_NEAR(m.bounds().size().y, 0.5f, 1e-6f);
  EXPECT_NEAR(m.bounds().size().z, 0.0f, 1e-6f);
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(std::abs(n.z), 1.0f, 1e-5f);
}

// Found by fuzz_mesh_import: a PLY whose face data is cut off made Debian's
// assimp abort the process (an assertion in its triangulation).
TEST_F(MeshImport, TruncatedPlyFaceIsAnErrorNotAnAbort) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0roperty2\n";
  expect_input_error(write("cut.ply", ply), "");
}

TEST_F(MeshImport, InvalidIndicesAreNamed) {
  expect_input_error(write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "");
}

}  // namespace
}  // namespace gooch::models
