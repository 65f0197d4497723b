#!/bin/sh
# One fuzz smoke run (fork mode) that proves it fuzzed and fails on a crash.
#
#   smoke_run.sh FUZZER SCRATCH ARTIFACTS MIN_INPUTS LEAK_SUPPRESSIONS SEED_CORPUS... -- [libFuzzer flags]
#
# Fails (exit 1) when
#   - FUZZER is not an executable file, or a SEED_CORPUS folder is missing or empty;
#   - libFuzzer exits non-zero (a crash it did not ignore, a failed start);
#   - fewer than MIN_INPUTS inputs ran (libFuzzer's "#N" count): a run that
#     stopped early or never got going did not fuzz;
#   - a crash was found: a sanitizer report, a deadly signal or an exception
#     other than gooch::Error (libFuzzer's "oom/timeout/crash: a/b/c" count);
#   - LEAK_SUPPRESSIONS is a file and the leak pass finds a leak it does not
#     suppress.
# Running out of the memory or time limit inside a third-party decoder is
# logged and tolerated (see fuzz/CMakeLists.txt).
#
# The leak pass: fuzzing runs with leak checking off (whole stacks, needed to
# tell a third-party leak from gooch's, make every malloc ~100x slower), then
# every input the run kept and every seed runs once more with
# LeakSanitizer on, whole stacks and LEAK_SUPPRESSIONS (which names each
# tolerated third-party leak and why). A leak with no suppressed frame, one
# in gooch's own code, fails; the suppressions used are printed. "-" for
# LEAK_SUPPRESSIONS: leaks are checked while fuzzing (no third-party code).
#
# SCRATCH, the corpus the run adds to, is emptied first, so that every run
# starts from the seed corpus alone, as CI's fresh clone does; what a crash
# leaves (crash-*, leak-*, oom-*, timeout-*) goes to ARTIFACTS, which is kept.
fuzzer=$1 scratch=$2 artifacts=$3 min_inputs=$4 suppressions=$5
shift 5
seeds=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  seeds="$seeds $1"
  shift
done
[ "${1:-}" = "--" ] && shift

fail() {
  echo "fuzz smoke: FAIL: $*"
  exit 1
}
[ -f "$fuzzer" ] && [ -x "$fuzzer" ] || fail "no fuzzer binary at $fuzzer"
[ -n "$seeds" ] || fail "no seed corpus given"
for d in $seeds; do
  [ -d "$d" ] || fail "seed corpus $d is not a folder"
  [ -n "$(ls -A "$d")" ] || fail "seed corpus $d is empty"
done
case "$min_inputs" in
  '' | *[!0-9]*) fail "MIN_INPUTS '$min_inputs' is not a number" ;;
esac

rm -rf "$scratch"
mkdir -p "$scratch" "$artifacts" || fail "cannot make $scratch or $artifacts"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# shellcheck disable=SC2086 # the seed folders are separate arguments
"$fuzzer" "$scratch" $seeds "$@" -artifact_prefix="$artifacts/" >"$log" 2>&1
status=$?
raw_status=$status
cat "$log"

crashes=$(grep -o 'oom/timeout/crash: [0-9]*/[0-9]*/[0-9]*' "$log" | tail -1 | cut -d/ -f5)
# AddressSanitizer's own out-of-memory reports (a decoder asking for more than
# the machine can map: assimp allocated 48 GB for a PLY declaring billions of
# vertices) are the same resource limit as libFuzzer's OOMs: in fork mode they
# end the run as a crash, so they are told apart here and tolerated like those.
# Any other sanitizer report still fails.
asan_oom='ERROR: AddressSanitizer: (allocator is out of memory|requested allocation size|out of memory)'
if grep -E 'ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|LeakSanitizer)|runtime error:|deadly signal|terminate called' "$log" |
     grep -qvE "$asan_oom" ||
   [ "${crashes:-0}" -gt 0 ]; then
  echo "fuzz smoke: crash found (exit $status); inputs in $artifacts:"
  ls -t "$artifacts" | head -5
  fail "crash"
fi
# In fork mode libFuzzer exits with the exit code of its last failed job, even
# when that job was an ignored OOM (71, -ignore_ooms) or timeout (70,
# -ignore_timeouts): those two codes pass only when its counts show such a job
# and no crash. Any other non-zero exit fails.
counts=$(grep -o 'oom/timeout/crash: [0-9]*/[0-9]*/[0-9]*' "$log" | tail -1 | cut -d' ' -f2)
ooms=$(echo "$counts" | cut -d/ -f1)
timeouts=$(echo "$counts" | cut -d/ -f2)
if [ "$status" -eq 71 ] && [ "${ooms:-0}" -gt 0 ]; then
  status=0
elif [ "$status" -eq 70 ] && [ "${timeouts:-0}" -gt 0 ]; then
  status=0
fi
[ "$status" -eq 0 ] || fail "libFuzzer exited $status"
# Executed inputs: the largest "#N" of libFuzzer's status lines (fork mode
# adds up its jobs' runs).
inputs=$(grep -oE '^#[0-9]+' "$log" | tr -d '#' | sort -n | tail -1)
[ -n "$inputs" ] || fail "libFuzzer reported no executed inputs"
[ "$inputs" -ge "$min_inputs" ] || fail "only $inputs inputs ran, fewer than the $min_inputs this smoke must run"
if grep -qE "$asan_oom" "$log"; then
  echo "fuzz smoke: an input exhausted AddressSanitizer's allocator (tolerated as an OOM; it ended the run early)"
fi

if [ "$suppressions" != "-" ]; then
  [ -f "$suppressions" ] || fail "no leak suppressions file at $suppressions"
  kept=$(find "$scratch" -type f | wc -l)
  # -runs=0: each corpus input once, then exit; LeakSanitizer checks every
  # input whose allocations outlive it, and the process at exit.
  # shellcheck disable=SC2086
  ASAN_OPTIONS="detect_leaks=1:fast_unwind_on_malloc=0:malloc_context_size=64" \
    LSAN_OPTIONS="suppressions=$suppressions:print_suppressions=1" \
    "$fuzzer" -runs=0 -rss_limit_mb=2048 -timeout=20 "$scratch" $seeds >"$log" 2>&1
  leak_status=$?
  if grep -q 'ERROR: LeakSanitizer' "$log" || [ "$leak_status" -ne 0 ]; then
    cat "$log"
    fail "the leak pass over $kept kept inputs and the seeds found a leak no suppression names (exit $leak_status)"
  fi
  echo "fuzz smoke: leak pass over $kept kept inputs and the seeds: no leak outside the suppressed third-party ones"
  sed -n '/Suppressions used:/,$p' "$log"
fi
echo "fuzz smoke: $inputs inputs ran, no crash (libFuzzer exit $raw_status; OOMs and timeouts are tolerated)"
exit 0
