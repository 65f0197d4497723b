#include "models/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <sstream>
#include <span>

#include "harness/core/error.h"
#include "harness/core/parallel_for.h"
#include "models/mesh_adjacency.h"

namespace gooch::models {

Bounds Mesh::bounds() const {
  if (positions.empty()) return {};
  Bounds b{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())};
  for (const glm::vec3& p : positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

namespace {

std::string vec_text(const glm::vec3& v) {
  std::ostringstream s;
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

glm::dvec3 face_cross(const Mesh& m, std::size_t t) {
  const glm::dvec3 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]),
      c(m.positions[m.indices[3 * t + 2]]);
  return glm::cross(b - a, c - a);  // length = twice the area
}

}  // namespace

void validate_mesh(const Mesh& mesh) {
  const std::string& name = mesh.name.empty() ? std::string("<unnamed mesh>") : mesh.name;
  if (mesh.indices.empty() || mesh.positions.empty()) {
    throw Error(ExitCode::input, name + ": empty mesh (" + std::to_string(mesh.positions.size()) + " vertices, " +
                                     std::to_string(mesh.indices.size() / 3) + " triangles); expected at least one triangle");
  }
  if (mesh.indices.size() % 3 != 0) {
    throw Error(ExitCode::input, name + ": " + std::to_string(mesh.indices.size()) +
                                     " triangle indices, expected a multiple of 3");
  }
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) {
    throw Error(ExitCode::input, name + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                                     std::to_string(mesh.positions.size()) + " vertices, expected one per vertex");
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    if (!finite(p)) {
      throw Error(ExitCode::input, name + ": vertex " + std::to_string(i) + " has a non-finite position " + vec_text(p));
    }
    if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > kMaxCoordinate) {
      throw Error(ExitCode::input, name + ": vertex " + std::to_string(i) + " at " + vec_text(p) +
                                       " has a coordinate beyond +-1e18: squared distances overflow single precision "
                                       "there (every triangle would measure zero area); rescale the model");
    }
  }
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    if (!finite(mesh.normals[i])) {
      throw Error(ExitCode::input, name + ": vertex " + std::to_string(i) + " has a non-finite normal " +
                                       vec_text(mesh.normals[i]));
    }
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      throw Error(ExitCode::input, name + ": triangle " + std::to_string(i / 3) + " corner " + std::to_string(i % 3) +
                                       " has vertex index " + std::to_string(mesh.indices[i]) + ", but the mesh has " +
                                       std::to_string(mesh.positions.size()) + " vertices");
    }
  }
}

std::size_t drop_degenerate_triangles(Mesh& mesh, double relative_area) {
  const Bounds b = mesh.bounds();
  const double diagonal = glm::length(glm::dvec3(b.max) - glm::dvec3(b.min));  // in double: no overflow
  const double min_twice_area = 2.0 * relative_area * diagonal * diagonal;
  std::vector<std::uint32_t> kept;
  kept.reserve(mesh.indices.size());
  std::size_t dropped = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const double twice_area = glm::length(face_cross(mesh, t));
    if (!(twice_area > min_twice_area)) {
      ++dropped;
      continue;
    }
    kept.insert(kept.end(), mesh.indices.begin() + std::ptrdiff_t(3 * t), mesh.indices.begin() + std::ptrdiff_t(3 * t + 3));
  }
  mesh.indices = std::move(kept);
  return dropped;
}

std::vector<std::uint32_t> position_classes(const std::vector<glm::vec3>& positions, float tolerance) {
  return weld_by_position(positions, tolerance);
}

std::size_t weld_vertices(Mesh& mesh, const WeldOptions& options) {
  const bool with_normals = options.keep_split_normals && mesh.normals.size() == mesh.positions.size();
  const float min_cos = std::cos(glm::radians(options.normal_tolerance_degrees));
  const std::vector<std::uint32_t> remap =
      weld_by_position(mesh.positions, options.tolerance, with_normals ? &mesh.normals : nullptr, min_cos);
  // Compact: keep representatives that a triangle uses, in first-use order.
  constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> compact(mesh.positions.size(), unused);
  std::vector<glm::vec3> positions, normals;
  for (std::uint32_t& index : mesh.indices) {
    const std::uint32_t rep = remap[index];
    if (compact[rep] == unused) {
      compact[rep] = std::uint32_t(positions.size());
      positions.push_back(mesh.positions[rep]);
      if (!mesh.normals.empty()) normals.push_back(mesh.normals[rep]);
    }
    index = compact[rep];
  }
  const std::size_t removed = mesh.positions.size() - positions.size();
  mesh.positions = std::move(positions);
  mesh.normals = std::move(normals);
  return removed;
}

bool interpolated_normals_can_vanish(const Mesh& mesh) {
  // A weighted sum w0*n0 + w1*n1 + w2*n2 (w >= 0, sum 1) of unit normals all
  // within a half-space {x : dot(c, x) >= m} has dot(c, sum) >= m, so its
  // length is at least m; c is the normals' mean direction.
  constexpr double kMargin = 1e-3;
  const auto any_in = [&](std::size_t first, std::size_t last) {  // triangles [first, last)
    for (std::size_t t = 3 * first; t < 3 * last; t += 3) {
      std::array<glm::dvec3, 3> n;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = mesh.indices[t + std::size_t(k)];
        if (i >= mesh.normals.size()) return true;
        const glm::dvec3 v(mesh.normals[i]);
        const double len = glm::length(v);
        if (!std::isfinite(len) || len < 1e-12) return true;
        n[std::size_t(k)] = v / len;
      }
      const glm::dvec3 sum = n[0] + n[1] + n[2];
      const double len = glm::length(sum);
      if (!(len > 1e-12)) return true;
      const glm::dvec3 c = sum / len;
      for (const glm::dvec3& v : n) {
        if (!(glm::dot(c, v) >= kMargin)) return true;
      }
    }
    return false;
  };
  // A 5.12M-triangle mesh took about 100 ms here on one core, on the main
  // thread before its first draw, while the other core idled: bands on the
  // hardware's threads (harness/core/parallel_for.h), the same test a
  // triangle.
  const std::vector<char> found = band_results(mesh.indices.size() / 3, [&](std::size_t first, std::size_t last) {
    return char(any_in(first, last) ? 1 : 0);
  });
  return std::find(found.begin(), found.end(), 1) != found.end();
}

void compute_crease_normals(Mesh& mesh, double crease_angle_degrees, float weld_tolerance) {
  const std::vector<std::uint32_t> classes = position_classes(mesh.positions, weld_tolerance);
  const std::size_t faces = mesh.triangle_count();
  std::vector<glm::dvec3> weighted(faces), unit(faces);
  for (std::size_t t = 0; t < faces; ++t) {
    weighted[t] = face_cross(mesh, t);
    const double len = glm::length(weighted[t]);
    unit[t] = len > 0.0 ? weighted[t] / len : glm::dvec3(0.0);
  }
  // Corners grouped by position class, in corner order (a counting sort).
  std::vector<std::uint32_t> class_begin(mesh.positions.size() + 1, 0);
  for (std::uint32_t index : mesh.indices) ++class_begin[std::size_t(classes[index]) + 1];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) class_begin[v + 1] += class_begin[v];
  std::vector<std::uint32_t> grouped(mesh.indices.size());
  {
    std::vector<std::uint32_t> fill(class_begin.begin(), class_begin.end() - 1);
    for (std::uint32_t c = 0; c < mesh.indices.size(); ++c) grouped[fill[classes[mesh.indices[c]]]++] = c;
  }

  const double min_cos = std::cos(glm::radians(crease_angle_degrees));
  std::vector<glm::vec3> positions, normals;
  std::vector<std::uint32_t> indices(mesh.indices.size());
  // Iterate classes in corner order so the output is deterministic.
  std::vector<bool> done(mesh.positions.size(), false);
  for (std::uint32_t first = 0; first < mesh.indices.size(); ++first) {
    const std::uint32_t cls = classes[mesh.indices[first]];
    if (done[cls]) continue;
    done[cls] = true;
    const std::span<const std::uint32_t> corners(grouped.data() + class_begin[cls], grouped.data() + class_begin[cls + 1]);
    const std::size_t start = positions.size();
    for (std::uint32_t c : corners) {
      const glm::dvec3& own = unit[c / 3];
      glm::dvec3 sum(0.0);
      for (std::uint32_t other : corners) {
        // A degenerate face (zero normal) takes the plain average of its neighbours.
        if (own == glm::dvec3(0.0) || glm::dot(own, unit[other / 3]) >= min_cos) sum += weighted[other / 3];
      }
      const double len = glm::length(sum);
      const glm::vec3 n = len > 0.0 ? glm::vec3(sum / len) : glm::vec3(own == glm::dvec3(0.0) ? glm::dvec3(0, 0, 1) : own);
      std::uint32_t vertex = std::uint32_t(positions.size());
      for (std::size_t v = start; v < positions.size(); ++v) {
        if (glm::dot(normals[v], n) > 1.0f - 1e-6f) {
          vertex = std::uint32_t(v);
          break;
        }
      }
      if (vertex == positions.size()) {
        positions.push_back(mesh.positions[mesh.indices[c]]);
        normals.push_back(n);
      }
      indices[c] = vertex;
    }
  }
  mesh.positions = std::move(positions);
  mesh.normals = std::move(normals);
  mesh.indices = std::move(indices);
}

void normalize_to_unit_box(Mesh& mesh) {
  const Bounds b = mesh.bounds();
  const glm::vec3 size = b.size();
  const float extent = std::max({size.x, size.y, size.z});
  if (!(extent > 0.0f) || !std::isfinite(extent)) {
    throw Error(ExitCode::input, mesh.name + ": bounding box of extent " + std::to_string(extent) +
                                     " cannot be scaled to a unit box (all vertices coincide?)");
  }
  const glm::vec3 center = b.center();
  const float scale = 1.0f / extent;
  for (glm::vec3& p : mesh.positions) p = (p - center) * scale;
  mesh.source_transform = mesh.source_transform * glm::translate(glm::dmat4(1.0), glm::dvec3(center)) *
                          glm::scale(glm::dmat4(1.0), glm::dvec3(double(extent)));
}

}  // namespace gooch::models
