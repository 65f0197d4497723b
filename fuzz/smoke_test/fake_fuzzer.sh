#!/bin/sh
# A stand-in for a libFuzzer binary, for fuzz/smoke_test/expect_refusal.cmake:
# FAKE_FUZZER says how it behaves, so that each of smoke_run.sh's refusals
# can be made to happen.
#   exit-1        runs 50000 inputs, then exits 1
#   exit-71-no-oom  runs 50000 inputs, counts no OOM, exits 71 (libFuzzer's OOM code)
#   few           runs 3 inputs, exits 0
#   silent        prints nothing, exits 0
#   crash         a sanitizer report, exits 0
#   leak-after    fuzzes cleanly; the leak pass (-runs=0) reports a leak
for a in "$@"; do
  [ "$a" = "-runs=0" ] && leak_pass=1
done
case "$FAKE_FUZZER" in
  exit-1) echo "#50000	DONE   cov: 10 ft: 10 corp: 1/1b exec/s: 3333"; exit 1 ;;
  exit-71-no-oom) echo "#50000: cov: 10 ft: 10 corp: 1 exec/s 3333 oom/timeout/crash: 0/0/0 time: 15s job: 9"; exit 71 ;;
  few) echo "#3	DONE   cov: 10 ft: 10 corp: 1/1b exec/s: 1"; exit 0 ;;
  silent) exit 0 ;;
  crash) echo "==1==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x1"; echo "#50000 DONE"; exit 0 ;;
  leak-after)
    if [ -n "${leak_pass:-}" ]; then
      echo "==1==ERROR: LeakSanitizer: detected memory leaks"
      echo "Direct leak of 16 byte(s) in 1 object(s) allocated from:"
      echo "    #0 0x1 in operator new(unsigned long)"
      echo "    #1 0x2 in gooch::models::import_mesh models/mesh_import.cpp:10"
      exit 1
    fi
    echo "#50000	DONE   cov: 10 ft: 10 corp: 1/1b exec/s: 3333"; exit 0 ;;
esac
echo "FAKE_FUZZER='$FAKE_FUZZER' is none of the modes" >&2
exit 2
