#!/bin/sh
# Runs one fuzz smoke run (fork mode) and fails only on a crash: a sanitizer
# report, a deadly signal or an exception other than gooch::Error, which
# libFuzzer counts in its "oom/timeout/crash: a/b/c" status lines. Running
# out of the memory or time limit inside a third-party decoder is logged
# and tolerated (see fuzz/CMakeLists.txt).
#
#   smoke_run.sh FUZZER SCRATCH ARTIFACTS SEED_CORPUS... [libFuzzer flags]
#
# SCRATCH, the corpus the run adds to, is emptied first, so that every run
# starts from the seed corpus alone, as CI's fresh clone does (a corpus grown
# by earlier local runs took other mutations); what a crash leaves
# (crash-*, oom-*, timeout-*) goes to ARTIFACTS, which is kept.
fuzzer=$1 scratch=$2 artifacts=$3
shift 3
rm -rf "$scratch"
mkdir -p "$scratch" "$artifacts" || exit 1
log=$(mktemp)
"$fuzzer" "$scratch" "$@" -artifact_prefix="$artifacts/" >"$log" 2>&1
status=$?
cat "$log"
crashes=$(grep -o 'oom/timeout/crash: [0-9]*/[0-9]*/[0-9]*' "$log" | tail -1 | cut -d/ -f5)
# AddressSanitizer's own out-of-memory reports (a decoder asking for more than
# the machine can map: assimp allocated 48 GB for a PLY declaring billions of
# vertices) are the same resource limit as libFuzzer's OOMs: in fork mode they
# end the run as a crash, so they are told apart here and tolerated like those.
# Any other sanitizer report still fails.
asan_oom='ERROR: AddressSanitizer: (allocator is out of memory|requested allocation size|out of memory)'
if grep -E 'ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer)|runtime error:|deadly signal|terminate called' "$log" |
     grep -qvE "$asan_oom" ||
   [ "${crashes:-0}" -gt 0 ]; then
  rm -f "$log"
  echo "fuzz smoke: crash found (exit $status); inputs in $artifacts:"
  ls -t "$artifacts" | head -5
  exit 1
fi
if grep -qE "$asan_oom" "$log"; then
  echo "fuzz smoke: an input exhausted AddressSanitizer's allocator (tolerated as an OOM; it ended the run early)"
fi
rm -f "$log"
echo "fuzz smoke: no crash (libFuzzer exit $status; OOMs and timeouts are tolerated)"
exit 0
