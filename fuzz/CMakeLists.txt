# libFuzzer targets (clang only: -fsanitize=fuzzer,address,undefined) for the
# code that reads untrusted input: the suite parser, the mesh importers
# (OBJ, PLY, STL through assimp into our clean-up) and the image loader.
# Every gooch library of this build is compiled with the same sanitizers
# plus fuzzer-no-link coverage, so the fuzzers see our code's branches.
#
# Smoke runs (CTest label fuzz, 15 s each): tools/fuzz-smoke.sh.
# Long runs, one target at a time, from the repository root:
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -DGOOCH_BUILD_FUZZERS=ON \
#     -DGOOCH_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build/fuzz --target fuzz_suite_parser fuzz_mesh_import fuzz_image_read
#   mkdir -p build/fuzz/corpus/suite && build/fuzz/fuzz/fuzz_suite_parser build/fuzz/corpus/suite \
#     fuzz/corpus/suite -max_total_time=3600 -rss_limit_mb=2048 -jobs=2 -workers=2
# with LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp ASAN_OPTIONS=fast_unwind_on_malloc=0
# in the environment for the mesh and image targets (leaks inside assimp and
# OpenImageIO; see lsan.supp), or -detect_leaks=0 for speed.
# (the first corpus folder collects new inputs; likewise fuzz_mesh_import with
# fuzz/corpus/mesh_obj, mesh_ply, mesh_stl and fuzz_image_read with fuzz/corpus/image).
# A crash leaves crash-<hash> in the working directory: fix it, then add the
# input to the target's corpus folder here.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GOOCH_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++-14")
endif()

set(GOOCH_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# Instrument every gooch target (they all link gooch_flags).
target_compile_options(gooch_flags INTERFACE ${GOOCH_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
target_link_options(gooch_flags INTERFACE -fsanitize=address,undefined)

function(gooch_add_fuzzer name source)
  add_executable(${name} ${source})
  gooch_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

gooch_add_fuzzer(fuzz_suite_parser suite_parser_fuzzer.cpp gooch_suite)
gooch_add_fuzzer(fuzz_mesh_import mesh_import_fuzzer.cpp gooch_models)
gooch_add_fuzzer(fuzz_stl_reader stl_reader_fuzzer.cpp gooch_models)
gooch_add_fuzzer(fuzz_image_read image_read_fuzzer.cpp gooch_image_io)

# Smoke runs: 15 s each on the seed corpus, with a fixed seed so that CI
# repeats the same mutations (a faster machine only goes further along them)
# (read-only: new inputs go to a scratch folder in the build tree, emptied
# at the start of each run, and what a crash leaves to artifacts/<target>,
# kept: smoke_run.sh). Fork mode with -ignore_ooms and
# -ignore_timeouts: OpenEXR allocates whatever size a corrupt attribute
# declares (measured: a 1.9 GB string) and assimp can spin on a malformed
# file; those are the decoders' resource limits, not memory errors, so they
# are logged, not failed (smoke_run.sh). A sanitizer report or an exception other than
# gooch::Error still fails the run. Leak checking is off for the mesh and
# image targets: LeakSanitizer finds leaks inside assimp and OpenImageIO on
# malformed files, and telling them from ours needs whole stacks (slow
# unwinding, ~100x fewer runs); lsan.supp has the suppressions for long runs.
foreach(run suite_parser:suite:1 mesh_import:mesh_obj,mesh_ply,mesh_stl:0 stl_reader:mesh_stl:1 image_read:image:0)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 target)
  list(GET parts 1 corpora)
  list(GET parts 2 leaks)
  string(REPLACE "," ";" corpora ${corpora})
  set(dirs "")
  foreach(c IN LISTS corpora)
    list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${c})
  endforeach()
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${target})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${target})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${target})  # fork mode's fuzz-N.log files
  file(MAKE_DIRECTORY ${work})
  add_test(NAME fuzz.${target} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_run.sh $<TARGET_FILE:fuzz_${target}> ${scratch} ${artifacts} ${dirs}
           -max_total_time=15 -rss_limit_mb=2048 -seed=1 -timeout=20 -fork=1 -ignore_ooms=1 -ignore_timeouts=1)
  # Fork mode does not pass -detect_leaks to its children; the environment does.
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz WORKING_DIRECTORY ${work} TIMEOUT 120
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=${leaks}")
endforeach()
