// A made-up file that breaks the layering (never compiled): the include scan
// must name both lines (CTest test layering.includes-detects-a-violation).
#include <GL/glcorearb.h>

#include "harness/gl/gl.h"
#include "harness/image/image.h"
