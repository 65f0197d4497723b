#!/bin/sh
# Fuzz smoke runs: configures a clang-14 build with libFuzzer in build/fuzz,
# builds only the fuzz targets and runs each for 15 s on its seed corpus
# (CTest label fuzz); each run must prove it fuzzed (fuzz/smoke_run.sh), and
# the smoke script's own refusals are checked beside them. The long-run
# command is at the top of fuzz/CMakeLists.txt.
set -eu
cd "$(dirname "$0")/.."
CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -DGOOCH_BUILD_FUZZERS=ON -DGOOCH_BUILD_TESTS=OFF \
  -DGOOCH_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build/fuzz --target fuzz_suite_parser fuzz_mesh_import fuzz_stl_reader fuzz_image_read fuzz_image_read_oiio -j"${JOBS:-2}"
ctest --test-dir build/fuzz -L fuzz --output-on-failure
