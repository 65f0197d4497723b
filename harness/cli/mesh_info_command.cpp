// gooch mesh-info: what a user asks of a mesh file when its render looks
// wrong, from the same import and edge classification a suite case uses
// (models/mesh_import.h, models/edge_extraction.h): its triangles and
// vertices before and after the weld, its boundary, crease and non-manifold
// edges, whether it is closed and which way it is wound, its bounding box in
// the file's units, which normals shade it and why, the sanity warnings, and
// how long the import and the edges took. No GL.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "harness/cli/commands.h"
#include "harness/core/error.h"
#include "harness/core/files.h"
#include "models/edge_extraction.h"
#include "models/mesh_import.h"

namespace gooch::cli {

namespace {

struct MeshInfoOptions {
  std::string file;
  bool json = false;
  std::string normals = "auto";
  double crease_angle = 40.0;
};

const char* source_name(models::NormalsSource s) {
  switch (s) {
    case models::NormalsSource::file: return "file";
    case models::NormalsSource::file_asked: return "file_per_face";
    case models::NormalsSource::none_in_file: return "generated_none_in_file";
    case models::NormalsSource::stl_facets: return "generated_stl_facets";
    case models::NormalsSource::per_face: return "generated_per_face";
    case models::NormalsSource::asked: return "generated_asked";
  }
  return "";
}

// "outward", "inward", or why it is not known.
std::string winding(const models::MeshSanity& s) {
  if (s.orientation_known()) return s.wound_inward() ? "inward" : "outward";
  if (s.inconsistent_edges > 0) return "inconsistent (faces disagree about the winding)";
  if (!s.closed()) return "unknown (the mesh is not closed)";
  if (s.opposite_duplicates + s.same_duplicates > 0) return "unknown (repeated triangles)";
  return "unknown (the mesh encloses no clear volume)";
}

}  // namespace

Run add_mesh_info_command(CLI::App& app) {
  auto o = std::make_shared<MeshInfoOptions>();
  app.add_option("file", o->file, "the mesh file (OBJ, PLY, STL, glTF/GLB)")->required();
  app.add_flag("--json", o->json, "print JSON instead of text");
  app.add_option("--normals", o->normals, "which normals shade it, as the suite key model.normals")
      ->check(CLI::IsMember({"auto", "file", "generate"}));
  app.add_option("--crease-angle", o->crease_angle,
                 "degrees above which faces meet at a crease, as the suite key edges.crease_angle (default 40)")
      ->check(CLI::Range(0.0, 180.0));
  return [o]() {
    if (!(o->crease_angle >= 0.0 && o->crease_angle <= 180.0)) {  // NaN passes CLI::Range
      throw Error(ExitCode::usage, "--crease-angle: expected degrees in [0, 180]");
    }
    using clock = std::chrono::steady_clock;
    models::ImportOptions options;
    options.crease_angle_degrees = o->crease_angle;
    options.normals = o->normals == "file"       ? models::NormalsPolicy::file
                      : o->normals == "generate" ? models::NormalsPolicy::generate
                                                 : models::NormalsPolicy::automatic;
    models::ImportReport report;
    const auto t0 = clock::now();
    const models::Mesh mesh = models::import_mesh(o->file, options, &report);
    const auto t1 = clock::now();
    models::EdgeOptions edge_options;
    edge_options.crease_angle_degrees = o->crease_angle;
    const models::EdgeClassification edges = models::classify_edges(mesh, edge_options);
    const auto t2 = clock::now();
    const double import_s = std::chrono::duration<double>(t1 - t0).count();
    const double edges_s = std::chrono::duration<double>(t2 - t1).count();

    std::size_t dihedral = 0;
    for (std::uint32_t i : edges.crease_edges) dihedral += edges.edges[i].dihedral_crease ? 1 : 0;
    // The bounding box in the file's own units (the mesh is normalised).
    const models::Bounds unit = mesh.bounds();
    const glm::dvec3 lo(mesh.source_transform * glm::dvec4(glm::dvec3(unit.min), 1.0));
    const glm::dvec3 hi(mesh.source_transform * glm::dvec4(glm::dvec3(unit.max), 1.0));
    const models::MeshSanity& s = report.sanity;
    const std::string why = models::describe(report.normals, o->crease_angle);
    const std::uint64_t bytes = std::filesystem::file_size(o->file);

    if (o->json) {
      nlohmann::json j;
      j["file"] = o->file;
      j["bytes"] = bytes;
      j["reader"] = report.reader;
      j["triangles"] = {{"read", report.triangles_read},
                        {"zero_area_dropped", report.degenerate_triangles_dropped},
                        {"drawn", mesh.triangle_count()}};
      j["vertices"] = {{"read", report.vertices_read},
                       {"after_weld", mesh.positions.size()},
                       {"positions", edges.positions.size()}};
      j["edges"] = {{"total", edges.edges.size()},
                    {"boundary", edges.boundary_edges.size()},
                    {"crease", edges.crease_edges.size()},
                    {"crease_dihedral", dihedral},
                    {"crease_split_normals", edges.split_normal_edge_count},
                    {"non_manifold", edges.non_manifold_edge_count},
                    {"crease_angle_degrees", o->crease_angle}};
      j["closed"] = s.closed();
      j["winding"] = winding(s);
      j["bounding_box"] = {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}};
      j["normals"] = {{"source", source_name(report.normals)}, {"why", why}};
      j["warnings"] = mesh.warnings;
      j["seconds"] = {{"import", import_s}, {"edges", edges_s}};
      std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
      return 0;
    }
    std::printf("file        %s (%s, read by %s)\n", o->file.c_str(), describe_size(bytes).c_str(),
                report.reader.c_str());
    std::printf("triangles   %zu read, %zu of zero area dropped, %zu drawn\n", report.triangles_read,
                report.degenerate_triangles_dropped, mesh.triangle_count());
    std::printf("vertices    %zu read, %zu after the weld (%zu distinct positions)\n", report.vertices_read,
                mesh.positions.size(), edges.positions.size());
    std::printf("edges       %zu: %zu boundary, %zu crease (%zu above %g degrees, %zu split normals only, %zu non-manifold)\n",
                edges.edges.size(), edges.boundary_edges.size(), edges.crease_edges.size(), dihedral, o->crease_angle,
                edges.split_normal_edge_count, edges.non_manifold_edge_count);
    std::printf("surface     %s, wound %s\n", s.closed() ? "closed" : "open", winding(s).c_str());
    std::printf("bounds      (%g, %g, %g) to (%g, %g, %g), size (%g, %g, %g)\n", lo.x, lo.y, lo.z, hi.x, hi.y, hi.z,
                hi.x - lo.x, hi.y - lo.y, hi.z - lo.z);
    std::printf("normals     %s\n", why.c_str());
    std::printf("warnings    %zu\n", mesh.warnings.size());
    for (const std::string& w : mesh.warnings) std::printf("  warning: %s\n", w.c_str());
    std::printf("time        import %.3f s, edges %.3f s\n", import_s, edges_s);
    return 0;
  };
}

}  // namespace gooch::cli
