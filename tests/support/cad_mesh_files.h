#pragma once
// One mesh written the ways CAD tools write it, so that tests can show that
// every format gives the same mesh, creases and image: a closed prism over a
// 32-gon of integer lattice points near a circle of radius 20, height 10.
// Integer coordinates parse exactly in every text format (no reader's
// rounding can tell the files apart). Adjacent side faces meet at dihedral
// angles of at most 26.6 degrees (the lattice's rounding; below the 40-degree
// default crease angle), the caps meet the side at 90: exactly the 64 rim
// edges are creases. Triangles, in this order: the side (two a quad), the bottom fan,
// the top fan, all wound counter-clockwise seen from outside.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace gooch::testing {

struct LatticePrism {
  static constexpr int kSides = 32;
  static constexpr std::size_t kCreaseEdges = 2 * kSides;        // the two rims
  static constexpr std::size_t kTriangles = 4 * kSides;          // 2 a side quad, 1 a cap fan triangle each
  static constexpr std::size_t kCreaseVertices = 4 * kSides + 2;  // rim points twice (cap, side), two centres
  std::vector<std::array<float, 3>> positions;  // indexed: ring 0 (z = 0), ring 1 (z = 10), the two centres
  std::vector<std::array<std::uint32_t, 3>> triangles;

  LatticePrism() {
    for (int ring = 0; ring < 2; ++ring) {
      for (int i = 0; i < kSides; ++i) {
        const double a = 2.0 * 3.14159265358979323846 * i / kSides;
        positions.push_back({float(std::lround(20.0 * std::cos(a))), float(std::lround(20.0 * std::sin(a))),
                             float(10 * ring)});
      }
    }
    const std::uint32_t bottom = 2 * kSides, top = bottom + 1, n = kSides;
    positions.push_back({0.0f, 0.0f, 0.0f});
    positions.push_back({0.0f, 0.0f, 10.0f});
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t j = (i + 1) % n;
      triangles.push_back({i, j, n + j});
      triangles.push_back({i, n + j, n + i});
    }
    for (std::uint32_t i = 0; i < n; ++i) triangles.push_back({bottom, (i + 1) % n, i});
    for (std::uint32_t i = 0; i < n; ++i) triangles.push_back({top, n + i, n + (i + 1) % n});
  }

  std::array<float, 3> face_normal(std::size_t t) const {
    const auto& a = positions[triangles[t][0]];
    const auto& b = positions[triangles[t][1]];
    const auto& c = positions[triangles[t][2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
    const double len = std::sqrt(x * x + y * y + z * z);
    return {float(x / len), float(y / len), float(z / len)};
  }

  // As CAD tools write STL: each facet its normal and three corners.
  std::string binary_stl() const {
    std::string s(80, ' ');
    s.replace(0, 13, "lattice prism");
    append(s, std::uint32_t(triangles.size()));
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      for (float f : face_normal(t)) append(s, f);
      for (std::uint32_t v : triangles[t]) {
        for (float f : positions[v]) append(s, f);
      }
      append(s, std::uint16_t(0));
    }
    return s;
  }
  std::string ascii_stl() const {
    std::string s = "solid prism\n";
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const auto n = face_normal(t);
      s += "  facet normal " + text(n) + "\n    outer loop\n";
      for (std::uint32_t v : triangles[t]) s += "      vertex " + text(positions[v]) + "\n";
      s += "    endloop\n  endfacet\n";
    }
    return s + "endsolid prism\n";
  }
  // Indexed, without normals (binary little-endian).
  std::string binary_ply() const {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(positions.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& p : positions) {
      for (float f : p) append(s, f);
    }
    for (const auto& t : triangles) {
      append(s, std::uint8_t(3));
      for (std::uint32_t v : t) append(s, std::int32_t(v));
    }
    return s;
  }
  enum class ObjNormals { none, per_face };
  std::string obj(ObjNormals normals) const {
    std::string s;
    for (const auto& p : positions) s += "v " + text(p) + "\n";
    if (normals == ObjNormals::per_face) {
      for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto n = face_normal(t);
        s += "vn " + text(n) + "\n";
      }
    }
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const auto& f = triangles[t];
      if (normals == ObjNormals::per_face) {
        s += "f " + std::to_string(f[0] + 1) + "//" + std::to_string(t + 1) + " " + std::to_string(f[1] + 1) + "//" +
             std::to_string(t + 1) + " " + std::to_string(f[2] + 1) + "//" + std::to_string(t + 1) + "\n";
      } else {
        s += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
      }
    }
    return s;
  }

 private:
  template <typename T>
  static void append(std::string& s, T v) {
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    s.append(b, sizeof v);
  }
  // Three floats, each with the 9 significant digits that give its bits back.
  static std::string text(const std::array<float, 3>& v) {
    char b[96];
    std::snprintf(b, sizeof b, "%.9g %.9g %.9g", double(v[0]), double(v[1]), double(v[2]));
    return b;
  }
};

}  // namespace gooch::testing
