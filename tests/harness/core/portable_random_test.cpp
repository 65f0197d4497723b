// unit_random (harness/core/portable_random.h) reads the engine's raw
// outputs, whose sequence the C++ standard fixes ([rand.predef]: the 10000th
// output of a default-constructed std::mt19937 is 4123659995).
#include "harness/core/portable_random.h"

#include <gtest/gtest.h>

namespace gooch {
namespace {

TEST(PortableRandom, IsTheEnginesRawOutputOverTwoToThe32) {
  std::mt19937 engine;
  engine.discard(9999);
  EXPECT_EQ(unit_random(engine), 4123659995.0 / 4294967296.0);
  std::mt19937 a(7), b(7);
  for (int i = 0; i < 1000; ++i) {
    const double u = unit_random(a);
    EXPECT_EQ(u, double(b()) / 4294967296.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace gooch
