// A made-up file that breaks the layering (never compiled): the include scan
// must name all three lines (CTest test layering.includes-detects-a-violation).
#include <GL/glcorearb.h>

#include "harness/gl/gl.h"
#include "harness/core/status.h"
#include "harness/image/image.h"
