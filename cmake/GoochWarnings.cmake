# Warning and sanitizer flags applied to every gooch target through
# gooch_target_defaults(target).
add_library(gooch_flags INTERFACE)
target_compile_options(gooch_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
  -Wconversion -Wno-sign-conversion -Wnull-dereference -Wdouble-promotion -Wformat=2)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict inside libstdc++'s std::string concatenation at
  # -O2 (GCC bug 105651, fixed in 13): a false positive in the library, not here.
  target_compile_options(gooch_flags INTERFACE -Wno-restrict)
endif()
if(GOOCH_WERROR)
  target_compile_options(gooch_flags INTERFACE -Werror)
endif()
# The sanitizer flags are also the installed package's (GoochInstall.cmake):
# its static libraries are then instrumented, and what links them needs the
# sanitizer runtime.
set(GOOCH_SANITIZER_COMPILE_OPTIONS "")
set(GOOCH_SANITIZER_LINK_OPTIONS "")
if(GOOCH_SANITIZE)
  set(GOOCH_SANITIZER_COMPILE_OPTIONS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  set(GOOCH_SANITIZER_LINK_OPTIONS -fsanitize=address,undefined)
  target_compile_options(gooch_flags INTERFACE ${GOOCH_SANITIZER_COMPILE_OPTIONS})
  target_link_options(gooch_flags INTERFACE ${GOOCH_SANITIZER_LINK_OPTIONS})
endif()
# Includes name paths from the repository root ("harness/compare/flip.h"),
# also in a project that builds only part of the tree (tests/layering).
get_filename_component(GOOCH_ROOT ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)
target_include_directories(gooch_flags INTERFACE ${GOOCH_ROOT})
target_compile_definitions(gooch_flags INTERFACE GOOCH_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

function(gooch_target_defaults target)
  target_link_libraries(${target} PUBLIC gooch_flags)
endfunction()
