#pragma once
// One triangle over the viewport that reads a multisample texture: the MSAA
// resolve (render_target.h) as a draw. It uses shaders/resolve.vert (the
// triangle comes from gl_VertexID, so `vertex_array` is an empty one) and
// leaves the GL state as it found it.

#include "harness/gl/gl.h"
#include "harness/render/program.h"

namespace gooch::render {

struct FullscreenDraw {
  const Program* program = nullptr;
  const char* sampler = "";      // the program's sampler2DMS, bound to unit 0
  GLuint samples = 0;            // the multisample texture it reads
  GLuint framebuffer = 0;        // drawn into, over (0, 0, width, height)
  int width = 0, height = 0;
  GLuint vertex_array = 0;
};

// Draws it with depth test, blending, culling, scissor, stencil and polygon
// offset off and polygons filled, then puts back the program, vertex array,
// unit 0's multisample texture, the active unit, the polygon mode and those
// switches. The framebuffer and viewport are the caller's to set again.
void draw_fullscreen(const FullscreenDraw& d);

}  // namespace gooch::render
