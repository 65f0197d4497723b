#pragma once
// How a case finds its silhouettes (`edges.method` in a suite), as data.
// GL-free, so that suites, the ground truth and the renderer share it.
//
// - exact: per-view extraction on the CPU (models/edge_extraction.h: an edge
//   between a front- and a back-facing face) drawn as screen-space capsules
//   by harness/render/line_pass.h. The default, and what the ground truth
//   draws for every method.
// - The real-time methods of ITI (Gooch, Sloan, Gooch, Shirley, Riesenfeld,
//   "Interactive Technical Illustration", I3D 1999, section 4) after Rossignac
//   and van Emmerik (1992) and Raskar and Cohen ("Image Precision Silhouette
//   Edges", I3D 1999): the surface pass fills the front faces, then a second
//   pass draws the back faces in the line colour so that only the parts
//   next to a silhouette show past the front faces' depth
//   (harness/render/backface_silhouette_pass.h):
//   - backface_lines: back faces in line polygon mode, glLineWidth(width),
//     pulled forward with glPolygonOffset (GL_POLYGON_OFFSET_LINE);
//   - backface_offset: back faces filled, pulled forward with glPolygonOffset
//     (GL_POLYGON_OFFSET_FILL): Raskar and Cohen's translation.
//   Both find silhouettes only: creases and boundaries still come from the
//   precomputed edge lists, as in ITI.

#include <string>
#include <vector>

namespace gooch::scene {

enum class SilhouetteMethod { exact, backface_lines, backface_offset };

const char* to_string(SilhouetteMethod m);
// Every method's name, in enum order.
const std::vector<std::string>& silhouette_method_names();
// The method of that name; throws gooch::Error(ExitCode::usage) naming the
// value and the valid names.
SilhouetteMethod parse_silhouette_method(const std::string& s);

}  // namespace gooch::scene
