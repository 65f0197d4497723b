// Renderer keys as text: syntax, the whole-field prefix rule and its order.
#include "harness/core/renderer_key.h"

#include <gtest/gtest.h>

namespace gooch {
namespace {

TEST(RendererKeyMatch, WholeFieldPrefixesMatchAndCountTheirFields) {
  const std::string running = "llvmpipe-128-sse2-mesa22.3.6";
  EXPECT_EQ(key_match("", running), 0);  // the default matches every renderer
  EXPECT_EQ(key_match("llvmpipe", running), 1);
  EXPECT_EQ(key_match("llvmpipe-128", running), 2);
  EXPECT_EQ(key_match("llvmpipe-128-sse2", running), 3);
  EXPECT_EQ(key_match(running, running), 4);
  // Part of a field, another value, or more fields than the running key: no match.
  EXPECT_FALSE(key_match("llvmpipe-12", running));
  EXPECT_FALSE(key_match("llvm", running));
  EXPECT_FALSE(key_match("llvmpipe-256", running));
  EXPECT_FALSE(key_match("softpipe", running));
  EXPECT_FALSE(key_match(running + "-extra", running));
  EXPECT_FALSE(key_match("128", running));  // fields match by position
}

TEST(RendererKeyMatch, PrefixesComeMostSpecificFirst) {
  EXPECT_EQ(key_prefixes("llvmpipe-256-avx2-mesa22.3.6"),
            (std::vector<std::string>{"llvmpipe-256-avx2-mesa22.3.6", "llvmpipe-256-avx2", "llvmpipe-256", "llvmpipe"}));
  EXPECT_EQ(key_prefixes("softpipe-mesa22.3.6"), (std::vector<std::string>{"softpipe-mesa22.3.6", "softpipe"}));
}

TEST(RendererKeySyntax, OnlyLowerCaseDigitsDotsAndUnderscoresInNonEmptyFields) {
  EXPECT_EQ(key_problem("llvmpipe-128-sse4.1-mesa22.3.6"), "");
  EXPECT_EQ(key_problem("nvidia_geforce_rtx_4090_pcie_sse2-nvidia535.104.05"), "");
  EXPECT_NE(key_problem(""), "");
  EXPECT_NE(key_problem("llvmpipe--128"), "");
  EXPECT_NE(key_problem("-llvmpipe"), "");
  EXPECT_NE(key_problem("llvmpipe-"), "");
  EXPECT_NE(key_problem("LLVMpipe"), "");
  EXPECT_NE(key_problem("llvm pipe"), "");
  EXPECT_NE(key_problem("../x"), "");
  EXPECT_NE(key_problem("a@b"), "");
  EXPECT_NE(key_problem("a/b"), "");
}

}  // namespace
}  // namespace gooch
