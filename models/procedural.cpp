#include "models/procedural.h"

#include "models/mesh_sanity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "harness/core/error.h"
#include "models/mesh_adjacency.h"

namespace gooch::models {

namespace {

constexpr double kPi = std::numbers::pi;

// Collects vertices and triangles; each triangle is wound so its geometric
// normal agrees with its vertices' normals, which keeps the counter-clockwise
// rule in one place instead of in every generator's index arithmetic.
struct Builder {
  Mesh mesh;

  explicit Builder(std::string name) { mesh.name = std::move(name); }

  std::uint32_t vertex(const glm::dvec3& p, const glm::dvec3& n) {
    mesh.positions.emplace_back(p);
    mesh.normals.emplace_back(glm::normalize(n));
    return std::uint32_t(mesh.positions.size() - 1);
  }

  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
    const glm::dvec3 geometric = glm::cross(pb - pa, pc - pa);
    if (glm::dot(geometric, geometric) == 0.0) return;  // collapsed at a pole or an axis
    const glm::dvec3 shading = glm::dvec3(mesh.normals[a]) + glm::dvec3(mesh.normals[b]) + glm::dvec3(mesh.normals[c]);
    if (glm::dot(geometric, shading) < 0.0) std::swap(b, c);
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
  }

  // a-b-c-d around the quad.
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }

  // Joins two equally long rows of vertices with quads; `closed` wraps around.
  void strip(const std::vector<std::uint32_t>& lower, const std::vector<std::uint32_t>& upper, bool closed) {
    const std::size_t n = lower.size();
    for (std::size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
      const std::size_t j = (i + 1) % n;
      quad(lower[i], lower[j], upper[j], upper[i]);
    }
  }
};

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(ExitCode::input, what);
}

}  // namespace

Mesh uv_sphere(int segments, int rings) {
  if (segments < 3 || rings < 2) {
    throw Error(ExitCode::input, "uv_sphere: segments must be >= 3 and rings >= 2 (got " + std::to_string(segments) +
                                     ", " + std::to_string(rings) + ")");
  }
  Mesh m;
  m.name = "uv_sphere";
  const double pi = std::numbers::pi;
  for (int r = 0; r <= rings; ++r) {
    const double theta = pi * r / rings;  // from +z
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2.0 * pi * s / segments;
      const glm::dvec3 p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      m.positions.emplace_back(p);
      m.normals.emplace_back(p);
    }
  }
  const auto at = [&](int r, int s) { return std::uint32_t(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = at(r, s), b = at(r + 1, s), c = at(r + 1, s + 1), d = at(r, s + 1);
      if (r != 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (r != rings - 1) m.indices.insert(m.indices.end(), {d, b, c});
    }
  }
  return m;
}

Mesh icosphere(int subdivisions) {
  // 9 subdivisions are 5.2M triangles and 2.6M vertices, inside the mesh
  // caps (models/mesh.h); 10 would be 21M, past them.
  require(subdivisions >= 0 && subdivisions <= 9, "icosphere: subdivisions must be in 0..9 (got " +
                                                      std::to_string(subdivisions) + ")");
  Builder b("icosphere");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<glm::dvec3, 12> corners{{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}}};
  for (const glm::dvec3& c : corners) b.vertex(glm::normalize(c), c);
  std::vector<std::array<std::uint32_t, 3>> faces{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                  {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                  {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                  {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    // One midpoint a edge, numbered in the order the loop over faces meets
    // the edges (ab, bc, ca of each face), as a map of midpoints would.
    const EdgeGroups edges = group_edges_in_face_order(faces, std::uint32_t(b.mesh.positions.size()));
    const std::uint32_t base = std::uint32_t(b.mesh.positions.size());
    b.mesh.positions.reserve(base + edges.size());
    b.mesh.normals.reserve(base + edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const std::uint32_t h = edges.first[e];
      const std::array<std::uint32_t, 3>& f = faces[h / 3];
      const glm::dvec3 p = glm::normalize(glm::dvec3(b.mesh.positions[f[h % 3]]) +
                                          glm::dvec3(b.mesh.positions[f[(h % 3 + 1) % 3]]));
      b.vertex(p, p);
    }
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(faces.size() * 4);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const std::array<std::uint32_t, 3>& c = faces[f];
      const std::uint32_t ab = base + edges.edge_of[3 * f], bc = base + edges.edge_of[3 * f + 1],
                          ca = base + edges.edge_of[3 * f + 2];
      next.push_back({c[0], ab, ca});
      next.push_back({c[1], bc, ab});
      next.push_back({c[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  b.mesh.indices.reserve(3 * faces.size());
  for (const auto& f : faces) b.triangle(f[0], f[1], f[2]);
  return b.mesh;
}

Mesh torus(int major_segments, int minor_segments, double major_radius, double minor_radius) {
  require(major_segments >= 3 && minor_segments >= 3, "torus: segments must be >= 3 (got " +
                                                          std::to_string(major_segments) + ", " +
                                                          std::to_string(minor_segments) + ")");
  require(minor_radius > 0.0 && minor_radius < major_radius, "torus: need 0 < minor_radius < major_radius (got " +
                                                                 std::to_string(minor_radius) + ", " +
                                                                 std::to_string(major_radius) + ")");
  Builder b("torus");
  std::vector<std::vector<std::uint32_t>> rows;
  for (int i = 0; i < major_segments; ++i) {
    const double u = 2.0 * kPi * i / major_segments;
    const glm::dvec3 radial(std::cos(u), std::sin(u), 0.0);
    std::vector<std::uint32_t> row;
    for (int j = 0; j < minor_segments; ++j) {
      const double v = 2.0 * kPi * j / minor_segments;
      const glm::dvec3 n = radial * std::cos(v) + glm::dvec3(0, 0, std::sin(v));
      row.push_back(b.vertex(radial * major_radius + n * minor_radius, n));
    }
    rows.push_back(std::move(row));
  }
  for (int i = 0; i < major_segments; ++i) b.strip(rows[std::size_t(i)], rows[std::size_t((i + 1) % major_segments)], true);
  return b.mesh;
}

Mesh cube(int subdivisions) {
  require(subdivisions >= 1, "cube: subdivisions must be >= 1 (got " + std::to_string(subdivisions) + ")");
  Builder b("cube");
  const int n = subdivisions;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      glm::dvec3 normal(0.0);
      normal[axis] = side;
      const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
      std::vector<std::vector<std::uint32_t>> grid;
      for (int i = 0; i <= n; ++i) {
        std::vector<std::uint32_t> row;
        for (int j = 0; j <= n; ++j) {
          glm::dvec3 p = normal;
          p[u_axis] = -1.0 + 2.0 * i / n;
          p[v_axis] = -1.0 + 2.0 * j / n;
          row.push_back(b.vertex(p, normal));
        }
        grid.push_back(std::move(row));
      }
      for (int i = 0; i < n; ++i) b.strip(grid[std::size_t(i)], grid[std::size_t(i + 1)], false);
    }
  }
  return b.mesh;
}

Mesh open_cylinder(int segments, int rings, double radius, double height) {
  require(segments >= 3 && rings >= 1, "cylinder: segments must be >= 3 and rings >= 1 (got " +
                                           std::to_string(segments) + ", " + std::to_string(rings) + ")");
  require(radius > 0.0 && height > 0.0, "cylinder: radius and height must be > 0");
  Builder b("cylinder");
  std::vector<std::vector<std::uint32_t>> rows;
  for (int r = 0; r <= rings; ++r) {
    const double z = -0.5 * height + height * r / rings;
    std::vector<std::uint32_t> row;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * kPi * s / segments;
      const glm::dvec3 n(std::cos(phi), std::sin(phi), 0.0);
      row.push_back(b.vertex(n * radius + glm::dvec3(0, 0, z), n));
    }
    rows.push_back(std::move(row));
  }
  for (int r = 0; r < rings; ++r) b.strip(rows[std::size_t(r)], rows[std::size_t(r + 1)], true);
  return b.mesh;
}

Mesh flanged_shaft(int angular_samples) {
  require(angular_samples >= 8 && angular_samples % 8 == 0,
          "part: angular samples must be a multiple of 8, >= 8 (got " + std::to_string(angular_samples) + ")");
  Builder b("part");
  const int n = angular_samples;
  const double half_cell = 0.5, plate_bottom = 0.0, plate_top = 0.25, bolt_radius = 0.2;
  const double shaft_radius = 0.42;
  const glm::dvec3 up(0, 0, 1);
  const auto direction = [&](int j) {
    const double a = 2.0 * kPi * j / n;
    return glm::dvec3(std::cos(a), std::sin(a), 0.0);
  };
  // The cell's square outline sampled along the same rays as its circles, so
  // the corners (multiples of 45 degrees) are samples and neighbouring cells
  // sample their shared side at the same points: no T-junctions.
  const auto on_square = [&](int j) {
    const glm::dvec3 d = direction(j);
    return d * (half_cell / std::max(std::abs(d.x), std::abs(d.y)));
  };
  const auto ring = [&](const glm::dvec3& center, double radius, double z, const glm::dvec3& normal, bool square) {
    std::vector<std::uint32_t> row;
    for (int j = 0; j < n; ++j) {
      const glm::dvec3 p = center + (square ? on_square(j) : direction(j) * radius);
      row.push_back(b.vertex(glm::dvec3(p.x, p.y, z), normal));
    }
    return row;
  };
  const auto fan = [&](const glm::dvec3& center, double z, const glm::dvec3& normal) {
    const std::vector<std::uint32_t> outline = ring(center, 0.0, z, normal, true);
    const std::uint32_t middle = b.vertex(glm::dvec3(center.x, center.y, z), normal);
    for (int j = 0; j < n; ++j) b.triangle(middle, outline[std::size_t(j)], outline[std::size_t((j + 1) % n)]);
  };

  for (int cx = -1; cx <= 1; ++cx) {
    for (int cy = -1; cy <= 1; ++cy) {
      const glm::dvec3 center(cx * 2.0 * half_cell, cy * 2.0 * half_cell, 0.0);
      const bool bolt = cx != 0 && cy != 0, middle = cx == 0 && cy == 0;
      // Top face: a ring around a bolt hole or around the shaft's foot, else a fan.
      if (bolt || middle) {
        const double inner = bolt ? bolt_radius : shaft_radius;
        b.strip(ring(center, inner, plate_top, up, false), ring(center, 0.0, plate_top, up, true), true);
      } else {
        fan(center, plate_top, up);
      }
      // Bottom face and the bolt hole's wall (normals towards the hole's axis).
      if (bolt) {
        b.strip(ring(center, bolt_radius, plate_bottom, -up, false), ring(center, 0.0, plate_bottom, -up, true), true);
        std::vector<std::uint32_t> lower, upper;
        for (int j = 0; j < n; ++j) {
          const glm::dvec3 p = center + direction(j) * bolt_radius;
          lower.push_back(b.vertex(glm::dvec3(p.x, p.y, plate_bottom), -direction(j)));
          upper.push_back(b.vertex(glm::dvec3(p.x, p.y, plate_top), -direction(j)));
        }
        b.strip(lower, upper, true);
      } else {
        fan(center, plate_bottom, -up);
      }
      // Outer walls: the outline segments that lie on the plate's perimeter.
      for (int j = 0; j < n; ++j) {
        const glm::dvec3 p = center + on_square(j), q = center + on_square((j + 1) % n);
        const glm::dvec3 mid = 0.5 * (p + q);
        glm::dvec3 outward(0.0);
        if (std::abs(mid.x) > 1.5 - 1e-9) outward.x = mid.x > 0 ? 1 : -1;
        if (std::abs(mid.y) > 1.5 - 1e-9) outward.y = mid.y > 0 ? 1 : -1;
        if (outward == glm::dvec3(0.0)) continue;
        b.quad(b.vertex(glm::dvec3(p.x, p.y, plate_bottom), outward), b.vertex(glm::dvec3(q.x, q.y, plate_bottom), outward),
               b.vertex(glm::dvec3(q.x, q.y, plate_top), outward), b.vertex(glm::dvec3(p.x, p.y, plate_top), outward));
      }
    }
  }

  // The turned shaft: a profile (radius, height) revolved about z, each
  // segment its own band of vertices so every profile corner is a crease.
  const std::vector<glm::dvec2> profile{{shaft_radius, plate_top}, {shaft_radius, 0.85}, {0.37, 0.90}, {0.28, 0.90},
                                        {0.28, 1.50},              {0.23, 1.55},         {0.0, 1.55}};
  for (std::size_t s = 0; s + 1 < profile.size(); ++s) {
    const glm::dvec2 a = profile[s], c = profile[s + 1];
    const glm::dvec2 tangent = c - a;
    const glm::dvec2 outward = glm::normalize(glm::dvec2(tangent.y, -tangent.x));  // (radial, axial)
    std::vector<std::uint32_t> lower, upper;
    for (int j = 0; j < n; ++j) {
      const glm::dvec3 d = direction(j);
      const glm::dvec3 normal = d * outward.x + up * outward.y;
      lower.push_back(b.vertex(d * a.x + up * a.y, normal));
      upper.push_back(b.vertex(d * c.x + up * c.y, normal));
    }
    b.strip(lower, upper, true);
  }
  // Cells share outline vertices and the profile's end cap meets at the axis:
  // weld what coincides with the same normal, keeping the creases split.
  weld_vertices(b.mesh, {1e-6f, true, 1.0f});
  return b.mesh;
}

#include "models/teapot_patches.inc"

Mesh teapot(int grid) {
  require(grid >= 1 && grid <= 256, "teapot: grid must be in 1..256 (got " + std::to_string(grid) + ")");
  Builder b("teapot");
  const auto bernstein = [](double t, std::array<double, 4>& value, std::array<double, 4>& slope) {
    const double s = 1.0 - t;
    value = {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
    slope = {-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t};
  };
  for (const auto& patch : kTeapotPatches) {
    const auto control = [&](int i, int j) {
      const double* c = kTeapotControlPoints[patch[4 * i + j] - 1];
      return glm::dvec3(c[0], c[1], c[2]);
    };
    // Point and normal at (u, v); at a collapsed patch edge (the lid's knob
    // and the bottom's centre) the derivative cross product vanishes, so the
    // normal is taken a little inside the patch, where it is defined.
    const auto evaluate = [&](double u, double v, glm::dvec3& point, glm::dvec3& normal) {
      for (int attempt = 0; attempt < 2; ++attempt) {
        std::array<double, 4> bu, du, bv, dv;
        bernstein(u, bu, du);
        bernstein(v, bv, dv);
        glm::dvec3 p(0.0), pu(0.0), pv(0.0);
        for (int i = 0; i < 4; ++i) {
          for (int j = 0; j < 4; ++j) {
            const glm::dvec3 c = control(i, j);
            p += bu[std::size_t(i)] * bv[std::size_t(j)] * c;
            pu += du[std::size_t(i)] * bv[std::size_t(j)] * c;
            pv += bu[std::size_t(i)] * dv[std::size_t(j)] * c;
          }
        }
        if (attempt == 0) point = p;
        // Newell's patches are ordered so that dP/dv x dP/du points outward.
        normal = glm::cross(pv, pu);
        if (glm::length(normal) > 1e-9) return;
        u = std::clamp(u, 1e-3, 1.0 - 1e-3);
        v = std::clamp(v, 1e-3, 1.0 - 1e-3);
      }
      if (glm::length(normal) <= 1e-12) normal = point - glm::dvec3(0, 0, 1.5);
    };
    std::vector<std::vector<std::uint32_t>> rows;
    for (int i = 0; i <= grid; ++i) {
      std::vector<std::uint32_t> row;
      for (int j = 0; j <= grid; ++j) {
        glm::dvec3 p, nrm;
        evaluate(double(i) / grid, double(j) / grid, p, nrm);
        row.push_back(b.vertex(p, nrm));
      }
      rows.push_back(std::move(row));
    }
    for (int i = 0; i < grid; ++i) b.strip(rows[std::size_t(i)], rows[std::size_t(i + 1)], false);
  }
  // Patches meet along shared control rows: weld there, but keep the normals
  // split where neighbouring patches meet at an angle (handle and spout ends).
  weld_vertices(b.mesh, {1e-5f, true, 5.0f});
  drop_degenerate_triangles(b.mesh);
  return b.mesh;
}

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string torus_rule(const ProceduralParams& p) {
  if (p.torus_minor_radius < p.torus_major_radius) return "";
  return "minor_radius " + number_text(p.torus_minor_radius) + " must be below major_radius " +
         number_text(p.torus_major_radius) + " (the tube would cross the axis)";
}

}  // namespace

const std::vector<ProceduralShape>& procedural_shapes() {
  using P = ProceduralParams;
  static const std::vector<ProceduralShape> shapes{
      {"sphere", {"uv_sphere"}, 64, {}, "unit UV sphere, 16L segments x 8L rings", nullptr, "",
       [](const P& p) { return uv_sphere(16 * p.level, 8 * p.level); }},
      // icosphere(): 20 * 4^L triangles; the generator takes 9 (5.2M, for
      // `gooch bench --scale`: make_procedural_past_suite_levels), a suite 8.
      {"icosphere", {}, 8, {}, "unit sphere from an icosahedron, L subdivisions (20 * 4^L triangles)", nullptr, "",
       [](const P& p) { return icosphere(p.level); }},
      {"torus",
       {},
       64,
       {{"major_radius", &P::torus_major_radius, 1e-3, 1e3, "tube centre radius (default 1)"},
        {"minor_radius", &P::torus_minor_radius, 1e-3, 1e3, "tube radius (default 0.35)"}},
       "torus around z, 16L x 8L",
       &torus_rule,
       "minor_radius < major_radius",
       [](const P& p) { return torus(16 * p.level, 8 * p.level, p.torus_major_radius, p.torus_minor_radius); }},
      {"cube", {}, 64, {}, "cube [-1, 1]^3, L x L quads a face", nullptr, "", [](const P& p) { return cube(p.level); }},
      {"cylinder",
       {},
       64,
       {{"radius", &P::cylinder_radius, 1e-3, 1e3, "default 1"}, {"height", &P::cylinder_height, 1e-3, 1e3, "default 2"}},
       "open cylinder around z, 16L around, L bands",
       nullptr,
       "",
       [](const P& p) { return open_cylinder(16 * p.level, p.level, p.cylinder_radius, p.cylinder_height); }},
      {"part", {"flanged_shaft"}, 64, {}, "flanged, stepped shaft, 16L samples a circle", nullptr, "",
       [](const P& p) { return flanged_shaft(16 * p.level); }},
      // teapot() takes grids up to 256 (level 64), but level 64 is 4.2M
      // triangles: 12 s to build (welding dominates) and 1.5 GB with lines,
      // measured; level 32 is 1M, like the sphere's 64.
      {"teapot", {}, 32, {}, "Utah teapot, Newell's 32 patches, 4L x 4L quads a patch", nullptr, "",
       [](const P& p) { return teapot(4 * p.level); }},
  };
  return shapes;
}

const ProceduralShape* find_procedural(std::string_view name) {
  for (const ProceduralShape& s : procedural_shapes()) {
    if (s.name == name) return &s;
    for (std::string_view alias : s.aliases) {
      if (alias == name) return &s;
    }
  }
  return nullptr;
}

const ProceduralOption* find_option(const ProceduralShape& shape, std::string_view option) {
  for (const ProceduralOption& o : shape.options) {
    if (o.name == option) return &o;
  }
  return nullptr;
}

const std::vector<std::string_view>& procedural_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const ProceduralShape& s : procedural_shapes()) {
      n.push_back(s.name);
      n.insert(n.end(), s.aliases.begin(), s.aliases.end());
    }
    return n;
  }();
  return names;
}

std::string procedural_params_error(const ProceduralShape& shape, const ProceduralParams& params) {
  if (params.level < 1 || params.level > shape.max_level) {
    return "tessellation " + std::to_string(params.level) + " is outside 1.." + std::to_string(shape.max_level) +
           " for '" + std::string(shape.name) + "'";
  }
  for (const ProceduralOption& o : shape.options) {
    const double v = params.*o.field;
    if (!(v >= o.lo && v <= o.hi)) {
      return std::string(o.name) + " " + number_text(v) + " is outside [" + number_text(o.lo) + ", " +
             number_text(o.hi) + "]";
    }
  }
  return shape.check ? shape.check(params) : "";
}

namespace {

const ProceduralShape& named_shape(std::string_view name) {
  const ProceduralShape* shape = find_procedural(name);
  if (!shape) {
    std::string valid;
    for (std::string_view n : procedural_names()) valid += (valid.empty() ? "" : ", ") + std::string(n);
    throw Error(ExitCode::input, "unknown procedural model '" + std::string(name) + "'; valid names: " + valid);
  }
  return *shape;
}

Mesh generate(const ProceduralShape& shape, const ProceduralParams& params) {
  Mesh mesh = shape.make(params);
  const MeshSanity sanity = check_mesh_sanity(mesh);
  mesh.closed_outward = sanity.orientation_known() && !sanity.wound_inward();
  return mesh;
}

}  // namespace

Mesh make_procedural(std::string_view name, const ProceduralParams& params) {
  const ProceduralShape& shape = named_shape(name);
  if (const std::string why = procedural_params_error(shape, params); !why.empty()) {
    throw Error(ExitCode::input, "procedural model '" + std::string(name) + "': " + why);
  }
  return generate(shape, params);
}

Mesh make_procedural_past_suite_levels(std::string_view name, const ProceduralParams& params) {
  const ProceduralShape& shape = named_shape(name);
  // Every check but the suite's level cap; the generator checks the level.
  ProceduralParams within = params;
  within.level = std::min(params.level, shape.max_level);
  if (const std::string why = procedural_params_error(shape, within); !why.empty()) {
    throw Error(ExitCode::input, "procedural model '" + std::string(name) + "': " + why);
  }
  return generate(shape, params);
}

std::string procedural_table_markdown() {
  std::string t = "| name | also | levels | options | what |\n|---|---|---|---|---|\n";
  for (const ProceduralShape& s : procedural_shapes()) {
    std::string aliases, options;
    for (std::string_view a : s.aliases) aliases += (aliases.empty() ? "`" : ", `") + std::string(a) + "`";
    for (const ProceduralOption& o : s.options) {
      options += (options.empty() ? "`" : "; `") + std::string(o.name) + "` in [" + number_text(o.lo) + ", " +
                 number_text(o.hi) + "], " + std::string(o.meaning);
    }
    if (!s.rule.empty()) options += "; " + std::string(s.rule);
    t += "| `" + std::string(s.name) + "` | " + aliases + " | 1.." + std::to_string(s.max_level) + " | " + options +
         " | " + std::string(s.description) + " |\n";
  }
  return t;
}

}  // namespace gooch::models
