# Every GL object gooch makes is created through an owner of
# harness/gl/gl_object.h (and every context through the backends' owned
# handles): no other file may call a GL or EGL/OSMesa creation function.
#   cmake -DROOT=<source dir> -P check_gl_owners.cmake
# The CTest test gl.owners runs it on the tree, and on a made-up file that
# breaks the rule (gl.owners-detects-a-raw-object).

cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<dir> -P check_gl_owners.cmake")
endif()
# Where creation may happen: the owners themselves.
set(owner_files harness/gl/gl_object.cpp harness/gl/egl_context.cpp harness/gl/osmesa_context.cpp)
set(creation "(glGen(Buffers|Textures|VertexArrays|Framebuffers|Renderbuffers|Queries|Samplers|ProgramPipelines|TransformFeedbacks)|glCreate(Shader|Program|ShaderProgramv|Buffers|Textures|VertexArrays|Framebuffers|Renderbuffers|Queries|Samplers|ProgramPipelines|TransformFeedbacks)|eglCreateContext|OSMesaCreateContext[A-Za-z]*|create_context_attribs)[ \t]*\\(")
set(sources "")
foreach(folder harness lighting models tests microbench fuzz)
  file(GLOB_RECURSE found RELATIVE ${ROOT} ${ROOT}/${folder}/*.h ${ROOT}/${folder}/*.cpp ${ROOT}/${folder}/*.inc)
  list(APPEND sources ${found})
endforeach()
set(errors "")
set(checked 0)
foreach(source IN LISTS sources)
  # tests/layering holds made-up violations for the checks' own tests.
  if(source MATCHES "^tests/layering/" OR source IN_LIST owner_files)
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS ${ROOT}/${source} hits REGEX "${creation}")
  foreach(hit IN LISTS hits)
    string(STRIP "${hit}" hit)
    if(hit MATCHES "^//")
      continue()
    endif()
    list(APPEND errors "${source}: creates a GL object without an owner (harness/gl/gl_object.h): ${hit}")
  endforeach()
endforeach()
if(errors)
  list(JOIN errors "\n  " text)
  message(FATAL_ERROR "GL objects without owners:\n  ${text}")
endif()
message(STATUS "gl owners: ${checked} files create no GL object outside harness/gl/gl_object.h")
