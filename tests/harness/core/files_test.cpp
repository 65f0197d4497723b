// harness/core/files.h: the one atomic writer and the one input reader.
#include "harness/core/files.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "harness/core/error.h"
#include "tests/support/slurp.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch-files-" + std::to_string(getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  static void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
  // Names in `dir` that look like a temporary of write_file_atomically.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n.find(".tmp-") != std::string::npos) out.push_back(n);
    }
    return out;
  }
  // The message of the gooch::Error that `f` throws, with its exit code.
  template <class F>
  static std::pair<ExitCode, std::string> error_of(F f) {
    try {
      f();
    } catch (const Error& e) {
      return {e.code(), e.what()};
    }
    return {ExitCode::ok, "(no error)"};
  }
  // A pid that no process has: a child that has exited and been reaped.
  static pid_t dead_pid() {
    const pid_t child = fork();
    if (child == 0) _exit(0);
    waitpid(child, nullptr, 0);
    return child;
  }
  fs::path dir;
};

TEST_F(Files, WriteReplacesTheFileAndLeavesNoTemporary) {
  const fs::path target = dir / "a.txt";
  write_text_atomically(target, "first");
  write_text_atomically(target, "second, longer");
  EXPECT_EQ(slurp(target), "second, longer");
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Files, IdenticalBytesAreNotRewrittenButEqualSizedOnesAre) {
  const fs::path target = dir / "copy.png";
  write_text_atomically(target, "abc");
  struct stat first {};
  ASSERT_EQ(::stat(target.c_str(), &first), 0);
  write_text_atomically(target, "abc");
  struct stat second {};
  ASSERT_EQ(::stat(target.c_str(), &second), 0);
  EXPECT_EQ(first.st_ino, second.st_ino) << "rewritten although unchanged";
  write_text_atomically(target, "abd");
  EXPECT_EQ(slurp(target), "abd");
}

// A batch: nothing replaced before its commit, everything after; every
// kDurableBatchFiles files it commits itself; an uncommitted batch leaves
// the old files and no temporaries.
TEST_F(Files, ABatchReplacesItsTargetsOnlyWhenCommitted) {
  put(dir / "a.png", "old a");
  DurableBatch batch;
  write_file_atomically(dir / "a.png", "new a", &batch);
  write_file_atomically(dir / "b.png", "new b", &batch);
  EXPECT_EQ(slurp(dir / "a.png"), "old a");
  EXPECT_FALSE(fs::exists(dir / "b.png"));
  EXPECT_EQ(batch.pending(), 2u);
  EXPECT_EQ(temporaries().size(), 2u);
  batch.commit();
  EXPECT_EQ(batch.pending(), 0u);
  EXPECT_EQ(slurp(dir / "a.png"), "new a");
  EXPECT_EQ(slurp(dir / "b.png"), "new b");
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Files, ABatchCommitsItselfEachTimeItIsFull) {
  DurableBatch batch;
  const std::size_t n = 2 * kDurableBatchFiles + 3;
  for (std::size_t i = 0; i < n; ++i) {
    write_file_atomically(dir / ("f" + std::to_string(i)), "bytes " + std::to_string(i), &batch);
    EXPECT_EQ(batch.pending(), (i + 1) % kDurableBatchFiles) << i;
  }
  EXPECT_EQ(slurp(dir / "f0"), "bytes 0");
  EXPECT_FALSE(fs::exists(dir / ("f" + std::to_string(n - 1))));
  batch.commit();
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(slurp(dir / ("f" + std::to_string(i))), "bytes " + std::to_string(i));
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Files, AnUncommittedBatchLeavesTheOldFilesAndNoTemporaries) {
  put(dir / "ref.png", "the old, good file");
  {
    DurableBatch batch;
    write_file_atomically(dir / "ref.png", "never committed", &batch);
    write_file_atomically(dir / "new.png", "never committed", &batch);
  }
  EXPECT_EQ(slurp(dir / "ref.png"), "the old, good file");
  EXPECT_FALSE(fs::exists(dir / "new.png"));
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Files, ABatchedWriteCutShortFailsAtOnceAndKeepsTheOldFile) {
  const fs::path target = dir / "ref.png";
  put(target, "the old, good file");
  DurableBatch batch;
  write_file_atomically(dir / "small.png", "fits", &batch);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit old_limit{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit limit = old_limit;
  limit.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  const auto [code, message] = error_of([&] { write_file_atomically(target, std::string(10000, 'x'), &batch); });
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &old_limit), 0);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(code, ExitCode::output) << message;
  EXPECT_NE(message.find(target.string() + ": cannot write: File too large"), std::string::npos) << message;
  EXPECT_EQ(batch.pending(), 1u) << "the failed file is not pending";
  batch.commit();
  EXPECT_EQ(slurp(target), "the old, good file");
  EXPECT_EQ(slurp(dir / "small.png"), "fits");
  EXPECT_TRUE(temporaries().empty());
}

// A link planted where an output goes is replaced, never written through:
// the file it points to stays as it was, whatever the bytes.
TEST_F(Files, ASymbolicLinkAtTheTargetIsReplacedNotFollowed) {
  fs::create_directories(dir / "outside");
  put(dir / "outside" / "victim.png", "same");
  put(dir / "outside" / "other.png", "keep me");
  fs::create_symlink(dir / "outside" / "victim.png", dir / "a.png");
  fs::create_symlink(dir / "outside" / "other.png", dir / "b.png");
  write_text_atomically(dir / "a.png", "same");  // identical bytes: still not "already there"
  write_text_atomically(dir / "b.png", "new");
  EXPECT_FALSE(fs::is_symlink(dir / "a.png"));
  EXPECT_FALSE(fs::is_symlink(dir / "b.png"));
  EXPECT_EQ(slurp(dir / "b.png"), "new");
  EXPECT_EQ(slurp(dir / "outside" / "victim.png"), "same");
  EXPECT_EQ(slurp(dir / "outside" / "other.png"), "keep me");
}

TEST_F(Files, BinaryBytesArriveWhole) {
  std::string bytes(200000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i * 7919 % 251);
  write_file_atomically(dir / "b.bin", bytes);
  EXPECT_EQ(slurp(dir / "b.bin"), bytes);
}

// In-process fault injection without a mount: a file-size limit makes the
// write fail part-way (EFBIG), as a full disk does (ENOSPC).
TEST_F(Files, AWriteCutShortFailsAndKeepsTheOldFile) {
  const fs::path target = dir / "ref.png";
  put(target, "the old, good file");
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit old_limit{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  rlimit limit = old_limit;
  limit.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  const auto [code, message] = error_of([&] { write_file_atomically(target, std::string(10000, 'x')); });
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &old_limit), 0);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(code, ExitCode::output) << message;
  EXPECT_NE(message.find(target.string() + ": cannot write: File too large"), std::string::npos) << message;
  EXPECT_EQ(slurp(target), "the old, good file");
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Files, AMissingFolderIsAnOutputErrorNamingTheFile) {
  const auto [code, message] = error_of([&] { write_text_atomically(dir / "no" / "such" / "x.json", "{}"); });
  EXPECT_EQ(code, ExitCode::output);
  EXPECT_NE(message.find((dir / "no" / "such" / "x.json").string() + ": cannot write: No such file or directory"),
            std::string::npos)
      << message;
}

TEST_F(Files, ATargetNameNearTheLimitStillGetsATemporary) {
  const fs::path target = dir / (std::string(250, 'n') + ".png");
  write_text_atomically(target, "long");
  EXPECT_EQ(slurp(target), "long");
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Files, StaleTemporariesAreRemovedByTheNextWriteIntoTheFolder) {
  const pid_t dead = dead_pid();
  const std::string d = std::to_string(dead);
  const std::vector<std::string> stale = {".case.png.tmp-" + d, ".case.png.tmp-" + d + "-7",
                                          ".results.json.tmp-" + d + "-0"};
  // Kept: live owners (this process, its parent), what only looks similar,
  // a directory, and a dead owner's name whose file a live writer holds
  // locked (a writer in another PID namespace).
  const std::vector<std::string> kept = {".mine.png.tmp-" + std::to_string(getpid()) + "-1",
                                         ".parent.png.tmp-" + std::to_string(getppid()),
                                         "visible.png.tmp-" + d,
                                         ".x.png.tmp-" + d + "x",
                                         ".x.png.tmp-",
                                         ".locked.png.tmp-" + d + "-2"};
  for (const auto& n : stale) put(dir / n, "partial");
  for (const auto& n : kept) put(dir / n, "keep");
  fs::create_directory(dir / (".folder.tmp-" + d));
  const int held = ::open((dir / (".locked.png.tmp-" + d + "-2")).c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX), 0);

  write_text_atomically(dir / "case.png", "new");
  ::close(held);

  for (const auto& n : stale) EXPECT_FALSE(fs::exists(dir / n)) << n;
  for (const auto& n : kept) EXPECT_TRUE(fs::exists(dir / n)) << n;
  EXPECT_TRUE(fs::is_directory(dir / (".folder.tmp-" + d)));
  EXPECT_EQ(slurp(dir / "case.png"), "new");
}

TEST_F(Files, ReadsARegularFileWhole) {
  put(dir / "suite.toml", "name = \"x\"\n");
  EXPECT_EQ(read_input_file(dir / "suite.toml", kMaxSuiteFileBytes, "suite file"), "name = \"x\"\n");
  EXPECT_EQ(check_input_file(dir / "suite.toml", kMaxSuiteFileBytes, "suite file"), 11u);
}

// The mapped and the streamed reads see the bytes read_input_file reads:
// binary, across several 64 KiB chunks, and an empty file.
TEST_F(Files, MapsAndStreamsTheSameBytesAsItReads) {
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes += char((i * 131 + i / 7) & 0xff);
  put(dir / "cache.bin", bytes);
  put(dir / "empty.bin", "");
  for (const char* name : {"cache.bin", "empty.bin"}) {
    const fs::path path = dir / name;
    const std::string read = read_input_file(path, kMaxMeshFileBytes, "mesh file");
    EXPECT_EQ(read.size(), fs::file_size(path)) << name;
    const MappedInput mapped = map_input_file(path, kMaxMeshFileBytes, "mesh cache file");
    EXPECT_EQ(mapped.bytes(), read) << name;
    std::string streamed;
    std::size_t chunks = 0;
    std::uint64_t size = 0;
    read_input_chunks(
        path, kMaxMeshFileBytes, "mesh file",
        [&](std::string_view c) {
          EXPECT_FALSE(c.empty());
          streamed.append(c);
          ++chunks;
        },
        &size);
    EXPECT_EQ(streamed, read) << name;
    EXPECT_EQ(size, read.size()) << name;
    EXPECT_EQ(chunks, (read.size() + 65535) / 65536) << name;
  }
  // A mapping moved keeps its bytes; the one moved from holds none.
  MappedInput a = map_input_file(dir / "cache.bin", kMaxMeshFileBytes, "mesh cache file");
  MappedInput b = std::move(a);
  EXPECT_TRUE(a.bytes().empty());
  EXPECT_EQ(b.bytes(), bytes);
}

// Each of these once hung a command, or read until memory ran out.
TEST_F(Files, RefusesWhatIsNotARegularFileWithoutBlocking) {
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_directory(dir / "folder");
  const int sock = socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const std::string sock_path = (dir / "sock").string();
  ASSERT_LT(sock_path.size(), sizeof addr.sun_path);
  std::strcpy(addr.sun_path, sock_path.c_str());
  ASSERT_EQ(bind(sock, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const struct {
    fs::path path;
    const char* kind;
  } cases[] = {{dir / "fifo", "it is a FIFO (named pipe), not a regular file"},
               {"/dev/zero", "it is a character device, not a regular file"},
               {dir / "folder", "it is a directory, not a regular file"},
               {dir / "sock", "it is a socket, not a regular file"}};
  for (const auto& c : cases) {
    const auto [code, message] = error_of([&] { (void)read_input_file(c.path, kMaxSuiteFileBytes, "suite file"); });
    EXPECT_EQ(code, ExitCode::input) << c.path;
    EXPECT_EQ(message, c.path.string() + ": cannot read the suite file: " + c.kind);
    const auto [code2, message2] = error_of([&] { (void)check_input_file(c.path, kMaxMeshFileBytes, "mesh file"); });
    EXPECT_EQ(code2, ExitCode::input) << c.path;
    EXPECT_NE(message2.find(c.kind), std::string::npos) << message2;
    const auto [code3, message3] =
        error_of([&] { (void)map_input_file(c.path, kMaxMeshFileBytes, "mesh cache file"); });
    EXPECT_EQ(code3, ExitCode::input) << c.path;
    EXPECT_EQ(message3, c.path.string() + ": cannot read the mesh cache file: " + c.kind);
    const auto [code4, message4] = error_of(
        [&] { read_input_chunks(c.path, kMaxMeshFileBytes, "mesh file", [](std::string_view) {}); });
    EXPECT_EQ(code4, ExitCode::input) << c.path;
    EXPECT_EQ(message4, c.path.string() + ": cannot read the mesh file: " + c.kind);
  }
  close(sock);
}

TEST_F(Files, RefusesAFileOverItsCapBeforeReadingIt) {
  // Sparse: 3 GiB of size, no blocks; read whole it would take the memory.
  const fs::path big = dir / "big.obj";
  put(big, "");
  fs::resize_file(big, std::uint64_t(3) << 30);
  const auto [code, message] = error_of([&] { (void)read_input_file(big, kMaxMeshFileBytes, "mesh file"); });
  EXPECT_EQ(code, ExitCode::input);
  EXPECT_EQ(message, big.string() + ": cannot read the mesh file: 3.0 GiB, over the 1.0 GiB limit for a mesh file");
  // Neither maps nor streams a byte of it.
  const auto [code_m, message_m] = error_of([&] { (void)map_input_file(big, kMaxMeshFileBytes, "mesh file"); });
  EXPECT_EQ(code_m, ExitCode::input);
  EXPECT_EQ(message_m, message);
  bool called = false;
  const auto [code_c, message_c] = error_of(
      [&] { read_input_chunks(big, kMaxMeshFileBytes, "mesh file", [&](std::string_view) { called = true; }); });
  EXPECT_EQ(code_c, ExitCode::input);
  EXPECT_EQ(message_c, message);
  EXPECT_FALSE(called);
  put(dir / "eleven", "0123456789\n");
  const auto [code2, message2] = error_of([&] { (void)check_input_file(dir / "eleven", 10, "results file"); });
  EXPECT_EQ(code2, ExitCode::input);
  EXPECT_NE(message2.find("11 bytes, over the 10 bytes limit"), std::string::npos) << message2;
}

TEST_F(Files, FileSystemErrorsNameThePathAndTheReason) {
  fs::create_symlink(dir / "loop-b", dir / "loop-a");
  fs::create_symlink(dir / "loop-a", dir / "loop-b");
  put(dir / "plain", "x");
  const struct {
    fs::path path;
    const char* reason;
  } cases[] = {{dir / "loop-a", "Too many levels of symbolic links"},
               {dir / std::string(300, 'n'), "File name too long"},
               {dir / "plain" / "below", "Not a directory"},
               {dir / "missing.toml", "No such file or directory"}};
  for (const auto& c : cases) {
    const auto [code, message] = error_of([&] { (void)read_input_file(c.path, kMaxSuiteFileBytes, "suite file"); });
    EXPECT_EQ(code, ExitCode::input) << c.path;
    EXPECT_EQ(message, c.path.string() + ": cannot read the suite file: " + c.reason);
  }
  // input_exists: "missing" only for what is missing; a loop is an error.
  EXPECT_FALSE(input_exists(dir / "missing.toml"));
  EXPECT_FALSE(input_exists(dir / "plain" / "below"));
  EXPECT_TRUE(input_exists(dir / "plain"));
  const auto [code, message] = error_of([&] { (void)input_exists(dir / "loop-a"); });
  EXPECT_EQ(code, ExitCode::input);
  EXPECT_EQ(message, (dir / "loop-a").string() + ": Too many levels of symbolic links");
}

// Root reads every file regardless of its mode, so the unreadable file is
// read by a child that has given up root.
TEST_F(Files, PermissionDeniedIsAnInputError) {
  const fs::path secret = dir / "secret.toml";
  put(secret, "name = \"x\"\n");
  fs::permissions(secret, fs::perms::owner_write);
  fs::permissions(dir, fs::perms::owner_all | fs::perms::others_exec | fs::perms::group_exec);
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  if (child == 0) {
    close(pipe_fds[0]);
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(3);
    std::string message = "(no error)";
    try {
      (void)read_input_file(secret, kMaxSuiteFileBytes, "suite file");
    } catch (const Error& e) {
      message = std::string(e.code() == ExitCode::input ? "input: " : "other: ") + e.what();
    }
    (void)!write(pipe_fds[1], message.data(), message.size());
    _exit(0);
  }
  close(pipe_fds[1]);
  std::string message;
  char buf[512];
  for (ssize_t n; (n = read(pipe_fds[0], buf, sizeof buf)) > 0;) message.append(buf, std::size_t(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child could not drop root";
  EXPECT_EQ(message, "input: " + secret.string() + ": cannot read the suite file: Permission denied");
}

TEST_F(Files, SizesAreDescribedInUnits) {
  EXPECT_EQ(describe_size(12), "12 bytes");
  EXPECT_EQ(describe_size(1536), "1.5 KiB");
  EXPECT_EQ(describe_size(std::uint64_t(16) << 20), "16.0 MiB");
  EXPECT_EQ(describe_size(std::uint64_t(2) << 30), "2.0 GiB");
}

}  // namespace
}  // namespace gooch
