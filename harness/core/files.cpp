#include "harness/core/files.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstring>
#include <ctime>
#include <functional>
#include <mutex>
#include <set>

#include "harness/core/error.h"
#include "harness/core/printf_text.h"
#include "harness/core/profile.h"

namespace gooch {

namespace fs = std::filesystem;

namespace {

std::string os_error(int err) { return std::strerror(err); }

// POSIX file descriptor, closed on scope exit unless released.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(Fd&& other) noexcept : fd_(other.release()) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      if (fd_ >= 0) ::close(fd_);
      fd_ = other.release();
    }
    return *this;
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

const char* kind_of(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  return "not a regular file";
}

[[noreturn]] void refuse_input(const fs::path& path, std::string_view what, const std::string& why) {
  throw Error(ExitCode::input, path.string() + ": cannot read the " + std::string(what) + ": " + why);
}

void check_stat(const fs::path& path, const struct stat& st, std::uint64_t max_bytes, std::string_view what) {
  if (!S_ISREG(st.st_mode)) {
    refuse_input(path, what, std::string("it is ") + kind_of(st.st_mode) + ", not a regular file");
  }
  if (std::uint64_t(st.st_size) > max_bytes) {
    refuse_input(path, what, describe_size(std::uint64_t(st.st_size)) + ", over the " + describe_size(max_bytes) +
                                 " limit for a " + std::string(what));
  }
}

// Opens an input file for reading after the checks: stat first, so that a
// device or FIFO is never opened at all (opening some devices has effects),
// then open without blocking and fstat the descriptor, so that what was
// checked is what is read even if the path was swapped in between.
Fd open_checked(const fs::path& path, std::uint64_t max_bytes, std::string_view what, struct stat& st) {
  if (::stat(path.c_str(), &st) != 0) refuse_input(path, what, os_error(errno));
  check_stat(path, st, max_bytes, what);
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) refuse_input(path, what, os_error(errno));
  if (::fstat(fd.get(), &st) != 0) refuse_input(path, what, os_error(errno));
  check_stat(path, st, max_bytes, what);
  return fd;
}

// ---- Temporaries ----

std::atomic<std::uint64_t> temporary_counter{0};

fs::path temporary_for(const fs::path& target) {
  const std::string suffix =
      ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temporary_counter.fetch_add(1));
  std::string name = target.filename().string();
  // A target name near NAME_MAX leaves no room for the suffix: the visible
  // part of the temporary's name is shortened (the target keeps its name).
  constexpr std::size_t kNameMax = 255;
  if (1 + name.size() + suffix.size() > kNameMax) name.resize(kNameMax - 1 - suffix.size());
  return target.parent_path() / ("." + name + suffix);
}

// The pid of a temporary's name `.<x>.tmp-<pid>[-<n>]`, or 0 if it is not one.
pid_t temporary_owner(const std::string& name) {
  if (name.size() < 7 || name[0] != '.') return 0;
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return 0;
  std::size_t i = at + 5, digits = 0;
  long long pid = 0;
  while (i < name.size() && name[i] >= '0' && name[i] <= '9' && digits < 10) pid = pid * 10 + (name[i++] - '0'), ++digits;
  if (digits == 0 || pid <= 0 || pid > INT_MAX) return 0;
  if (i < name.size()) {
    if (name[i] != '-' || i + 1 == name.size()) return 0;
    for (++i; i < name.size(); ++i) {
      if (name[i] < '0' || name[i] > '9') return 0;
    }
  }
  return pid_t(pid);
}

bool process_alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

// Sweeps each folder once per process, before the first write into it.
void sweep_once(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> swept;
  std::string key = dir.string();
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(key).second) return;
  }
  remove_stale_temporaries(dir);
}

void sync_directory(const fs::path& dir, const fs::path& target) {
  const profile::Scope synced(profile::Stage::fsync);
  Fd fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0 || ::fsync(fd.get()) != 0) {
    // Some file systems cannot sync a directory at all (EINVAL); the file
    // itself was synced. Anything else is a real failure to report.
    if (errno == EINVAL || errno == ENOTSUP || errno == EACCES) return;
    throw Error(ExitCode::output, target.string() + ": written and renamed into place, but its folder could not be "
                                                    "synced to disk: " + os_error(errno));
  }
}

}  // namespace

std::size_t remove_stale_temporaries(const fs::path& dir) {
  DIR* d = ::opendir(dir.empty() ? "." : dir.c_str());
  if (!d) return 0;
  std::size_t removed = 0;
  const pid_t self = ::getpid();
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    const pid_t owner = temporary_owner(name);
    if (owner == 0 || owner == self || process_alive(owner)) continue;
    const fs::path p = dir / name;
    // O_NONBLOCK and O_NOFOLLOW: whatever sits under a temporary's name is
    // never followed or waited on; only regular files are removed.
    Fd fd(::open(p.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC));
    struct stat st;
    if (fd.get() < 0 || ::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (::flock(fd.get(), LOCK_EX | LOCK_NB) != 0) continue;  // a writer still holds it
    if (::unlink(p.c_str()) == 0) ++removed;
  }
  ::closedir(d);
  return removed;
}

namespace {

// Whether `path` is a regular file holding exactly `bytes` (read only when
// the sizes agree). A check run again into the same folder copies every
// reference unchanged: skipping those saves two fsyncs a file (3 ms each on
// this project's machines).
// A symbolic link never counts: the rename replaces the link itself.
bool already_holds(const fs::path& path, std::string_view bytes) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || std::uint64_t(st.st_size) != bytes.size()) {
    return false;
  }
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0 || ::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  char buf[1 << 16];
  std::size_t at = 0;
  for (;;) {
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) return at == bytes.size();
    if (at + std::size_t(n) > bytes.size() || std::memcmp(buf, bytes.data() + at, std::size_t(n)) != 0) return false;
    at += std::size_t(n);
  }
}

}  // namespace

struct DurableBatch::Pending {
  fs::path temporary, target, dir;
  Fd fd;
};

void write_file_atomically(const fs::path& path, std::string_view bytes, DurableBatch* batch) {
  const profile::Scope timed(profile::Stage::file_write);
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  sweep_once(dir);
  if (already_holds(path, bytes)) return;
  fs::path tmp = temporary_for(dir / path.filename());
  // Every failure before the rename: the temporary goes, the target stays.
  const auto fail = [&](const char* step, int err) {
    ::unlink(tmp.c_str());
    throw Error(ExitCode::output, path.string() + ": cannot write: " + os_error(err) + " (" + step + " " +
                                      tmp.string() + ")");
  };
  Fd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
  // The name is taken only by a process with the same pid in another PID
  // namespace (a container sharing the folder): take the next number.
  for (int tries = 0; fd.get() < 0 && errno == EEXIST && tries < 64; ++tries) {
    tmp = temporary_for(dir / path.filename());
    fd = Fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
  }
  if (fd.get() < 0) {
    const int err = errno;
    // Nothing was created (O_EXCL): report without removing anything.
    throw Error(ExitCode::output, path.string() + ": cannot write: " + os_error(err) + " (creating the temporary " +
                                      tmp.string() + ")");
  }
  (void)::flock(fd.get(), LOCK_EX | LOCK_NB);  // best effort: marks it live for remove_stale_temporaries
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd.get(), data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("writing the temporary", errno);
    }
    if (n == 0) fail("writing the temporary", EIO);
    data += n;
    left -= std::size_t(n);
  }
  if (batch) {
    // Durable at commit(): syncfs, fsync of this descriptor, rename.
    batch->add({tmp, path, dir, std::move(fd)});
    return;
  }
  {
    const profile::Scope synced(profile::Stage::fsync);
    if (::fsync(fd.get()) != 0) fail("flushing to disk the temporary", errno);
  }
  if (::close(fd.release()) != 0) fail("closing the temporary", errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("renaming over the target the temporary", errno);
  sync_directory(dir, path);
}

DurableBatch::DurableBatch() = default;

DurableBatch::~DurableBatch() {
  const std::lock_guard lock(mutex_);
  for (Pending& p : pending_) ::unlink(p.temporary.c_str());
}

std::size_t DurableBatch::pending() const {
  const std::lock_guard lock(mutex_);
  return pending_.size();
}

void DurableBatch::add(Pending p) {
  const std::lock_guard lock(mutex_);
  pending_.push_back(std::move(p));
  if (pending_.size() >= kDurableBatchFiles) commit_locked();
}

void DurableBatch::commit() {
  const std::lock_guard lock(mutex_);
  commit_locked();
}

void DurableBatch::commit_locked() {
  if (pending_.empty()) return;
  std::vector<Pending> batch = std::move(pending_);
  pending_.clear();
  // Every failure: the temporaries not yet renamed go, their targets stay.
  std::size_t renamed = 0;
  const auto fail = [&](const Pending& p, const char* step, int err) {
    for (std::size_t i = renamed; i < batch.size(); ++i) ::unlink(batch[i].temporary.c_str());
    throw Error(ExitCode::output, p.target.string() + ": cannot write: " + os_error(err) + " (" + step + " " +
                                      p.temporary.string() + ")");
  };
  {
    const profile::Scope synced(profile::Stage::fsync);
    (void)::syncfs(batch.front().fd.get());  // the means; each fsync below is the check
    for (Pending& p : batch) {
      if (::fsync(p.fd.get()) != 0) fail(p, "flushing to disk the temporary", errno);
    }
  }
  for (Pending& p : batch) {
    if (::close(p.fd.release()) != 0) fail(p, "closing the temporary", errno);
  }
  std::vector<std::pair<fs::path, fs::path>> dirs;  // folder, a target in it (for messages)
  for (Pending& p : batch) {
    if (::rename(p.temporary.c_str(), p.target.c_str()) != 0) fail(p, "renaming over the target the temporary", errno);
    ++renamed;
    if (std::find_if(dirs.begin(), dirs.end(), [&](const auto& d) { return d.first == p.dir; }) == dirs.end()) {
      dirs.emplace_back(p.dir, p.target);
    }
  }
  for (const auto& [dir, target] : dirs) sync_directory(dir, target);
}

void read_input_chunks(const fs::path& path, std::uint64_t max_bytes, std::string_view what,
                       const std::function<void(std::string_view)>& chunk, std::uint64_t* size_hint) {
  struct stat st;
  const Fd fd = open_checked(path, max_bytes, what, st);
  if (size_hint) *size_hint = std::uint64_t(st.st_size);
  char buf[1 << 16];
  std::uint64_t total = 0;
  for (;;) {
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      refuse_input(path, what, os_error(errno));
    }
    if (n == 0) break;
    total += std::uint64_t(n);
    if (total > max_bytes) {
      refuse_input(path, what, "it grew past the " + describe_size(max_bytes) + " limit for a " + std::string(what) +
                                   " while it was read");
    }
    chunk(std::string_view(buf, std::size_t(n)));
  }
}

std::string read_input_file(const fs::path& path, std::uint64_t max_bytes, std::string_view what) {
  std::string bytes;
  std::uint64_t size = 0;  // set before the first chunk
  read_input_chunks(
      path, max_bytes, what,
      [&](std::string_view c) {
        if (bytes.empty()) bytes.reserve(std::size_t(size));
        bytes.append(c);
      },
      &size);
  return bytes;
}

MappedInput::~MappedInput() {
  if (data_) ::munmap(data_, size_);
}

MappedInput& MappedInput::operator=(MappedInput&& other) noexcept {
  if (this != &other) {
    if (data_) ::munmap(data_, size_);
    data_ = other.data_;
    size_ = other.size_;
    other.data_ = nullptr;
    other.size_ = 0;
  }
  return *this;
}

MappedInput map_input_file(const fs::path& path, std::uint64_t max_bytes, std::string_view what) {
  struct stat st;
  const Fd fd = open_checked(path, max_bytes, what, st);
  const auto size = std::size_t(st.st_size);
  if (size == 0) return {};
  void* data = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd.get(), 0);
  if (data == MAP_FAILED) refuse_input(path, what, os_error(errno));
  return {data, size};
}

std::uint64_t check_input_file(const fs::path& path, std::uint64_t max_bytes, std::string_view what) {
  struct stat st;
  (void)open_checked(path, max_bytes, what, st);
  return std::uint64_t(st.st_size);
}

bool input_exists(const fs::path& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) return true;
  if (errno == ENOENT || errno == ENOTDIR) return false;
  throw Error(ExitCode::input, path.string() + ": " + os_error(errno));
}

std::string describe_size(std::uint64_t bytes) {
  if (bytes >= (std::uint64_t(1) << 30)) return printf_text("%.1f GiB", double(bytes) / double(std::uint64_t(1) << 30));
  if (bytes >= (std::uint64_t(1) << 20)) return printf_text("%.1f MiB", double(bytes) / double(std::uint64_t(1) << 20));
  if (bytes >= 1024) return printf_text("%.1f KiB", double(bytes) / 1024.0);
  return printf_text("%llu bytes", static_cast<unsigned long long>(bytes));
}

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

}  // namespace gooch
