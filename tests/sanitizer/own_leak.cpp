// A deliberate leak in gooch's own code, for the sanitizer build. With
// --leak it drops the last pointer to an image that gooch's image library
// made (to_float); without, it frees everything. own_leak_test.cmake runs it
// both ways under the suite's LeakSanitizer options, the third-party
// suppressions (lsan-suppressions.txt) included: the leak must be reported
// and fail the process, and the clean run must pass. So the suppressions
// cannot hide a leak of gooch's.
#include <cstring>

#include "harness/image/image.h"

namespace {

gooch::ImageF* volatile g_image = nullptr;

// Not inlined: when main returns no frame still holds the pointer.
[[gnu::noinline]] void make_image(bool leak) {
  g_image = new gooch::ImageF(gooch::to_float(gooch::Image8(64, 64, 4, 128)));
  if (!leak) delete g_image;
  g_image = nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  make_image(argc > 1 && std::strcmp(argv[1], "--leak") == 0);
  return 0;
}
