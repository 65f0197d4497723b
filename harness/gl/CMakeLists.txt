# GL context backends behind one interface (context.h), one file a backend, and
# the per-context table of GL entry points (gl.h). Nothing links libGL or
# libOpenGL: entry points come from the backend's GetProcAddress, and libOSMesa
# is opened at run time, so one binary serves EGL and OSMesa.
add_library(gooch_gl STATIC
  gl.cpp
  gl_object.cpp
  gl_errors.cpp
  context.cpp
  egl_context.cpp
  osmesa_context.cpp)
gooch_target_defaults(gooch_gl)
target_link_libraries(gooch_gl PUBLIC gooch_core PRIVATE OpenGL::EGL ${CMAKE_DL_LIBS})
