#include "models/mesh_adjacency.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

namespace gooch::models {

namespace {

// Stable LSD radix sort of (key, payload) pairs, 11 bits a pass, passes over
// digits that every key shares skipped. Stable, so pairs handed in by
// increasing payload come out ordered by (key, payload).
void radix_sort(std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>& payload, int key_bits) {
  constexpr int kDigitBits = 11;
  constexpr std::size_t kBuckets = std::size_t(1) << kDigitBits;
  const std::size_t n = keys.size();
  std::vector<std::uint64_t> keys2(n);
  std::vector<std::uint32_t> payload2(n);
  std::vector<std::size_t> histogram(kBuckets);
  for (int shift = 0; shift < key_bits; shift += kDigitBits) {
    std::fill(histogram.begin(), histogram.end(), 0);
    for (std::uint64_t k : keys) ++histogram[(k >> shift) & (kBuckets - 1)];
    if (std::find(histogram.begin(), histogram.end(), n) != histogram.end()) continue;  // one digit: nothing moves
    std::size_t sum = 0;
    for (std::size_t& h : histogram) {
      const std::size_t c = h;
      h = sum;
      sum += c;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = histogram[(keys[i] >> shift) & (kBuckets - 1)]++;
      keys2[at] = keys[i];
      payload2[at] = payload[i];
    }
    keys.swap(keys2);
    payload.swap(payload2);
  }
}

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

std::vector<std::uint32_t> weld_by_position(const std::vector<glm::vec3>& positions, float tolerance,
                                            const std::vector<glm::vec3>* normals, float min_normal_cos) {
  const std::size_t n = positions.size();
  std::vector<std::uint32_t> classes(n);
  for (std::uint32_t i = 0; i < n; ++i) classes[i] = i;
  if (n < 2 || !(tolerance >= 0.0f) || !std::isfinite(tolerance)) return classes;

  float extent = 0.0f;
  for (const glm::vec3& p : positions) {
    if (finite(p)) extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  }
  // Cells 128 times the tolerance (and never below 1.28e-5 of the extent, so
  // that at zero tolerance the cell numbers stay small): a vertex lies within
  // the tolerance of a cell face with probability about 6/128, and only then
  // is a neighbouring cell looked at. |coordinate| / cell < 2^17, so three
  // cell numbers pack into a 54-bit key without aliasing.
  const double cell = 128.0 * std::max(double(tolerance), 1e-7 * (1.0 + double(extent)));
  // Where float distance() can still call two points near: a coordinate
  // difference a little above the tolerance (rounding), or below 4e-23
  // (its square underflows to 0).
  const double reach = double(tolerance) * (1.0 + 1e-6) + 1e-22;
  const auto cell_of = [&](double v) { return std::int64_t(std::floor(v / cell)); };

  std::array<std::int64_t, 3> lo{std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max(),
                                 std::numeric_limits<std::int64_t>::max()};
  std::array<std::int64_t, 3> hi{std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min(),
                                 std::numeric_limits<std::int64_t>::min()};
  for (const glm::vec3& p : positions) {
    if (!finite(p)) continue;
    for (int a = 0; a < 3; ++a) {
      // The neighbouring cells a query may look at are inside the key space too.
      lo[std::size_t(a)] = std::min(lo[std::size_t(a)], cell_of(double(p[a])) - 1);
      hi[std::size_t(a)] = std::max(hi[std::size_t(a)], cell_of(double(p[a])) + 1);
    }
  }
  for (int a = 0; a < 3; ++a) {
    // No finite position at all (a PLY body of NaNs, read before validation:
    // fuzz_mesh_import): an empty range, not max - min.
    if (lo[std::size_t(a)] > hi[std::size_t(a)]) lo[std::size_t(a)] = hi[std::size_t(a)] = 0;
  }
  std::array<int, 3> bits{};
  for (int a = 0; a < 3; ++a) {
    bits[std::size_t(a)] = int(std::bit_width(std::uint64_t(hi[std::size_t(a)] - lo[std::size_t(a)])));
  }
  const auto key_of = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    return std::uint64_t(x - lo[0]) | (std::uint64_t(y - lo[1]) << bits[0]) |
           (std::uint64_t(z - lo[2]) << (bits[0] + bits[1]));
  };

  // Keys in index order; the payload carries, in its top bit, whether the
  // vertex lies within reach of a face of its cell (it may then have
  // neighbours in the next cell), so the pass over the sorted keys can tell
  // the vertices that need a search without touching their positions.
  constexpr std::uint32_t kSpills = 0x80000000u;
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> order;
  keys.reserve(n);
  order.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::vec3& p = positions[i];
    if (!finite(p)) continue;  // a non-finite vertex is its own class
    std::array<std::int64_t, 3> own{};
    bool spills = false;
    for (int a = 0; a < 3; ++a) {
      const double v = double(p[a]);
      own[std::size_t(a)] = cell_of(v);
      spills = spills || cell_of(v - reach) != own[std::size_t(a)] || cell_of(v + reach) != own[std::size_t(a)];
    }
    keys.push_back(key_of(own[0], own[1], own[2]));
    order.push_back(i | (spills ? kSpills : 0u));
  }
  radix_sort(keys, order, bits[0] + bits[1] + bits[2]);
  const std::size_t m = keys.size();
  // A vertex alone in its cell and far from the cell's faces has no
  // neighbour: it stays its own class, and the sorted pass never looks at
  // it again. The others are searched in index order (each one's class
  // depends on the lower-numbered ones), through their sorted position and
  // the start of their cell's run.
  std::vector<std::uint32_t> sorted_at(n, UINT32_MAX), run_start(n, 0);
  std::size_t searched = 0;
  for (std::size_t q = 0; q < m;) {
    std::size_t e = q + 1;
    while (e < m && keys[e] == keys[q]) ++e;
    for (std::size_t r = q; r < e; ++r) {
      if (e - q > 1 || (order[r] & kSpills)) {
        sorted_at[order[r] & ~kSpills] = std::uint32_t(r);
        run_start[order[r] & ~kSpills] = std::uint32_t(q);
        ++searched;
      }
      order[r] &= ~kSpills;
    }
    q = e;
  }

  const auto acceptable = [&](std::uint32_t j, std::uint32_t i) {
    if (classes[j] != j || !(glm::distance(positions[j], positions[i]) <= tolerance)) return false;
    return !normals || glm::dot((*normals)[j], (*normals)[i]) >= min_normal_cos;
  };
  for (std::uint32_t i = 0; searched > 0 && i < n; ++i) {
    const std::uint32_t q = sorted_at[i];
    if (q == UINT32_MAX) continue;
    --searched;
    std::uint32_t best = i;
    // Its own cell: the run before it holds the lower-numbered vertices there, in order.
    for (std::uint32_t r = run_start[i]; r < q; ++r) {
      if (acceptable(order[r], i)) {
        best = order[r];
        break;
      }
    }
    const glm::vec3& p = positions[i];
    std::array<std::int64_t, 3> own{}, from{}, to{};
    bool spills = false;
    for (int a = 0; a < 3; ++a) {
      const double v = double(p[a]);
      own[std::size_t(a)] = cell_of(v);
      from[std::size_t(a)] = cell_of(v - reach);
      to[std::size_t(a)] = cell_of(v + reach);
      spills = spills || from[std::size_t(a)] != own[std::size_t(a)] || to[std::size_t(a)] != own[std::size_t(a)];
    }
    if (spills) {
      for (std::int64_t z = from[2]; z <= to[2]; ++z) {
        for (std::int64_t y = from[1]; y <= to[1]; ++y) {
          for (std::int64_t x = from[0]; x <= to[0]; ++x) {
            if (x == own[0] && y == own[1] && z == own[2]) continue;
            const std::uint64_t key = key_of(x, y, z);
            for (auto r = std::size_t(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin());
                 r < m && keys[r] == key && order[r] < best; ++r) {
              if (acceptable(order[r], i)) {
                best = order[r];
                break;
              }
            }
          }
        }
      }
    }
    classes[i] = best;
  }
  return classes;
}

HalfEdgeBuckets sort_half_edges(std::span<const std::array<std::uint32_t, 3>> faces, std::uint32_t vertex_count) {
  HalfEdgeBuckets out;
  const std::size_t half_edges = 3 * faces.size();
  out.begin.assign(std::size_t(vertex_count) + 1, 0);
  for (const std::array<std::uint32_t, 3>& f : faces) {
    for (std::size_t k = 0; k < 3; ++k) ++out.begin[std::size_t(std::min(f[k], f[(k + 1) % 3])) + 1];
  }
  for (std::size_t v = 0; v < vertex_count; ++v) out.begin[v + 1] += out.begin[v];
  // Counting sort by the lower vertex, in increasing h.
  out.entries.resize(half_edges);
  {
    std::vector<std::uint32_t> fill(out.begin.begin(), out.begin.end() - 1);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t a = faces[f][k], b = faces[f][(k + 1) % 3];
        out.entries[fill[std::min(a, b)]++] = (std::uint64_t(std::max(a, b)) << 32) | std::uint64_t(3 * f + k);
      }
    }
  }
  // Inside a bucket (about six entries) an insertion sort by (upper, h).
  // Indices, not pointers: with no faces, entries is empty and its data() may
  // be null, where even lo + 1 is undefined.
  std::vector<std::uint64_t>& e = out.entries;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const std::size_t lo = out.begin[v], hi = out.begin[v + 1];
    for (std::size_t i = lo + 1; i < hi; ++i) {
      const std::uint64_t x = e[i];
      std::size_t j = i;
      for (; j > lo && e[j - 1] > x; --j) e[j] = e[j - 1];
      e[j] = x;
    }
    for (std::size_t i = lo; i < hi; ++i) {
      if (i == lo || (e[i] >> 32) != (e[i - 1] >> 32)) ++out.edge_count;
    }
  }
  return out;
}

EdgeGroups group_edges_in_face_order(std::span<const std::array<std::uint32_t, 3>> faces, std::uint32_t vertex_count) {
  const HalfEdgeBuckets buckets = sort_half_edges(faces, vertex_count);
  EdgeGroups out;
  out.edge_of.assign(3 * faces.size(), 0);
  // Each run's first half-edge is marked with its run number; walking the
  // half-edges in order then numbers the edges as the faces meet them.
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> run_of_first(3 * faces.size(), kNone);
  std::uint32_t run = 0;
  for_each_edge(buckets, [&](std::uint32_t, std::uint32_t, std::span<const std::uint64_t> half_edges) {
    run_of_first[std::uint32_t(half_edges[0])] = run++;
  });
  std::vector<std::uint32_t> edge_of_run(run);
  out.first.assign(run, 0);
  std::uint32_t next = 0;
  for (std::size_t h = 0; h < run_of_first.size(); ++h) {
    if (run_of_first[h] == kNone) continue;
    edge_of_run[run_of_first[h]] = next;
    out.first[next++] = std::uint32_t(h);
  }
  run = 0;
  for_each_edge(buckets, [&](std::uint32_t, std::uint32_t, std::span<const std::uint64_t> half_edges) {
    for (std::uint64_t e : half_edges) out.edge_of[std::uint32_t(e)] = edge_of_run[run];
    ++run;
  });
  return out;
}

}  // namespace gooch::models
