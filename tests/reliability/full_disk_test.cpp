// A full disk is an error, never a success: render, check's reports, bless
// and truth on a small tmpfs that fills up mid-run, and under a file-size
// limit (no mount needed). Each run must exit 7 naming the file and the OS
// error, print "wrote" only for what was written, leave every file it did
// not finish byte-identical to before (or absent), and leave no temporary.
//
// The tmpfs tests need root (mount(2)); outside CI they skip when mounting is
// refused, under CI=true they fail (CI machines are root).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/image_io/image_io.h"
#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;
using testing::run_gooch;
using testing::snapshot;
using testing::temporaries_in;

constexpr std::uint64_t kPage = 4096;

// A tmpfs mounted for one test; unmounted (lazily) when the test ends.
class Tmpfs {
 public:
  // Empty on success, else why it could not be mounted.
  std::string mount(const fs::path& at, std::uint64_t bytes) {
    fs::create_directories(at);
    const std::string options = "size=" + std::to_string(bytes) + ",mode=0755";
    if (::mount("tmpfs", at.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      return std::string("mount -t tmpfs -o ") + options + " tmpfs " + at.string() + ": " + std::strerror(errno);
    }
    at_ = at;
    return "";
  }
  ~Tmpfs() { unmount(); }
  void unmount() {
    if (!at_.empty()) ::umount2(at_.c_str(), MNT_DETACH);
    at_.clear();
  }
  const fs::path& path() const { return at_; }

  std::uint64_t free_bytes() const {
    struct statvfs s {};
    ::statvfs(at_.c_str(), &s);
    return std::uint64_t(s.f_bavail) * s.f_frsize;
  }
  // Fills the file system with a filler file so that exactly `bytes` (a
  // multiple of the page size) stay free.
  void leave_free(std::uint64_t bytes) {
    const fs::path filler = at_ / "filler";
    const int fd = ::open(filler.c_str(), O_RDWR | O_CREAT, 0600);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, 0), 0);
    const std::uint64_t free = free_bytes();
    ASSERT_GE(free, bytes);
    if (free > bytes) {
      ASSERT_EQ(::posix_fallocate(fd, 0, off_t(free - bytes)), 0);
    }
    ::close(fd);
    ASSERT_EQ(free_bytes(), bytes);
  }

 private:
  fs::path at_;
};

std::uint64_t pages_of(const fs::path& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return (std::uint64_t(st.st_size) + kPage - 1) / kPage;
}

// Three cases; `big` is large enough that its file takes several pages, so
// the disk can be left with room for `small-a` but not for `big`.
std::string suite_text(int big_resolution, double ka) {
  std::ostringstream s;
  s << "name = \"disk\"\n[defaults]\nsamples = 1\nmodel = { procedural = \"sphere\", tessellation = 3 }\n"
    << "lighting = { model = \"lambert\", ka = " << ka << " }\n"
    << "[[case]]\nname = \"small-a\"\nresolution = 8\n"
    << "[[case]]\nname = \"big\"\nresolution = " << big_resolution << "\n"
    << "[[case]]\nname = \"small-c\"\nresolution = 8\n";
  return s.str();
}

void write_suite(const fs::path& dir, int big_resolution, double ka) {
  fs::create_directories(dir);
  std::ofstream(dir / "suite.toml") << suite_text(big_resolution, ka);
}

template <class Base>
class FullDiskBase : public Base {
 protected:
  void SetUp() override {
    Base::SetUp();
    if (this->IsSkipped() || this->HasFatalFailure()) return;
    work = fs::temp_directory_path() / ("gooch-full-disk-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work);
    fs::create_directories(work);
    const std::string why = disk.mount(work / "disk", 8u << 20);
    if (!why.empty()) {
      if (testing::running_in_ci()) FAIL() << "CI=true: the full-disk tests must run: " << why;
      GTEST_SKIP() << "cannot mount a tmpfs (the full-disk tests need root): " << why;
    }
  }
  void TearDown() override {
    disk.unmount();
    std::error_code ec;
    fs::remove_all(work, ec);
    Base::TearDown();
  }
  // A run of gooch from `work` (so that its default out/ and truth cache are
  // not on the small disk).
  testing::GoochRun gooch(const std::vector<std::string>& args) {
    testing::GoochOptions o;
    o.cwd = work;
    return run_gooch(args, o);
  }
  fs::path work;
  Tmpfs disk;
};

using GlFullDisk = FullDiskBase<testing::GlTest>;
using FullDisk = FullDiskBase<::testing::Test>;

constexpr const char* kNoSpace = ": cannot write: No space left on device";

TEST_F(GlFullDisk, RenderFailsAtTheImageThatDoesNotFit) {
  const fs::path suite = work / "suite", out = disk.path() / "render";
  write_suite(suite, 256, 0.1);
  // First, with room, to learn how many pages each image takes.
  testing::GoochRun r = gooch({"render", suite.string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::uint64_t a = pages_of(out / "small-a.png"), big = pages_of(out / "big.png");
  const std::string small_a_bytes = testing::slurp(out / "small-a.png");
  fs::remove_all(out);
  fs::create_directories(out);
  disk.leave_free((a + big - 1) * kPage);  // room for small-a, one page short for big

  r = gooch({"render", suite.string(), "--out", out.string()});
  EXPECT_EQ(r.code, 7) << r.out << r.err;
  EXPECT_NE(r.err.find((out / "big.png").string() + kNoSpace), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("wrote " + (out / "small-a.png").string()), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("wrote " + (out / "big.png").string()), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "big.png"));
  // The run stops at the failure: the case after it is not written.
  EXPECT_EQ(r.out.find("wrote " + (out / "small-c.png").string()), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "small-c.png"));
  EXPECT_TRUE(testing::slurp(out / "small-a.png") == small_a_bytes);
  EXPECT_EQ(read_image((out / "small-a.png").string()).width, 8);
  EXPECT_TRUE(temporaries_in(disk.path()).empty());
}

TEST_F(GlFullDisk, BlessKeepsTheOldReferenceAndProvenanceOfTheCaseThatDidNotFit) {
  const fs::path suite = disk.path() / "suite";
  write_suite(suite, 256, 0.1);
  testing::GoochRun r = gooch({"bless", suite.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = snapshot(suite);
  ASSERT_EQ(before.size(), 7u);  // suite.toml, three references, three provenance files
  const std::uint64_t a = pages_of(suite / "small-a.png"), big = pages_of(suite / "big.png");
  ASSERT_GT(big, a) << "the test needs big.png to take more pages than small-a.png";

  // A different shading, so that every rewritten reference differs; room
  // for small-a's reference and provenance (each replaced in turn), not for big's.
  write_suite(suite, 256, 0.3);
  const std::string new_suite = testing::slurp(suite / "suite.toml");
  disk.leave_free((big - 1) * kPage);
  r = gooch({"bless", suite.string(), "--all"});
  EXPECT_EQ(r.code, 7) << r.out << r.err;
  EXPECT_NE(r.err.find((suite / "big.png").string() + kNoSpace), std::string::npos) << r.err;
  const auto after = snapshot(suite);
  EXPECT_TRUE(after.at("big.png") == before.at("big.png")) << "changed";
  EXPECT_TRUE(after.at("big.provenance.json") == before.at("big.provenance.json")) << "changed";
  EXPECT_TRUE(after.at("small-c.png") == before.at("small-c.png")) << "changed";
  EXPECT_TRUE(after.at("small-a.png") != before.at("small-a.png")) << "small-a was rewritten before the disk filled";
  EXPECT_TRUE(after.at("suite.toml") == new_suite);
  EXPECT_EQ(after.size(), before.size());
  EXPECT_EQ(read_image((suite / "big.png").string()).width, 256);
  EXPECT_TRUE(temporaries_in(disk.path()).empty());
}

TEST_F(GlFullDisk, CheckKeepsTheOldReportThatDidNotFit) {
  const fs::path suite = work / "suite", out = disk.path() / "check";
  write_suite(suite, 16, 0.1);
  testing::GoochRun r = gooch({"bless", suite.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  r = gooch({"check", suite.string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = snapshot(out);
  // The second check replaces each file in turn: the reference copies, then
  // results.json, junit.xml, index.html. Room for the largest of the others,
  // one page short for index.html.
  std::uint64_t others = 0;
  for (const auto& [name, bytes] : before) {
    if (name != "index.html") others = std::max<std::uint64_t>(others, pages_of(out / name));
  }
  const std::uint64_t html = pages_of(out / "index.html");
  ASSERT_GT(html, others) << "the test needs index.html to be the largest file of the report";
  disk.leave_free((html - 1) * kPage);

  r = gooch({"check", suite.string(), "--out", out.string()});
  EXPECT_EQ(r.code, 7) << r.out << r.err;
  EXPECT_NE(r.err.find((out / "index.html").string() + kNoSpace), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("report: "), std::string::npos) << r.out;
  const auto after = snapshot(out);
  EXPECT_TRUE(after.at("index.html") == before.at("index.html")) << "changed";
  EXPECT_TRUE(after.at("results.json") != before.at("results.json")) << "results.json was written before the disk filled";
  EXPECT_TRUE(nlohmann::json::accept(after.at("results.json"))) << "results.json is whole";
  EXPECT_TRUE(temporaries_in(disk.path()).empty());
}

TEST_F(FullDisk, TruthFailsAtTheImageThatDoesNotFit) {
  const fs::path suite = work / "suite", out = disk.path() / "truth";
  write_suite(suite, 64, 0.1);
  testing::GoochRun r = gooch({"truth", suite.string(), "--spp", "1", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::uint64_t a = pages_of(out / "small-a.exr"), big = pages_of(out / "big.exr");
  fs::remove_all(out);
  fs::create_directories(out);
  disk.leave_free((a + big - 1) * kPage);

  r = gooch({"truth", suite.string(), "--spp", "1", "--out", out.string()});
  EXPECT_EQ(r.code, 7) << r.out << r.err;
  EXPECT_NE(r.err.find((out / "big.exr").string() + kNoSpace), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("wrote " + (out / "small-a.exr").string()), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("big.exr"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "big.exr"));
  EXPECT_EQ(r.out.find("wrote " + (out / "small-c.exr").string()), std::string::npos) << r.out;  // nothing after the failure
  EXPECT_FALSE(fs::exists(out / "small-c.exr"));
  EXPECT_EQ(read_image((out / "small-a.exr").string()).width, 8);
  EXPECT_TRUE(temporaries_in(disk.path()).empty());
}

// Without a mount: the same failure from a file-size limit (EFBIG).
class GlFileSizeLimit : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    work = fs::temp_directory_path() / ("gooch-fsize-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work);
    fs::create_directories(work);
  }
  void TearDown() override {
    fs::remove_all(work);
    testing::GlTest::TearDown();
  }
  fs::path work;
};

TEST_F(GlFileSizeLimit, RenderAndBlessFailWithTheFileAndTheReason) {
  const fs::path suite = work / "suite", out = work / "render";
  write_suite(suite, 1024, 0.1);
  testing::GoochOptions limited;
  limited.cwd = work;
  // The 8x8 images (about 350 bytes) and the provenance files (about 1.7 KB)
  // fit; the 1024x1024 one (about 47 KB) does not.
  limited.max_file_bytes = 16384;
  testing::GoochRun r = run_gooch({"render", suite.string(), "--out", out.string()}, limited);
  EXPECT_EQ(r.code, 7) << r.out << r.err;
  EXPECT_NE(r.err.find((out / "big.png").string() + ": cannot write: File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "big.png"));
  EXPECT_TRUE(fs::exists(out / "small-a.png"));
  EXPECT_FALSE(fs::exists(out / "small-c.png"));  // the run stops at the failure
  EXPECT_TRUE(temporaries_in(work).empty());

  testing::GoochOptions unlimited;
  unlimited.cwd = work;
  r = run_gooch({"bless", suite.string()}, unlimited);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = snapshot(suite);
  write_suite(suite, 1024, 0.3);
  r = run_gooch({"bless", suite.string(), "--all"}, limited);
  EXPECT_EQ(r.code, 7) << r.out << r.err;
  EXPECT_NE(r.err.find((suite / "big.png").string() + ": cannot write: File too large"), std::string::npos) << r.err;
  const auto after = snapshot(suite);
  EXPECT_TRUE(after.at("big.png") == before.at("big.png")) << "changed";
  EXPECT_TRUE(after.at("big.provenance.json") == before.at("big.provenance.json")) << "changed";
  EXPECT_TRUE(temporaries_in(work).empty());
}

// A killed write leaves `.<name>.tmp-<pid>` behind; the next command that
// writes into that folder removes it, and never a live process's.
TEST_F(GlFileSizeLimit, BlessRemovesStaleTemporariesButNotALiveOnes) {
  const fs::path suite = work / "suite";
  write_suite(suite, 8, 0.1);
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const std::string stale = ".big.png.tmp-" + std::to_string(dead);
  const std::string live = ".big.png.tmp-" + std::to_string(getpid()) + "-0";  // this test process is alive
  std::ofstream(suite / stale) << "partial";
  std::ofstream(suite / live) << "in progress";
  testing::GoochOptions o;
  o.cwd = work;
  const testing::GoochRun r = run_gooch({"bless", suite.string()}, o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(suite / stale));
  EXPECT_TRUE(fs::exists(suite / live));
  EXPECT_TRUE(fs::exists(suite / "big.png"));
}

}  // namespace
}  // namespace gooch
