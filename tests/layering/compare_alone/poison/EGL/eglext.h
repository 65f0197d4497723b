// Poisoned: the comparison library must build without this header (tests/layering/CMakeLists.txt).
#error "gooch_compare includes <EGL/eglext.h>: it must know nothing of GL, EGL or OpenImageIO"
