#pragma once
// Procedural models, deterministic for a given tessellation: the smooth
// shapes the shading comparisons need (spheres, torus), fixtures with known
// edge counts (cube: 12 creases; open cylinder: two boundary loops), a
// mechanical part of the kind SIG98 illustrates (figures 9-11: flat faces,
// sharp creases, curved faces, holes), and a freeform model (the Utah teapot).
//
// Every generator gives analytic normals, split at creases, and orients each
// triangle counter-clockwise seen from the side its normals point to.

#include <string>
#include <string_view>
#include <vector>

#include "models/mesh.h"

namespace gooch::models {

// Unit sphere at the origin: `segments` around the z axis (longitude),
// `rings` from pole to pole. Normals are the analytic ones (the position).
Mesh uv_sphere(int segments = 64, int rings = 32);

// Unit sphere from a regular icosahedron, each face split 4-to-1
// `subdivisions` times (20 * 4^s triangles); vertices shared, normals analytic.
Mesh icosphere(int subdivisions = 3);

// Torus around the z axis: tube centre radius `major_radius`, tube radius
// `minor_radius` (< major_radius).
Mesh torus(int major_segments = 48, int minor_segments = 24, double major_radius = 1.0, double minor_radius = 0.35);

// Axis-aligned cube [-1, 1]^3, each face a `subdivisions` x `subdivisions`
// grid; 24 corner vertices with split normals (flat faces).
Mesh cube(int subdivisions = 1);

// Open cylinder (no caps) around the z axis, z in [-height/2, height/2]:
// `segments` around, `rings` bands along the axis. Its two rims are the only
// boundaries in the model set that are meant to be open.
Mesh open_cylinder(int segments = 48, int rings = 1, double radius = 1.0, double height = 2.0);

// A flanged, stepped shaft: a square flange plate 3 x 3 x 0.25 with four bolt
// holes, and a lathe-turned shaft (two diameters, 45-degree chamfers, flat
// step and end faces) standing on it along +z. `angular_samples` (a multiple of
// 8, >= 8) tessellates every circle. Closed (watertight by position).
Mesh flanged_shaft(int angular_samples = 48);

// The Utah teapot from Newell's 32 bicubic Bezier patches, each evaluated on a
// `grid` x `grid` quad grid, z up. Patches are welded where they meet; the
// spout tip and the gaps where handle and spout meet the body stay open.
Mesh teapot(int grid = 12);

struct ProceduralParams {
  // Tessellation level >= 1, the same meaning for every model: sphere and
  // torus 16L x 8L, icosphere L subdivisions, cube L x L per face, cylinder
  // 16L around and L bands, part 16L angular samples, teapot 4L per patch side.
  int level = 3;
  double torus_major_radius = 1.0;
  double torus_minor_radius = 0.35;
  double cylinder_radius = 1.0;
  double cylinder_height = 2.0;
};

// A numeric option of a procedural shape, as a suite names it
// (`model = { procedural = "torus", minor_radius = 0.2 }`).
struct ProceduralOption {
  std::string_view name;
  double ProceduralParams::*field;
  double lo, hi;  // the accepted range, closed
  std::string_view meaning;
};

// One shape: the table that the generators, the suite reader (at parse time)
// and docs/suite-format.md (through a test) share. Levels run 1..max_level:
// max_level is what the generator itself accepts, lowered where a higher
// level would pass about a million triangles (the icosphere's 8 subdivisions
// give 1.3M): the largest level of every shape renders (tested), all seven in
// 7.5 s and 0.55 GB at most (measured, `gooch render` at 16x16), far inside
// the mesh cap.
struct ProceduralShape {
  std::string_view name;
  std::vector<std::string_view> aliases;
  int max_level;
  std::vector<ProceduralOption> options;
  std::string_view description;
  // A rule across options (e.g. the torus's minor radius below its major
  // one): the first way params break it, or "" (null: no rule).
  std::string (*check)(const ProceduralParams& params);
  std::string_view rule;  // the rule in words, for the documentation
  Mesh (*make)(const ProceduralParams& params);
};

const std::vector<ProceduralShape>& procedural_shapes();
// The shape of a name or alias; null for an unknown one.
const ProceduralShape* find_procedural(std::string_view name);
// The option of a shape by name; null when the shape does not take it.
const ProceduralOption* find_option(const ProceduralShape& shape, std::string_view option);

// The names make_procedural accepts (every shape and alias), for messages.
const std::vector<std::string_view>& procedural_names();

// Why `params` do not suit the named shape (level outside 1..max_level, an
// option outside its range, a broken rule), or "" when they do. The option
// fields a shape does not take are not looked at.
std::string procedural_params_error(const ProceduralShape& shape, const ProceduralParams& params);

// "sphere" (= "uv_sphere"), "icosphere", "torus", "cube", "cylinder", "part"
// (= "flanged_shaft"), "teapot". Throws gooch::Error(ExitCode::input) for an
// unknown name (listing the valid ones) or parameters the shape's table
// refuses (procedural_params_error).
Mesh make_procedural(std::string_view name, const ProceduralParams& params = {});

// make_procedural without the suite's level cap (max_level): the level is
// checked by the shape's generator alone, so `gooch bench --scale` can sweep
// the icosphere to 9 subdivisions (5.2M triangles) while a suite stops at 8.
// Everything else is checked as make_procedural checks it, and the mesh is
// the one make_procedural builds at a level both accept. Throws
// gooch::Error(ExitCode::input) as make_procedural does, or the generator's
// refusal of the level (the icosphere's above 9; a shape whose generator has
// no cap of its own builds what it is asked, so the caller picks the level).
Mesh make_procedural_past_suite_levels(std::string_view name, const ProceduralParams& params);

// The shapes, their levels and options as the Markdown docs/suite-format.md
// holds (a test compares the two).
std::string procedural_table_markdown();

}  // namespace gooch::models
