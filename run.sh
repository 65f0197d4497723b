#!/usr/bin/env bash
# The quick-start commands (README.md). Each does its own setup: installs
# missing Debian packages (tools/setup-deps.sh), configures and builds.
#   ./run.sh figures [gooch figures options]   the main job: the paper's figures
#   ./run.sh test    [ctest options]           the whole test suite: the fuzz smoke runs
#                                              (clang build in build/fuzz; GOOCH_SKIP_FUZZ=1 skips
#                                              them), then every CTest test of the main build
#   ./run.sh test-sanitize [ctest options]     every CTest test of the `debug` preset's build
#                                              (build/debug: ASan + UBSan, leaks found; only the
#                                              third-party leaks of tests/sanitizer/lsan-suppressions.txt
#                                              are suppressed)
# Under CI=true the main build uses the `ci` preset (warnings are errors).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
job=${1:-}
[ $# -gt 0 ] && shift
case "$job" in
  figures|test|test-sanitize) ;;
  *) echo "usage: ./run.sh figures|test|test-sanitize [options]" >&2; exit 5 ;;
esac

tools/setup-deps.sh
preset=release
if [ "${CI:-}" = "true" ]; then preset=ci; fi
if [ "$job" = test-sanitize ]; then preset=debug; fi
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"

# Mesa's shader cache stays in the build tree, never in $HOME.
export MESA_SHADER_CACHE_DIR="$PWD/build/$preset/mesa-shader-cache"
case "$job" in
  figures)
    exec "build/$preset/gooch" figures "$@"
    ;;
  test)
    if [ "${GOOCH_SKIP_FUZZ:-0}" != "1" ]; then
      JOBS="$(nproc)" tools/fuzz-smoke.sh
    else
      echo "run.sh: GOOCH_SKIP_FUZZ=1: fuzz smoke runs skipped"
    fi
    exec ctest --preset "$preset" -j "$(nproc)" "$@"
    ;;
  test-sanitize)
    exec ctest --preset "$preset" -j "$(nproc)" "$@"
    ;;
esac
