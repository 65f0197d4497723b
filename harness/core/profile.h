#pragma once
// --profile: where a run's time goes, stage by stage, summed over the run and
// per case. Stages are timed by scopes placed where the work is done (mesh
// generation in models/, draws in the case renderer, writes and fsync in
// files.cpp, ...), so one table covers render, check, bless and truth.
//
// Accounting, so that the numbers add up:
// - Time is exclusive: a scope nested in another (an fsync inside a file
//   write, a program compile inside a draw) is charged to the inner stage
//   only, never twice.
// - The main thread drives the run: every stage it spends time in is
//   timed, and waiting for the worker thread is a stage of its own (`wait`),
//   so the main thread's stages add up to the run's wall time (tested,
//   tests/harness/runner/profile_test.cpp; what no scope covers is printed as
//   `unaccounted`). That sum is the critical path.
// - Stages on other threads (comparison, decoding, encoding and writing of
//   the previous case while GL draws the next; a mesh prepared ahead) overlap
//   the main thread. They are reported in their own column; what they cost
//   the run is only the main thread's `wait`.
// - GL runs asynchronously (llvmpipe rasterises on its own threads when the
//   frame is flushed). With profiling on, the case renderer calls glFinish at
//   the end of each GL stage so the GL work is charged to the stage that
//   issued it; the passes flush at the next depth copy or read-back anyway,
//   so this costs little (measured: README, "Speed, measured").
// Profiling is off unless enable() was called: a scope then costs one
// relaxed atomic load.

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gooch::profile {

// In the order a run meets them.
enum class Stage : std::uint8_t {
  start_up,             // from exec to enable(): loading the program and its libraries, static set-up
  suite_read,           // reading and validating the suite file
  context,              // GL context creation (EGL/OSMesa, Mesa start-up)
  program_compile,      // shader programs built and linked (LLVM compile in Mesa); hits are counted
  mesh_generate,        // procedural meshes
  mesh_import,          // mesh files: assimp and the clean-up after it
  mesh_checks,          // per-mesh facts: normals that can vanish, bounds, camera fit
  mesh_cache,           // the per-mesh cache across runs: hashing, reading, writing
  weld_adjacency,       // welding by position and grouping half-edges into edges
  edge_classification,  // boundaries, creases (dihedral angle, split normals)
  silhouettes,          // per view: facing of each face, the lines of the view
  upload,               // mesh and line buffers to GL
  draw,                 // surface passes (vertex work, binning and rasterisation)
  lines,                // edge-line pass (a depth copy where it needs one, the capsules); back-face silhouettes
  resolve,              // MSAA resolve
  readback,             // glReadPixels and row flip
  reference_decode,     // reading and decoding reference images
  truth,                // the ground truth (Embree, double precision) or its cache
  compare,              // metrics, the pass rule, FLIP, difference images
  encode,               // PNG and EXR encoding
  file_write,           // bytes to temporaries, renames, clean-up of stale temporaries
  fsync,                // fsync of files and folders
  incremental,          // --incremental: hashing each case's inputs and reference
  report,               // results.json, junit.xml, index.html, incremental state
  wait,                 // the main thread waiting for a worker's result
  count_                // not a stage
};
inline constexpr std::size_t kStageCount = std::size_t(Stage::count_);

std::string_view stage_name(Stage s);

struct Totals {
  double ms = 0;
  std::uint64_t count = 0;  // scopes closed
  std::uint64_t hits = 0;   // cache hits recorded with hit()
  Totals& operator+=(const Totals& o) {
    ms += o.ms;
    count += o.count;
    hits += o.hits;
    return *this;
  }
};
using StageTotals = std::array<Totals, kStageCount>;

struct Snapshot {
  double wall_ms = 0;  // from enable() to the snapshot
  StageTotals main, other;  // the main thread's stages; every other thread's, overlapping
  std::map<int, StageTotals> per_case;  // case index -> both threads' stages for it; -1: not a case's
  double main_accounted_ms() const;
};

inline std::atomic<bool> g_enabled{false};
inline bool enabled() { return g_enabled.load(std::memory_order_relaxed); }

// Starts profiling: clears what was recorded, and makes the calling thread
// the main thread. The wall clock starts when the process did (exec, from
// /proc/self/stat, to 10 ms), and the time until now is the start_up stage.
void enable();
void disable();
Snapshot snapshot();

// The case the calling thread works on, for per-case totals (-1: none).
class CaseScope {
 public:
  explicit CaseScope(int case_index);
  ~CaseScope();
  CaseScope(const CaseScope&) = delete;
  CaseScope& operator=(const CaseScope&) = delete;

 private:
  int previous_;
};
int current_case();

// Times its lifetime as `stage` on the calling thread (exclusive of nested scopes).
class Scope {
 public:
  explicit Scope(Stage stage);
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  bool active_;
};

// A cache hit of `stage` (a program reused, a mesh cache entry read).
void hit(Stage stage);

}  // namespace gooch::profile
