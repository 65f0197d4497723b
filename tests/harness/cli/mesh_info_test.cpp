// gooch mesh-info end to end: one mesh whose every count is known by
// construction (tests/support/cad_mesh_files.h: a closed prism of 128
// triangles over 66 points, 192 edges, 64 of them rim creases at 90 degrees),
// as an STL, with its facet normals asked for, and opened (a cap left out).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/reliability/gooch_process.h"
#include "tests/support/cad_mesh_files.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;

class MeshInfo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch-mesh-info-" + std::to_string(getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  }
  nlohmann::json info(const std::vector<std::string>& args) {
    const testing::GoochRun r = testing::run_gooch(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  fs::path dir;
};

using testing::LatticePrism;

TEST_F(MeshInfo, CountsEdgesWindingBoundsAndNormalsOfAnStl) {
  const std::string stl = write("prism.stl", LatticePrism().binary_stl());
  const nlohmann::json j = info({"mesh-info", stl, "--json"});
  EXPECT_EQ(j["reader"], "gooch's binary STL reader");
  EXPECT_EQ(j["triangles"]["read"], LatticePrism::kTriangles);
  EXPECT_EQ(j["triangles"]["drawn"], LatticePrism::kTriangles);
  EXPECT_EQ(j["vertices"]["read"], 2 * LatticePrism::kSides + 2);  // the distinct points
  EXPECT_EQ(j["vertices"]["after_weld"], LatticePrism::kCreaseVertices);
  EXPECT_EQ(j["vertices"]["positions"], 2 * LatticePrism::kSides + 2);
  EXPECT_EQ(j["edges"]["total"], 3 * LatticePrism::kTriangles / 2);  // closed: each edge two faces
  EXPECT_EQ(j["edges"]["boundary"], 0);
  EXPECT_EQ(j["edges"]["crease"], LatticePrism::kCreaseEdges);
  EXPECT_EQ(j["edges"]["crease_dihedral"], LatticePrism::kCreaseEdges);
  EXPECT_EQ(j["edges"]["crease_split_normals"], 0);
  EXPECT_EQ(j["edges"]["non_manifold"], 0);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["winding"], "outward");
  EXPECT_EQ(j["bounding_box"]["min"], nlohmann::json::parse("[-20.0, -20.0, 0.0]"));
  EXPECT_EQ(j["bounding_box"]["max"], nlohmann::json::parse("[20.0, 20.0, 10.0]"));
  EXPECT_EQ(j["normals"]["source"], "generated_stl_facets");
  EXPECT_NE(j["normals"]["why"].get<std::string>().find("one normal per facet"), std::string::npos);
  EXPECT_TRUE(j["warnings"].empty());
  EXPECT_GE(j["seconds"]["import"].get<double>(), 0.0);

  // The facets, asked for: every edge between faces not coplanar splits them.
  const nlohmann::json f = info({"mesh-info", stl, "--json", "--normals", "file"});
  EXPECT_EQ(f["reader"], "assimp");
  EXPECT_EQ(f["normals"]["source"], "file_per_face");
  EXPECT_GT(f["edges"]["crease_split_normals"].get<int>(), 0);
  EXPECT_EQ(f["edges"]["crease"].get<int>(), LatticePrism::kCreaseEdges + f["edges"]["crease_split_normals"].get<int>());

  // The text form says the same.
  const testing::GoochRun text = testing::run_gooch({"mesh-info", stl});
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("triangles   128 read, 0 of zero area dropped, 128 drawn"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("edges       192: 0 boundary, 64 crease"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("surface     closed, wound outward"), std::string::npos) << text.out;
}

TEST_F(MeshInfo, AnOpenMeshHasBoundariesAndNoKnownWinding) {
  // The OBJ without its last 32 faces: the top cap.
  std::string obj = LatticePrism().obj(LatticePrism::ObjNormals::none);
  for (int i = 0; i < LatticePrism::kSides; ++i) obj.erase(obj.rfind("f "));
  const nlohmann::json j = info({"mesh-info", write("open.obj", obj), "--json"});
  EXPECT_EQ(j["reader"], "assimp");
  EXPECT_EQ(j["triangles"]["drawn"], LatticePrism::kTriangles - LatticePrism::kSides);
  EXPECT_EQ(j["edges"]["boundary"], LatticePrism::kSides);
  EXPECT_EQ(j["edges"]["crease"], LatticePrism::kSides);  // the bottom rim
  EXPECT_EQ(j["closed"], false);
  EXPECT_EQ(j["winding"], "unknown (the mesh is not closed)");
  EXPECT_EQ(j["normals"]["source"], "generated_none_in_file");
}

TEST_F(MeshInfo, AMissingFileIsAnInputErrorNamingIt) {
  const testing::GoochRun r = testing::run_gooch({"mesh-info", (dir / "absent.stl").string()});
  EXPECT_EQ(r.code, 6);
  EXPECT_NE(r.err.find("absent.stl"), std::string::npos) << r.err;
  EXPECT_EQ(testing::run_gooch({"mesh-info", (dir / "absent.stl").string(), "--normals", "smooth"}).code, 5);
}

}  // namespace
}  // namespace gooch
