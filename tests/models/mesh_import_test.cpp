// Import through assimp: fixtures written by the test round-trip, broken
// files give a clear input error naming the file, and no crash.
#include "models/mesh_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/core/error.h"
#include "models/edge_extraction.h"
#include "models/procedural.h"
#include "tests/support/cad_mesh_files.h"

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

// One mesh as CAD tools write it (tests/support/cad_mesh_files.h): an STL
// (binary and ASCII) stores one normal per facet, an OBJ may store one `vn`
// per face; neither says anything about smoothing. Each must import as the
// indexed PLY without normals does, vertex for vertex and bit for bit, and
// give its real creases only: the 64 rim edges, where faces meet at 90
// degrees, and none of the side's edges (at most 26.6 degrees).
TEST_F(MeshImport, EveryFormatOfOneMeshGivesTheSameMeshAndOnlyItsRealCreases) {
  const testing::LatticePrism prism;
  struct File {
    fs::path path;
    NormalsSource normals;
  };
  const std::vector<File> files = {
      {write("prism.ply", prism.binary_ply()), NormalsSource::none_in_file},
      {write("prism.stl", prism.binary_stl()), NormalsSource::stl_facets},
      {write("prism_ascii.stl", prism.ascii_stl()), NormalsSource::stl_facets},
      {write("prism.obj", prism.obj(testing::LatticePrism::ObjNormals::none)), NormalsSource::none_in_file},
      {write("prism_vn.obj", prism.obj(testing::LatticePrism::ObjNormals::per_face)), NormalsSource::per_face},
  };
  ImportOptions keep;
  keep.normalize = false;
  const Mesh reference = import_mesh(files[0].path, keep);
  ASSERT_EQ(reference.triangle_count(), testing::LatticePrism::kTriangles);
  EXPECT_EQ(reference.positions.size(), testing::LatticePrism::kCreaseVertices);
  const EdgeClassification reference_edges = classify_edges(reference);
  for (const File& f : files) {
    SCOPED_TRACE(f.path.filename().string());
    ImportReport report;
    const Mesh m = import_mesh(f.path, keep, &report);
    EXPECT_EQ(report.normals, f.normals) << describe(report.normals, 40.0);
    EXPECT_TRUE(report.normals_generated);
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_TRUE(m.closed_outward);
    EXPECT_EQ(m.positions, reference.positions);
    EXPECT_EQ(m.normals, reference.normals);
    EXPECT_EQ(m.indices, reference.indices);
    const EdgeClassification e = classify_edges(m);
    EXPECT_EQ(e.crease_edges.size(), testing::LatticePrism::kCreaseEdges);
    EXPECT_EQ(e.split_normal_edge_count, 0u);
    EXPECT_TRUE(e.boundary_edges.empty());
    EXPECT_EQ(e.non_manifold_edge_count, 0u);
    ASSERT_EQ(e.edges.size(), reference_edges.edges.size());
    for (std::size_t i = 0; i < e.edges.size(); ++i) {
      EXPECT_EQ(e.positions[e.edges[i].a], reference_edges.positions[reference_edges.edges[i].a]);
      EXPECT_EQ(e.positions[e.edges[i].b], reference_edges.positions[reference_edges.edges[i].b]);
    }
    EXPECT_EQ(e.crease_edges, reference_edges.crease_edges);
  }
  // Every crease is a rim edge: both ends at z = 0, or both at z = 10.
  for (std::uint32_t i : reference_edges.crease_edges) {
    const Edge& e = reference_edges.edges[i];
    EXPECT_EQ(reference_edges.positions[e.a].z, reference_edges.positions[e.b].z);
  }
}

// The file's facet normals, where asked for: every edge of the STL splits
// them, so every edge is a crease and every face shades flat.
TEST_F(MeshImport, StlFacetNormalsAreKeptWhenAskedFor) {
  const testing::LatticePrism prism;
  ImportOptions file_normals;
  file_normals.normals = NormalsPolicy::file;
  ImportReport report;
  const Mesh m = import_mesh(write("prism.stl", prism.binary_stl()), file_normals, &report);
  EXPECT_EQ(report.normals, NormalsSource::file_asked);
  EXPECT_FALSE(report.normals_generated);
  // Creases: every edge between faces that are not coplanar (the normals
  // of coplanar faces agree within the weld's 1 degree and are joined).
  const EdgeClassification e = classify_edges(m);
  std::size_t bent = 0;
  for (std::uint32_t i : e.manifold_edges) {
    const Edge& edge = e.edges[i];
    bent += glm::dot(face_normal(e.positions, e.faces[edge.faces[0]]), face_normal(e.positions, e.faces[edge.faces[1]])) <
                    std::cos(glm::radians(1.0))
                ? 1
                : 0;
  }
  EXPECT_GT(bent, testing::LatticePrism::kCreaseEdges);  // side edges, too
  EXPECT_EQ(e.crease_edges.size(), bent);
  EXPECT_EQ(e.split_normal_edge_count, bent - testing::LatticePrism::kCreaseEdges);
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
  expect_input_error(write("truncated.ply", ply.substr(0, ply.size() / 2)), "the PLY header declares 8 vertex and 12 face elements, but the body ends inside");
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

// A PLY body must hold what its header declares (checked before assimp,
// which rendered a short body with face indices read as vertices).
TEST_F(MeshImport, PlyHeaderCountsAgainstTheBodyNameTheCounts) {
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n";
  EXPECT_EQ(ply_body_mismatch(header + body), "");
  EXPECT_EQ(ply_body_mismatch(header + "0 0 0 1 0 0 0 1 0 1 1 0 3 0 1 2 3 1 3 2"), "");  // one line is fine too
  // One vertex line missing.
  EXPECT_EQ(ply_body_mismatch(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 1 3 2\n"),
            "the PLY header declares 4 vertex and 2 face elements, but the body ends inside face 2 of 2 (line 15): "
            "the file is truncated, or its header's counts are wrong");
  // A face more than declared.
  EXPECT_EQ(ply_body_mismatch(header + body + "3 0 2 3\n"),
            "the PLY header declares 4 vertex and 2 face elements, but 4 more values follow the last of them (from line "
            "16): its header's counts are wrong");
  EXPECT_NE(ply_body_mismatch(header + "0 0 0\n1 0 0\n0 1 0\n1 1 0\nx 0 1 2\n3 1 3 2\n")
                .find("line 14 gives 'x' where face 1 needs a list length"),
            std::string::npos);
  // Binary: a header claiming more than the file can hold is refused before
  // assimp allocates for it.
  const std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                             "property float y\nproperty float z\nend_header\n" + std::string(36, '\0');
  EXPECT_EQ(ply_body_mismatch(binary),
            "the PLY header declares 4000000000 vertex elements, which need at least 44.7 GiB of binary data, but "
            "the file holds 36 bytes after its header: the file is truncated, or its header's counts are wrong");
  EXPECT_EQ(ply_body_mismatch("not a ply"), "");
  // Header lines assimp would have trusted: an unknown property type left it
  // allocating the declared 4e9 vertices, a count that is not a number.
  EXPECT_EQ(ply_body_mismatch("ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                              "property y flelement face 1\nend_header\n" + std::string(36, '\0')),
            "the PLY header's line 5 'property y flelement face 1' has no known property type (char, uchar, short, "
            "ushort, int, uint, float, double, or int8 .. float64)");
  EXPECT_EQ(ply_body_mismatch("ply\nformat ascii 1.0\nelement vertex 3x\nproperty float x\nend_header\n0\n1\n2\n"),
            "the PLY header's line 3 declares element 'vertex' with the count '3x', not a whole number");
  // Only PLY header lines, and assimp is given the header as checked: it
  // found "element vertex 3999999999" inside a comment and read past its
  // buffer (fuzz_mesh_import).
  const std::string tricky = "ply\r\nformat  ascii 1.0\ncomment declarelement vertex 3999999999\nobj_info x\n"
                             "element vertex 3\nproperty float x\nproperty   float y\nproperty float z\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string as_checked = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::string canonical;
  EXPECT_EQ(ply_body_mismatch(tricky, &canonical), "");
  EXPECT_EQ(canonical, as_checked);
  EXPECT_EQ(import_mesh(write("tricky.ply", tricky)).triangle_count(), 1u);
  canonical.clear();
  EXPECT_EQ(ply_body_mismatch(as_checked, &canonical), "");
  EXPECT_TRUE(canonical.empty()) << "a header already as checked is not copied";
  EXPECT_EQ(ply_body_mismatch("ply\nformat ascii 1.0\nelemen vertex 3\nend_header\n"),
            "the PLY header's line 3 'elemen vertex 3' is not a PLY header line (ply, format, comment, obj_info, "
            "element, property, end_header)");
  // The magic in any case is a PLY to assimp, so it is checked alike: a
  // broken line after "Ply" is refused (assimp crashed on one: fuzzing), and
  // "PLY" with a good header passes, handed on as "ply".
  EXPECT_EQ(ply_body_mismatch("Ply\nformat ascii 1.0\npdouble x\nend_header\n"),
            "the PLY header's line 3 'pdouble x' is not a PLY header line (ply, format, comment, obj_info, "
            "element, property, end_header)");
  canonical.clear();
  EXPECT_EQ(ply_body_mismatch("PLY\nformat ascii 1.0\nelement vertex 0\nend_header\n", &canonical), "");
  EXPECT_EQ(canonical.substr(0, 4), "ply\n");
  // A header that never ends (assimp read past its buffer on a binary one).
  EXPECT_EQ(ply_body_mismatch("ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + std::string(36, '\0')),
            "the PLY header has no end_header line (a file cut inside its header, or not a PLY)");
  // Through the importer: an input error naming the file and the counts.
  expect_input_error(write("short.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 1 3 2\n"),
                     "short.ply: the PLY header declares 4 vertex and 2 face elements");
}

TEST_F(MeshImport, CoordinatesThatOverflowSinglePrecisionAreNamedAsSuch) {
  // Near 1e38 squared lengths overflow float: this used to read "every
  // triangle has zero area".
  expect_input_error(write("huge.obj", "v 0 0 0\nv 1e38 0 0\nv 0 1e38 0\nf 1 2 3\n"),
                     "huge.obj: vertex 1 at (1e+38, 0, 0) has a coordinate beyond +-1e18: squared distances overflow "
                     "single precision");
  // Large but representable coordinates import (and normalise) as usual.
  const Mesh m = import_mesh(write("big.obj", "v 0 0 0\nv 1e17 0 0\nv 0 1e17 0\nf 1 2 3\n"));
  EXPECT_EQ(m.triangle_count(), 1u);
  EXPECT_NEAR(m.bounds().size().x, 1.0f, 1e-6f);
}

TEST_F(MeshImport, WarningsTravelWithTheMeshAndFixWindingReversesInwardFaces) {
  Mesh inward = fixture();
  reverse_winding(inward);
  const fs::path file = write("inward.obj", obj_text(inward));
  ImportReport report;
  const Mesh as_is = import_mesh(file, {}, &report);
  EXPECT_TRUE(report.sanity.wound_inward());
  ASSERT_EQ(as_is.warnings.size(), 1u);
  EXPECT_NE(as_is.warnings[0].find("faces are wound inward"), std::string::npos) << as_is.warnings[0];
  // Generated from the inward winding, the normals point inside: at the top
  // face (z = max) the normal points down.
  const auto top_normal_z = [](const Mesh& m) {
    float z = 0.0f;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      if (m.positions[i].z > m.bounds().max.z - 1e-6f && std::abs(m.normals[i].z) > 0.9f) z = m.normals[i].z;
    }
    return z;
  };
  EXPECT_LT(top_normal_z(as_is), 0.0f);
  ImportOptions fix;
  fix.fix_winding = true;
  const Mesh fixed = import_mesh(file, fix, &report);
  EXPECT_TRUE(report.fix.faces_reversed);
  EXPECT_GT(top_normal_z(fixed), 0.0f);
  ASSERT_EQ(fixed.warnings.size(), 1u);
  EXPECT_NE(fixed.warnings[0].find("reversed, as fix_winding asks"), std::string::npos);
  // Closed and outward (back faces may be culled) only once the faces point out.
  EXPECT_FALSE(as_is.closed_outward);
  EXPECT_TRUE(fixed.closed_outward);
  // A sound file has no warnings.
  const Mesh sound = import_mesh(write("outward.obj", obj_text(fixture())));
  EXPECT_TRUE(sound.warnings.empty());
  EXPECT_TRUE(sound.closed_outward);
  Mesh open = fixture();
  open.indices.resize(open.indices.size() - 3);
  EXPECT_FALSE(import_mesh(write("open.obj", obj_text(open))).closed_outward);
}

TEST_F(MeshImport, MeshesOverTheCapsAreUnsupported) {
  const fs::path file = write("cube.obj", obj_text(fixture()));  // 12 triangles, 8 vertices
  ImportOptions caps;
  caps.max_triangles = 11;
  try {
    import_mesh(file, caps);
    ADD_FAILURE() << "imported";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::unsupported);
    EXPECT_NE(std::string(e.what()).find("cube.obj: 12 faces as read, above the cap of 11 triangles"),
              std::string::npos) << e.what();
  }
  caps.max_triangles = 12;
  caps.max_vertices = 7;
  try {
    import_mesh(file, caps);
    ADD_FAILURE() << "imported";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::unsupported);
    EXPECT_NE(std::string(e.what()).find("12 triangles and 8 vertices after import, above the caps"),
              std::string::npos) << e.what();
  }
  caps.max_vertices = 8;
  EXPECT_EQ(import_mesh(file, caps).triangle_count(), 12u);  // at the caps: accepted
}

// A PLY's header count of faces meets the triangle cap before any face is
// read: over it is unsupported whether the body holds the faces or not (a
// body cut short is no longer the first thing said); at it, the body is
// checked and imported as before.
TEST_F(MeshImport, PlyFacesDeclaredOverTheCapAreUnsupportedFromTheHeader) {
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n1 1 0\n";
  std::uint64_t declared = 99;
  EXPECT_EQ(ply_body_mismatch(header + vertices, nullptr, &declared).substr(0, 24), "the PLY header declares ");
  EXPECT_EQ(declared, 2u);
  ImportOptions caps;
  caps.max_triangles = 1;
  for (const std::string& body : {vertices + "3 0 1 2\n3 1 3 2\n", vertices}) {
    try {
      import_mesh(write("two.ply", header + body), caps);
      ADD_FAILURE() << "imported";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::unsupported) << e.what();
      EXPECT_NE(std::string(e.what()).find("two.ply: 2 faces declared by its PLY header, above the cap of 1 triangles"),
                std::string::npos) << e.what();
    }
  }
  caps.max_triangles = 2;
  EXPECT_EQ(import_mesh(write("two.ply", header + vertices + "3 0 1 2\n3 1 3 2\n"), caps).triangle_count(), 2u);
  expect_input_error(write("two.ply", header + vertices), "the body ends inside face 1 of 2");
}

TEST_F(MeshImport, InvalidIndicesAreNamed) {
  expect_input_error(write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "");
}

}  // namespace
}  // namespace gooch::models
