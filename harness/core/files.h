#pragma once
// The one place gooch writes a file and the one place it opens an input file.
//
// Writing (write_file_atomically): every output of every command (images,
// reports, references, provenance, state) goes through it, so a full disk,
// a file-size limit or an I/O error is an error (ExitCode::output, naming the
// file and the OS's reason) and never a short or empty file reported as
// written. Images are encoded into memory first (image_io.h) and handed over
// as bytes.
//
// Reading (read_input_file, read_input_chunks, map_input_file,
// check_input_file): every input file (suite, mesh, reference and other
// images, results.json, incremental state, the mesh cache) is opened
// without blocking and must be a regular file of bounded size, so a FIFO,
// /dev/zero, a socket or a directory given as an input is refused at once
// instead of hanging the command or reading until memory runs out.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace gooch {

// ---- Writing ----------------------------------------------------------------

// Replaces `path` with `bytes`, atomically and durably:
//   1. the first write into a folder in this process removes the stale
//      temporaries that killed gooch processes left there
//      (remove_stale_temporaries);
//   2. the bytes go to a new temporary beside the target,
//      `.<name>.tmp-<pid>-<n>` (created exclusively, never through a link,
//      and flock'ed while it is written so that no other process takes it for
//      stale), every write() checked and short writes continued;
//   3. fsync, then close, each checked;
//   4. rename over the target (a reader sees the old file or the new one,
//      never a part), then fsync the folder so the rename itself survives a
//      crash.
// A target that already holds exactly these bytes is left as it is (no
// write, no fsync: a check run again into the same folder copies every
// reference unchanged). Any failure before the rename leaves the old file
// untouched and removes the temporary. Throws gooch::Error(ExitCode::output):
//   "out/a.png: cannot write: No space left on device (writing the temporary
//    out/.a.png.tmp-1234-0)".
class DurableBatch;
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes, DurableBatch* batch = nullptr);

// Many files made durable together (a check's report images): each write
// goes to its temporary as above, every write and the close checked, but
// its fsync and its rename wait for a commit, which makes the pending files
// durable at once, in this order:
//   1. syncfs() on their file system: one journal commit writes every
//      pending file's data, where one fsync a file costs a commit each;
//   2. fsync of each temporary, now cheap, which reports a write-back error
//      of that very file (syncfs may fail for another file of the file
//      system: it is only the means, fsync the check);
//   3. the renames over the targets, then one fsync a folder.
// A batch commits itself whenever it holds kDurableBatchFiles files, on the
// thread that adds the last one (check's worker, so the commits overlap the
// rendering), and commit() makes the rest durable. Measured on the paper
// suite checked into a fresh folder (42 reference copies; 5 runs
// interleaved, 2-core VM at load 7-9): fsync time of the run 360-680 ms one
// file at a time, 130-210 ms in batches of 16, 150-240 ms in one batch at
// the end; on the critical path (the main thread's fsyncs plus its wait for
// the worker) medians 125, 128 and 233 ms: one batch at the end is all on
// the critical path, batches of 16 keep the saving off it.
// So a target is replaced only by bytes already on disk (a crash before the
// commit leaves the old targets and stale temporaries, which the next run
// removes), and nothing in the batch may be reported as written before
// commit() returns. Any failure throws gooch::Error(ExitCode::output) naming
// the file, as write_file_atomically does; the files not yet renamed keep
// their old contents. The destructor of an uncommitted batch removes its
// temporaries and leaves every target as it was. Thread-safe: a worker
// thread may write while another commits.
inline constexpr std::size_t kDurableBatchFiles = 16;

class DurableBatch {
 public:
  DurableBatch();
  ~DurableBatch();
  DurableBatch(const DurableBatch&) = delete;
  DurableBatch& operator=(const DurableBatch&) = delete;

  void commit();
  std::size_t pending() const;

 private:
  friend void write_file_atomically(const std::filesystem::path&, std::string_view, DurableBatch*);
  struct Pending;
  void add(Pending p);
  void commit_locked();
  mutable std::mutex mutex_;
  std::vector<Pending> pending_;
};

// The same for text output (reports, provenance, state).
inline void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  write_file_atomically(path, text);
}

// Removes, in `dir`, the temporaries of write_file_atomically that no live
// process owns: names `.<anything>.tmp-<pid>` or `.<anything>.tmp-<pid>-<n>`
// (the older form without <n> included) that are regular files, whose <pid>
// is not a running process, and whose flock can be taken at once. A live
// writer's temporary is never removed: its pid is alive (kill(pid, 0)), and
// it holds the flock for as long as it writes, which also covers a writer in
// another PID namespace (a container sharing the folder), except for the
// moment between its open() and its flock(). Returns how many were removed;
// errors are ignored (clean-up is best effort, the write that follows reports
// real problems).
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

// ---- Reading ----------------------------------------------------------------

// Size caps for inputs whose format has no natural bound, and for meshes
// (whose importers read the whole file before validating it: without a cap a
// 2 GB sparse OBJ costs 12-34 s before it is rejected). Images are bounded by
// their headers; their file cap only bounds the read into memory.
inline constexpr std::uint64_t kMaxSuiteFileBytes = std::uint64_t(16) << 20;    // 16 MiB: about 100k cases
inline constexpr std::uint64_t kMaxResultsFileBytes = std::uint64_t(256) << 20; // 256 MiB: results.json, incremental.json
inline constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t(1) << 30;      // 1 GiB: ~20M-triangle binary STL
inline constexpr std::uint64_t kMaxImageFileBytes = std::uint64_t(2) << 30;     // 2 GiB: an 8192^2 RGBA float EXR, uncompressed

// Reads the whole of the input file `path`; `what` names its role in
// messages ("suite file", "mesh file", "image", ...). The file is opened
// O_RDONLY | O_NONBLOCK | O_NOCTTY (a FIFO cannot block the open) and must be
// a regular file (fstat of the opened descriptor, so what is checked is what
// is read) of at most `max_bytes`; a file growing past the cap while it is
// read is refused too. Throws gooch::Error(ExitCode::input) naming the path
// and the reason: "x.toml: is a FIFO (named pipe), not a regular file",
// "x.obj: 2.0 GiB, over the 1.0 GiB limit for a mesh file", or the OS error
// (No such file or directory, Permission denied, Too many levels of symbolic
// links, File name too long, ...).
std::string read_input_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view what);
// The same file handed to `chunk` piece by piece (64 KiB at a time), with
// the same checks, for a caller that only streams it (a hash): no copy of
// the whole file in memory. `size_hint` (when given) receives the size the
// opened file had, before its first chunk.
void read_input_chunks(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view what,
                       const std::function<void(std::string_view)>& chunk, std::uint64_t* size_hint = nullptr);

// The whole of the input file `path` mapped read-only (mmap, MAP_PRIVATE,
// pages populated at once) instead of read: the same checks and messages as
// read_input_file. For big files that are parsed in place and dropped (the
// mesh cache's files, hundreds of MB): reading one copies every page into
// fresh memory, and the first touch of fresh memory is what a big load
// costs on a loaded host (about 30 us a 4 KiB page measured here); a mapping
// shares the page cache's pages. Hand-written (a few POSIX calls) rather
// than Boost.Iostreams' mapped_file: one more library for 30 lines.
// A mapped file truncated by another process while it is mapped raises
// SIGBUS on access; only use it for files that gooch replaces by rename
// (write_file_atomically), never for the user's own inputs.
class MappedInput {
 public:
  MappedInput() = default;
  MappedInput(void* data, std::size_t size) : data_(data), size_(size) {}
  ~MappedInput();
  MappedInput(MappedInput&& other) noexcept : data_(other.data_), size_(other.size_) {
    other.data_ = nullptr;
    other.size_ = 0;
  }
  MappedInput& operator=(MappedInput&& other) noexcept;
  MappedInput(const MappedInput&) = delete;
  MappedInput& operator=(const MappedInput&) = delete;
  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;  // nullptr for an empty file
  std::size_t size_ = 0;
};
MappedInput map_input_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view what);

// The checks of read_input_file without reading, for a library that opens
// the file by path itself; returns the file's size. Between this check and
// the library's open the path can be replaced (a race that only the caller's
// own file system user can win); callers say so where they use it.
std::uint64_t check_input_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view what);

// Whether something exists at `path` (following links): false for "no such
// file" (ENOENT, ENOTDIR), true for anything else that stat() finds. Any
// other failure (a symlink loop, permission denied on a folder, a name too
// long) throws gooch::Error(ExitCode::input) naming the path: it is never
// taken for "missing", and never escapes as std::filesystem_error.
bool input_exists(const std::filesystem::path& path);

// "1.5 GiB", "512 KiB", "12 bytes": sizes in messages.
std::string describe_size(std::uint64_t bytes);

// ---- Time -------------------------------------------------------------------

// The current time in UTC, ISO 8601: "2026-12-13T01:02:03Z".
std::string utc_timestamp();

}  // namespace gooch
