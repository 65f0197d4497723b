# libFuzzer targets (clang only: -fsanitize=fuzzer,address,undefined) for the
# code that reads untrusted input: the suite parser, the mesh importers
# (OBJ, PLY, STL through assimp into our clean-up), the PNG reader
# (fuzz_image_read) and the formats read through OpenImageIO
# (fuzz_image_read_oiio: EXR, TIFF).
# Every gooch library of this build is compiled with the same sanitizers
# plus fuzzer-no-link coverage, so the fuzzers see our code's branches.
#
# Smoke runs (CTest label fuzz, 15 s each): tools/fuzz-smoke.sh.
# Long runs, one target at a time, from the repository root:
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -DGOOCH_BUILD_FUZZERS=ON \
#     -DGOOCH_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build/fuzz --target fuzz_suite_parser fuzz_mesh_import fuzz_image_read fuzz_image_read_oiio
#   mkdir -p build/fuzz/corpus/suite && build/fuzz/fuzz/fuzz_suite_parser build/fuzz/corpus/suite \
#     fuzz/corpus/suite -max_total_time=3600 -rss_limit_mb=2048 -jobs=2 -workers=2
# with LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp ASAN_OPTIONS=fast_unwind_on_malloc=0
# in the environment for the mesh and image targets (leaks inside assimp and
# OpenImageIO; see lsan.supp), or -detect_leaks=0 for speed.
# (the first corpus folder collects new inputs; likewise fuzz_mesh_import with
# fuzz/corpus/mesh_obj, mesh_ply, mesh_stl, fuzz_image_read with fuzz/corpus/image and
# fuzz_image_read_oiio with fuzz/corpus/image_oiio).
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
  target_compile_definitions(${name} PRIVATE GOOCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
endfunction()

gooch_add_fuzzer(fuzz_suite_parser suite_parser_fuzzer.cpp gooch_suite)
gooch_add_fuzzer(fuzz_mesh_import mesh_import_fuzzer.cpp gooch_models)
gooch_add_fuzzer(fuzz_stl_reader stl_reader_fuzzer.cpp gooch_models)
gooch_add_fuzzer(fuzz_image_read image_read_fuzzer.cpp gooch_image_io)
gooch_add_fuzzer(fuzz_image_read_oiio image_read_oiio_fuzzer.cpp gooch_image_io)

# Smoke runs: 15 s each on the seed corpus, with a fixed seed so that CI
# repeats the same mutations (a faster machine only goes further along them)
# (read-only: new inputs go to a scratch folder in the build tree, emptied
# at the start of each run, and what a crash leaves to artifacts/<target>,
# kept: smoke_run.sh). Each must run at least its minimum of inputs, set an
# order of magnitude below what it runs on a loaded 2-core machine, so that
# only a run that stalled or never started misses it (a minimum, not a speed
# test), and fails on a missing binary or seed folder or a non-zero
# libFuzzer exit.
# Fork mode with -ignore_ooms and -ignore_timeouts: OpenEXR allocates
# whatever size a corrupt attribute declares (measured: a 1.9 GB string) and
# assimp can spin on a malformed file; those are the decoders' resource
# limits, not memory errors, so they are logged, not failed (smoke_run.sh).
# A sanitizer report or an exception other than gooch::Error still fails the
# run. Leaks: the suite parser is checked while it fuzzes; the mesh and
# image targets reach assimp and OpenImageIO, which leak on malformed files,
# so they fuzz with leak checking off and smoke_run.sh then runs every kept
# input once with LeakSanitizer and lsan.supp, failing on any leak that no
# third-party suppression names (a leak in gooch's code).
#   target:seed folders:minimum inputs:leak check
foreach(run suite_parser:suite:4000:fuzzing mesh_import:mesh_obj,mesh_ply,mesh_stl:150:after
            stl_reader:mesh_stl:1000:fuzzing
            image_read:image:15000:after image_read_oiio:image_oiio:10:after)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 target)
  list(GET parts 1 corpora)
  list(GET parts 2 min_inputs)
  list(GET parts 3 leaks)
  string(REPLACE "," ";" corpora ${corpora})
  set(dirs "")
  foreach(c IN LISTS corpora)
    list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${c})
  endforeach()
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${target})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${target})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${target})  # fork mode's fuzz-N.log files
  file(MAKE_DIRECTORY ${work})
  if(leaks STREQUAL "fuzzing")
    set(suppressions -)
    set(detect_leaks 1)
  else()
    set(suppressions ${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp)
    set(detect_leaks 0)
  endif()
  add_test(NAME fuzz.${target}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_run.sh $<TARGET_FILE:fuzz_${target}> ${scratch} ${artifacts}
                   ${min_inputs} ${suppressions} ${dirs} --
                   -max_total_time=15 -rss_limit_mb=2048 -seed=1 -timeout=20 -fork=1 -ignore_ooms=1 -ignore_timeouts=1)
  # Fork mode does not pass -detect_leaks to its children; the environment does.
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz WORKING_DIRECTORY ${work} TIMEOUT 180
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=${detect_leaks}")
endforeach()

# The smoke runs fail when they do not fuzz: smoke_run.sh given a missing
# binary or seed folder, or a fuzzer (fuzz/smoke_test/fake_fuzzer.sh) that
# exits non-zero, runs too few inputs, reports nothing, crashes or leaks in
# the leak pass, must fail saying so (smoke_test/expect_refusal.cmake).
set(fake ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test/fake_fuzzer.sh)
set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/suite)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/refusals)
set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/refusals)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/empty-corpus)
foreach(refusal
    "no-binary;;no fuzzer binary at;${CMAKE_CURRENT_BINARY_DIR}/no-such-fuzzer|-|${seeds}"
    "no-corpus;few;seed corpus .*/no-such-corpus is not a folder;${fake}|-|${CMAKE_CURRENT_SOURCE_DIR}/corpus/no-such-corpus"
    "empty-corpus;few;seed corpus .*/empty-corpus is empty;${fake}|-|${CMAKE_CURRENT_BINARY_DIR}/empty-corpus"
    "fuzzer-exit-status;exit-1;libFuzzer exited 1;${fake}|-|${seeds}"
    "oom-exit-without-an-oom;exit-71-no-oom;libFuzzer exited 71;${fake}|-|${seeds}"
    "too-few-inputs;few;only 3 inputs ran, fewer than the 1000 this smoke must run;${fake}|-|${seeds}"
    "no-inputs-reported;silent;libFuzzer reported no executed inputs;${fake}|-|${seeds}"
    "crash;crash;crash found;${fake}|-|${seeds}"
    "leak-in-gooch;leak-after;the leak pass .* found a leak no suppression names;${fake}|${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp|${seeds}")
  list(GET refusal 0 name)
  list(GET refusal 1 mode)
  list(GET refusal 2 expected)
  list(GET refusal 3 tail)
  string(REPLACE "|" ";" tail "${tail}")
  list(POP_FRONT tail binary suppressions)
  list(JOIN tail "|" seed_args)
  add_test(NAME fuzz.smoke-refuses.${name}
           COMMAND ${CMAKE_COMMAND} -DSMOKE=${CMAKE_CURRENT_SOURCE_DIR}/smoke_run.sh "-DEXPECT=${expected}" -DFAKE=${mode}
                   "-DARGS=${binary}|${scratch}|${artifacts}|1000|${suppressions}|${seed_args}|--"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test/expect_refusal.cmake)
  set_tests_properties(fuzz.smoke-refuses.${name} PROPERTIES LABELS fuzz TIMEOUT 60)
endforeach()
