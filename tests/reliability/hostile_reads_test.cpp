// No input can hang gooch or exhaust its memory, and no file-system error on
// an input path exits 10: FIFOs, devices, folders, sockets, symbolic link
// loops, unreadable files, oversized files and malformed results, each as
// the suite, a mesh, a reference, a results.json or the incremental state.
// Every gooch run here is killed after two minutes (gooch_process.h), so a
// hang fails its test.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "harness/core/error.h"
#include "models/mesh_import.h"
#include "tests/reliability/gooch_process.h"
#include "tests/support/gl_test.h"
#include "tests/support/slurp.h"

namespace gooch {
namespace {

namespace fs = std::filesystem;
using testing::run_gooch;

constexpr const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

class HostileReadsBase {
 protected:
  void make_work() {
    work = fs::temp_directory_path() / ("gooch-hostile-reads-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work);
    fs::create_directories(work / "suite");
    fs::permissions(work, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
  }
  void write_suite(const std::string& cases) {
    std::ofstream(work / "suite" / "suite.toml")
        << "name = \"reads\"\n[defaults]\nresolution = 8\nsamples = 1\n"
        << "model = { procedural = \"sphere\", tessellation = 2 }\nlighting = { model = \"lambert\" }\n"
        << cases;
  }
  testing::GoochRun gooch(const std::vector<std::string>& args, bool as_nobody = false) {
    testing::GoochOptions o;
    o.cwd = work;
    o.as_nobody = as_nobody;
    return run_gooch(args, o);
  }
  fs::path suite() const { return work / "suite"; }
  // Every path under work, to show that a refused run created nothing: no
  // output folder (out/ by default), no cache, no file beside the suite.
  std::set<fs::path> tree() const {
    std::set<fs::path> paths;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(work, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      paths.insert(it->path());
    }
    return paths;
  }
  // A run that must be refused before it writes anything.
  testing::GoochRun refused(const std::vector<std::string>& args, bool as_nobody = false) {
    const std::set<fs::path> before = tree();
    testing::GoochRun r = gooch(args, as_nobody);
    for (const fs::path& p : tree()) {
      EXPECT_TRUE(before.count(p)) << args[0] << " " << args[1] << " was refused but created " << p;
    }
    return r;
  }
  fs::path work;
};

class HostileReads : public ::testing::Test, public HostileReadsBase {
 protected:
  void SetUp() override { make_work(); }
  void TearDown() override { fs::remove_all(work); }
};

class GlHostileReads : public testing::GlTest, public HostileReadsBase {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    make_work();
  }
  void TearDown() override {
    fs::remove_all(work);
    testing::GlTest::TearDown();
  }
};

// Before: a FIFO as the suite blocked forever; /dev/zero read until 8 GB of
// memory were gone.
TEST_F(HostileReads, ASuiteThatIsNotARegularFileIsRefusedAtOnce) {
  ASSERT_EQ(mkfifo((work / "fifo.toml").c_str(), 0600), 0);
  fs::create_directories(work / "folder-suite" / "suite.toml");
  const struct {
    std::string path, kind;
  } cases[] = {{(work / "fifo.toml").string(), "it is a FIFO (named pipe), not a regular file"},
               {"/dev/zero", "it is a character device, not a regular file"},
               {(work / "folder-suite").string(), "it is a directory, not a regular file"}};
  for (const auto& c : cases) {
    const testing::GoochRun r = refused({"check", c.path});
    EXPECT_EQ(r.code, 6) << c.path << ": " << r.err;
    const std::string named = c.path == (work / "folder-suite").string() ? c.path + "/suite.toml" : c.path;
    EXPECT_NE(r.err.find(named + ": cannot read the suite file: " + c.kind), std::string::npos) << r.err;
  }
}

// Before: exit 10, "filesystem error: status: Too many levels of symbolic links".
TEST_F(HostileReads, FileSystemErrorsOnTheSuiteAreInputErrorsNamingThePath) {
  fs::create_symlink(work / "loop-b", work / "loop-a");
  fs::create_symlink(work / "loop-a", work / "loop-b");
  const std::string too_long = (work / std::string(300, 'n')).string();
  const struct {
    std::string path, reason;
  } cases[] = {{(work / "loop-a").string(), "Too many levels of symbolic links"},
               {too_long, "File name too long"},
               {(work / "missing" / "suite.toml").string(), "No such file or directory"}};
  for (const auto& c : cases) {
    const testing::GoochRun r = refused({"render", c.path});
    EXPECT_EQ(r.code, 6) << c.path << ": " << r.err;
    EXPECT_NE(r.err.find(c.path + ": cannot read the suite file: " + c.reason), std::string::npos) << r.err;
  }
}

TEST_F(HostileReads, AnUnreadableSuiteIsPermissionDenied) {
  write_suite("[[case]]\nname = \"a\"\n");
  fs::permissions(suite() / "suite.toml", fs::perms::owner_write);
  const testing::GoochRun r = refused({"render", (suite() / "suite.toml").string()}, /*as_nobody=*/true);
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find((suite() / "suite.toml").string() + ": cannot read the suite file: Permission denied"),
            std::string::npos)
      << r.err;
}

// A mesh or reference that could block or exhaust memory is rejected when
// the suite is read, with the line that names it (exit 6).
TEST_F(HostileReads, MeshesAndReferencesThatAreNotRegularFilesAreParseErrors) {
  ASSERT_EQ(mkfifo((suite() / "mesh.obj").c_str(), 0600), 0);
  write_suite("[[case]]\nname = \"a\"\nmodel = { file = \"mesh.obj\" }\n");
  testing::GoochRun r = refused({"render", suite().string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("suite.toml:9:18: case 'a': model: file: " + (suite() / "mesh.obj").string() +
                       ": cannot read the mesh file: it is a FIFO (named pipe), not a regular file"),
            std::string::npos)
      << r.err;

  ASSERT_EQ(mkfifo((suite() / "b.png").c_str(), 0600), 0);  // case b's default reference
  write_suite("[[case]]\nname = \"b\"\n");
  r = refused({"check", suite().string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("suite.toml:8:8: case 'b': name: " + (suite() / "b.png").string() +
                       ": cannot read the reference image: it is a FIFO (named pipe), not a regular file"),
            std::string::npos)
      << r.err;

  fs::create_symlink(suite() / "loop2.png", suite() / "loop1.png");
  fs::create_symlink(suite() / "loop1.png", suite() / "loop2.png");
  write_suite("[[case]]\nname = \"c\"\nreference = \"loop1.png\"\n");
  r = refused({"check", suite().string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("case 'c': reference: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Too many levels of symbolic links"), std::string::npos) << r.err;
}

// Before: a 2 GB sparse OBJ took 12-34 s to be rejected.
TEST_F(HostileReads, AnOversizedMeshIsRejectedBeforeItIsRead) {
  const fs::path big = suite() / "big.obj";
  std::ofstream(big) << kTriangle;
  fs::resize_file(big, std::uint64_t(2) << 30);  // sparse: no blocks, 2 GiB of size
  write_suite("[[case]]\nname = \"a\"\nmodel = { file = \"big.obj\" }\n");
  const testing::GoochRun r = refused({"render", suite().string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find(big.string() + ": cannot read the mesh file: 2.0 GiB, over the 1.0 GiB limit for a mesh file"),
            std::string::npos)
      << r.err;
  // And in the importer itself, for a caller that did not parse a suite.
  try {
    (void)models::import_mesh(big);
    FAIL() << "imported";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("over the 1.0 GiB limit"), std::string::npos) << e.what();
  }
}

// assimp opens the files a mesh names itself; they go through the same
// checks, so a FIFO as an OBJ's material library cannot block the import.
TEST_F(HostileReads, FilesAMeshNamesCannotBlockTheImport) {
  ASSERT_EQ(mkfifo((work / "materials.mtl").c_str(), 0600), 0);
  std::ofstream(work / "tri.obj") << "mtllib materials.mtl\nmtllib /dev/zero\nusemtl red\n" << kTriangle;
  const models::Mesh mesh = models::import_mesh(work / "tri.obj");
  EXPECT_EQ(mesh.indices.size(), 3u);
}

// Before: exit 10 for a results.json holding 1e999999.
TEST_F(HostileReads, ReportMergeOfBadResultsIsAnInputErrorNamingTheFile) {
  std::ofstream(work / "overflow.json") << "{\"format\": \"gooch-results\", \"cases\": [{\"x\": 1e999999}]}";
  std::ofstream(work / "garbage.json") << "\x89PNG not json at all";
  std::ofstream(work / "wrong.json") << "{\"cases\": 3}";
  ASSERT_EQ(mkfifo((work / "fifo.json").c_str(), 0600), 0);
  const struct {
    const char* file;
    const char* says;
  } cases[] = {{"overflow.json", ": not valid JSON: "},
               {"garbage.json", ": not valid JSON: "},
               {"wrong.json", ": cases: expected an array"},
               {"fifo.json", ": cannot read the results file: it is a FIFO (named pipe), not a regular file"}};
  for (const auto& c : cases) {
    const testing::GoochRun r = gooch({"report", "merge", (work / c.file).string(), "--out", (work / "merged").string()});
    EXPECT_EQ(r.code, 6) << c.file << ": " << r.err;
    EXPECT_NE(r.err.find((work / c.file).string() + c.says), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(work / "merged"));
}

// A shard's results.json names the images the merge copies: one that leads
// out of the shard's images/ folder is never read or copied (its path is
// made relative to the merged folder, as before), so a results.json cannot
// make the merge read or write outside the folders it was given.
TEST_F(HostileReads, ReportMergeCopiesOnlyImagesInsideTheShardsImagesFolder) {
  fs::create_directories(work / "shard" / "images");
  std::ofstream(work / "secret.txt") << "not for the report";
  std::ofstream(work / "shard" / "images" / "a.actual.png") << "bytes of an image";
  std::ofstream(work / "shard" / "results.json")
      << R"({"format": "gooch-results", "shard": "1/1", "cases": [{"suite": "s", "name": "a", "status": "fail",
            "images": {"actual": "images/a.actual.png", "up": "images/../../secret.txt", "abs": ")"
      << (work / "secret.txt").string() << R"("}}]})";
  const testing::GoochRun r = gooch({"report", "merge", (work / "shard" / "results.json").string(), "--out",
                                     (work / "merged").string(), "--ci", "none"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(testing::slurp(work / "merged" / "images" / "a.actual.png"), "bytes of an image");
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(work / "merged")) files += e.is_regular_file();
  EXPECT_EQ(files, 4u);  // the one image, results.json, junit.xml, index.html
  EXPECT_FALSE(fs::exists(work / "merged" / "secret.txt"));
  EXPECT_FALSE(fs::exists(work / "secret.txt.png"));
}

TEST_F(GlHostileReads, AnIncrementalStateThatIsNotARegularFileIsAnInputError) {
  write_suite("[[case]]\nname = \"a\"\n");
  const fs::path out = work / "check";
  fs::create_directories(out);
  ASSERT_EQ(mkfifo((out / "incremental.json").c_str(), 0600), 0);
  const testing::GoochRun r = gooch({"check", suite().string(), "--incremental", "--out", out.string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find((out / "incremental.json").string() +
                       ": cannot read the incremental state: it is a FIFO (named pipe), not a regular file"),
            std::string::npos)
      << r.err;
}

TEST_F(GlHostileReads, AMeshWhoseMaterialLibraryIsAFifoStillRenders) {
  ASSERT_EQ(mkfifo((suite() / "materials.mtl").c_str(), 0600), 0);
  std::ofstream(suite() / "tri.obj") << "mtllib materials.mtl\n" << kTriangle;
  write_suite("[[case]]\nname = \"tri\"\nmodel = { file = \"tri.obj\" }\n");
  const testing::GoochRun r = gooch({"render", suite().string(), "--out", (work / "render").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(work / "render" / "tri.png"));
}

}  // namespace
}  // namespace gooch
