// Shared main of every test binary: keeps Mesa's shader cache inside the
// build tree (CTest sets MESA_SHADER_CACHE_DIR; this covers direct runs), so
// tests write nothing under the user's home.
#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char** argv) {
  setenv("MESA_SHADER_CACHE_DIR", GOOCH_BINARY_DIR "/mesa-shader-cache", 0);
  // Tests set uniforms strictly (harness/render/program.h), run by CTest or not.
  setenv("GOOCH_STRICT_UNIFORMS", "1", 0);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
