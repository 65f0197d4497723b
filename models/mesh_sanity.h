#pragma once
// What a user would want to know about a mesh before trusting its render:
// faces wound inward (a closed mesh whose signed volume is negative renders
// with cool and warm swapped, since the normals generated from the winding
// point inside, and with creases hidden or shown on the wrong side), faces
// duplicated with the opposite winding (a doubled surface: the two copies
// z-fight and every edge becomes a non-manifold crease line), edges with more
// than two faces, edges whose two faces disagree about the winding, and file
// normals that point against the winding.
//
// Topology is taken over positions welded within a millionth of the model's
// size (models::position_classes, as edge extraction does): split normals at
// one point are one vertex here, and an STL's unindexed triangles are seen as
// the surface they form.

#include <cstddef>
#include <string>
#include <vector>

#include "models/mesh.h"

namespace gooch::models {

struct MeshSanity {
  std::size_t triangles = 0;            // with three distinct positions (others are left out)
  std::size_t boundary_edges = 0;       // one face
  std::size_t non_manifold_edges = 0;   // more than two faces
  std::size_t inconsistent_edges = 0;   // two faces that both run the edge the same way
  std::size_t opposite_duplicates = 0;  // triangles repeating another's corners with the opposite winding
  std::size_t same_duplicates = 0;      // triangles repeating another's corners with the same winding
  // Sum over faces of a.(b x c)/6: the enclosed volume of a closed,
  // consistently wound mesh, negative when it is wound inward; relative to
  // the bounding box's volume so that the sign test is scale-free.
  double signed_volume = 0.0;
  double box_volume = 0.0;
  // Corners whose vertex normal points against their face's winding, out of
  // all corners (0 when the mesh has no normals).
  std::size_t normals_against_winding = 0, corners = 0;

  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
  // Closed, consistently wound, no repeated faces, and a volume clearly away
  // from zero: inside and outside are defined, so the sign of the volume says
  // unambiguously which way the faces are wound.
  bool orientation_known() const;
  bool wound_inward() const { return orientation_known() && signed_volume < 0.0; }
  // More than half the corners' normals point against the winding.
  bool normals_against() const { return corners > 0 && 2 * normals_against_winding > corners; }
};

MeshSanity check_mesh_sanity(const Mesh& mesh);

// What fix_winding did to a mesh.
struct WindingFix {
  bool asked = false;
  bool faces_reversed = false;    // the faces were wound inward
  bool normals_reversed = false;  // the file's normals pointed against the (outward) winding
};

// Applies fix_winding where it is unambiguous (orientation_known): faces
// wound inward are reversed, then normals pointing against the outward
// winding are negated. Leaves the mesh alone otherwise.
WindingFix fix_winding(Mesh& mesh, const MeshSanity& sanity);

// The warnings a user sees (console, results.json, JUnit, HTML) for what
// check_mesh_sanity found, and what fix_winding did or could not do; empty
// for a sound mesh.
std::vector<std::string> sanity_warnings(const MeshSanity& sanity, const WindingFix& fix);

// Reverses every triangle's winding (swaps its last two corners).
void reverse_winding(Mesh& mesh);
// Negates every vertex normal.
void reverse_normals(Mesh& mesh);

}  // namespace gooch::models
