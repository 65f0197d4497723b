// The renderer key made from what a context reports, and the baseline and
// tolerance it selects.
#include "harness/runner/renderer_key.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <cstdlib>
#include <map>

#include "harness/core/paths.h"

namespace gooch::runner {
namespace {

namespace fs = std::filesystem;

gl::ContextInfo info(const std::string& renderer, const std::string& version, const std::string& vendor) {
  gl::ContextInfo i;
  i.gl_renderer = renderer;
  i.gl_version = version;
  i.gl_vendor = vendor;
  return i;
}

const gl::ContextInfo kLlvmpipe256 = info("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6", "Mesa/X.org");
const gl::ContextInfo kLlvmpipe128 = info("llvmpipe (LLVM 15.0.6, 128 bits)", "4.5 (Core Profile) Mesa 22.3.6", "Mesa/X.org");

TEST(RendererKey, LlvmpipeNamesItsVectorWidthAndDriver) {
  const RendererKey k = renderer_key(kLlvmpipe128);
  ASSERT_EQ(k.fields.size(), 3u);
  EXPECT_EQ(k.fields[0], (std::pair<std::string, std::string>{"renderer", "llvmpipe"}));
  EXPECT_EQ(k.fields[1], (std::pair<std::string, std::string>{"bits", "128"}));
  EXPECT_EQ(k.fields[2], (std::pair<std::string, std::string>{"driver", "mesa22.3.6"}));
  EXPECT_EQ(k.text(), "llvmpipe-128-mesa22.3.6");
  EXPECT_EQ(renderer_key(kLlvmpipe256).text(), "llvmpipe-256-mesa22.3.6");
  EXPECT_EQ(renderer_key(info("llvmpipe (LLVM 15.0.6)", "4.5 (Core Profile) Mesa 22.3.6", "Mesa/X.org")).text(),
            "llvmpipe-unknown-mesa22.3.6");
  EXPECT_EQ(key_problem(k.text()), "");
}

// The key is what the driver reports, nothing else: an environment that
// asks for other CPU features does not enter it (GL cannot say whether
// llvmpipe honoured it; tests/portability checks what it can observe).
TEST(RendererKey, TheEnvironmentDoesNotEnterTheKey) {
  const std::string before = renderer_key(kLlvmpipe256).text();
  setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse2", 1);
  const std::string with_caps = renderer_key(kLlvmpipe256).text();
  unsetenv("GALLIUM_OVERRIDE_CPU_CAPS");
  EXPECT_EQ(with_caps, before);
}

TEST(RendererKey, OtherRenderersHaveNoVectorFields) {
  EXPECT_EQ(renderer_key(info("softpipe", "3.3 (Core Profile) Mesa 22.3.6", "Mesa/X.org")).text(),
            "softpipe-mesa22.3.6");
  EXPECT_EQ(renderer_key(info("NVIDIA GeForce RTX 4090/PCIe/SSE2", "4.6.0 NVIDIA 535.104.05", "NVIDIA Corporation")).text(),
            "nvidia_geforce_rtx_4090_pcie_sse2-nvidia535.104.05");
  EXPECT_EQ(renderer_key(info("AMD Radeon RX 6800 (radeonsi, navi21, LLVM 15.0.6, DRM 3.49)",
                              "4.6 (Core Profile) Mesa 22.3.6", "AMD"))
                .text(),
            "amd_radeon_rx_6800-mesa22.3.6");
}

class BaselineSelection : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch-baselines-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  void touch(const std::string& name) { std::ofstream(dir / name) << "x"; }
  fs::path dir;
};

TEST_F(BaselineSelection, TheMostSpecificExistingKeyWinsThenTheDefault) {
  const fs::path reference = dir / "sphere.png";
  const std::string running = "llvmpipe-128-sse2-mesa22.3.6";
  touch("sphere.png");
  EXPECT_EQ(select_baseline(reference, running).path, reference);
  EXPECT_EQ(select_baseline(reference, running).key, "");
  // Other renderers' baselines and part-field names are never picked.
  touch("sphere@softpipe.png");
  touch("sphere@llvmpipe-12.png");
  touch("sphere@llvmpipe-256.png");
  EXPECT_EQ(select_baseline(reference, running).key, "");
  touch("sphere@llvmpipe.png");
  EXPECT_EQ(select_baseline(reference, running).key, "llvmpipe");
  EXPECT_EQ(select_baseline(reference, running).path, dir / "sphere@llvmpipe.png");
  touch("sphere@llvmpipe-128.png");
  EXPECT_EQ(select_baseline(reference, running).key, "llvmpipe-128");
  touch("sphere@llvmpipe-128-sse2-mesa22.3.6.png");
  EXPECT_EQ(select_baseline(reference, running).key, running);
  EXPECT_EQ(select_baseline(reference, running).describe(), "sphere@" + running + ".png (renderer key " + running + ")");
  // Another renderer of the same family still takes its own longest match.
  EXPECT_EQ(select_baseline(reference, "llvmpipe-256-avx2-mesa22.3.6").key, "llvmpipe-256");
  EXPECT_EQ(select_baseline(reference, "softpipe-mesa22.3.6").key, "softpipe");
}

TEST_F(BaselineSelection, KeyedFileNamesAreInjective) {
  // A case named "a@b" escapes its '@': its default never is case "a"'s keyed baseline for "b".
  EXPECT_EQ(output_file(dir, "a@b", ".png"), dir / "a~40b.png");
  EXPECT_EQ(keyed_reference(dir / "a.png", "b"), dir / "a@b.png");
  EXPECT_NE(keyed_reference(dir / "a.png", "b"), output_file(dir, "a@b", ".png"));
  EXPECT_EQ(keyed_reference(dir / "sub" / "x.exr", "softpipe-mesa22.3.6"), dir / "sub" / "x@softpipe-mesa22.3.6.exr");
}

TEST(KeyedTolerance, TheLongestMatchingKeyWins) {
  compare::Tolerance loose, looser;
  loose.threshold = 0.1;
  looser.threshold = 0.2;
  const std::map<std::string, compare::Tolerance> keyed = {{"llvmpipe", loose}, {"llvmpipe-128", looser}};
  EXPECT_EQ(select_tolerance(keyed, "llvmpipe-128-sse2-mesa22.3.6")->first, "llvmpipe-128");
  EXPECT_EQ(select_tolerance(keyed, "llvmpipe-128-sse2-mesa22.3.6")->second.threshold, 0.2);
  EXPECT_EQ(select_tolerance(keyed, "llvmpipe-256-avx2-mesa22.3.6")->first, "llvmpipe");
  EXPECT_FALSE(select_tolerance(keyed, "softpipe-mesa22.3.6"));
}

}  // namespace
}  // namespace gooch::runner
