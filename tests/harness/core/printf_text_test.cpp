#include "harness/core/printf_text.h"

#include <gtest/gtest.h>

#include <string>

namespace gooch {
namespace {

TEST(PrintfText, FormatsLikePrintf) {
  EXPECT_EQ(printf_text("%d %s %.3f %-4s|", 42, "abc", 0.5, "x"), "42 abc 0.500 x   |");
  EXPECT_EQ(printf_text("%s", ""), "");
  EXPECT_EQ(printf_text("100%%"), "100%");
}

// Longer than either buffer it replaced (96 bytes in compare's summary, 256
// in the profile report): every character arrives, none after.
TEST(PrintfText, TextLongerThanTheOldBuffersArrivesWhole) {
  std::string long_path = "/work/out/";
  for (int i = 0; i < 60; ++i) long_path += "folder" + std::to_string(i) + "/";
  long_path += "end.png";
  ASSERT_GT(long_path.size(), 256u);
  const std::string text = printf_text("[%s] %.4f", long_path.c_str(), 0.25);
  EXPECT_EQ(text, "[" + long_path + "] 0.2500");
  EXPECT_EQ(text.size(), long_path.size() + 9);
  EXPECT_EQ(text.find('\0'), std::string::npos);
  // A number whose %f text alone is 300 characters (1e300 in full).
  const std::string huge = printf_text("%.1f", 1e300);
  EXPECT_EQ(huge.size(), 303u);
  EXPECT_EQ(huge.substr(0, 5), "10000");
  EXPECT_EQ(huge.substr(huge.size() - 2), ".0");
}

}  // namespace
}  // namespace gooch
