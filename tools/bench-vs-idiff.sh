#!/usr/bin/env bash
# Whole-suite check time: `gooch check SUITE` (one process: render, compare,
# reports) against the conventional pipeline, `gooch render SUITE` and then
# OpenImageIO's `idiff` (openimageio-tools) once per image against its
# reference. Each is timed from a cold process RUNS times (default 5); the
# median and minimum are printed. Uses hyperfine when it is installed, else
# a loop over `date +%s%N`.
#
#   tools/bench-vs-idiff.sh [SUITE_DIR] [RUNS]
#   GOOCH=build/release/gooch tools/bench-vs-idiff.sh references/paper 5
#   INTERLEAVED=1 tools/bench-vs-idiff.sh references/paper 9
#
# INTERLEAVED=1 runs the two in rounds (check, render + idiff, check, ...)
# instead of one block after the other, and prints the median, minimum and
# maximum of each round's ratio: on hosts whose speed drifts within minutes
# (these VMs: the same binary 30-40% slower from one hour to the next), a
# ratio of two blocks measures the drift as much as the tools.
#
# idiff gets the suite's default threshold (-fail 0.0118, -failpercent 0.2) so
# it does comparable work, but it has no shift radius, so its verdicts may
# differ; only the time is compared here, and idiff's exit status is ignored.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
suite=${1:-$here/references/paper}
runs=${2:-5}
gooch=${GOOCH:-$here/build/release/gooch}
[ -x "$gooch" ] || { echo "bench-vs-idiff: no gooch binary at $gooch (set GOOCH=...)" >&2; exit 1; }
command -v idiff >/dev/null || { echo "bench-vs-idiff: idiff not found (Debian: openimageio-tools)" >&2; exit 1; }
work=$(mktemp -d "${TMPDIR:-/tmp}/gooch-bench-vs-idiff.XXXXXX")
trap 'rm -rf "$work"' EXIT

check_cmd="'$gooch' check '$suite' --out '$work/check' >/dev/null 2>&1 || true"
# Render, then one idiff process per rendered image (its reference is the
# suite's <case>.png).
idiff_cmd="rm -rf '$work/render' && '$gooch' render '$suite' --out '$work/render' >/dev/null 2>&1 && \
for a in '$work'/render/*.png; do idiff -q -fail 0.0118 -failpercent 0.2 \"$suite/\$(basename \"\$a\")\" \"\$a\" >/dev/null 2>&1 || true; done"

if [ -n "${INTERLEAVED:-}" ]; then
  ms() { local t0 t1; t0=$(date +%s%N); bash -c "$1"; t1=$(date +%s%N); echo $(( (t1 - t0) / 1000000 )); }
  : > "$work/rounds"
  for ((i = 0; i < runs; ++i)); do
    c=$(ms "$check_cmd")
    b=$(ms "$idiff_cmd")
    echo "$c $b" >> "$work/rounds"
    awk -v i=$((i + 1)) -v c="$c" -v b="$b" 'BEGIN { printf "round %d: gooch check %d ms, render + idiff %d ms, %.1fx\n", i, c, b, b / c }'
  done
  sort -n -k1,1 "$work/rounds" | awk -v n="$runs" '{ c[NR] = $1 } END { printf "gooch check: median %d ms, min %d ms\n", (n % 2) ? c[(n + 1) / 2] : (c[n / 2] + c[n / 2 + 1]) / 2, c[1] }'
  sort -n -k2,2 "$work/rounds" | awk -v n="$runs" '{ b[NR] = $2 } END { printf "render + idiff: median %d ms, min %d ms\n", (n % 2) ? b[(n + 1) / 2] : (b[n / 2] + b[n / 2 + 1]) / 2, b[1] }'
  awk '{ print $2 / $1 }' "$work/rounds" | sort -g | awk -v n="$runs" '{ r[NR] = $1 } END {
    printf "ratio per round: median %.1fx, min %.1fx, max %.1fx (%d rounds)\n", (n % 2) ? r[(n + 1) / 2] : (r[n / 2] + r[n / 2 + 1]) / 2, r[1], r[n], n }'
  exit 0
fi

if command -v hyperfine >/dev/null; then
  hyperfine --runs "$runs" --warmup 0 --shell bash -n "gooch check" "$check_cmd" \
    -n "gooch render + idiff per image" "$idiff_cmd"
  exit 0
fi

time_runs() {  # name, command: prints median and min of $runs runs, in seconds
  local name=$1 cmd=$2 times=()
  for ((i = 0; i < runs; ++i)); do
    local t0 t1
    t0=$(date +%s%N)
    bash -c "$cmd"
    t1=$(date +%s%N)
    times+=($(( (t1 - t0) / 1000000 )))
  done
  printf '%s\n' "${times[@]}" | sort -n | awk -v name="$name" -v n="$runs" '
    { t[NR] = $1 }
    END { m = (n % 2) ? t[(n + 1) / 2] : (t[n / 2] + t[n / 2 + 1]) / 2;
          printf "%-32s median %8.3f s   min %8.3f s   (%d runs)\n", name, m / 1000, t[1] / 1000, n }'
}
images=$(find "$suite" -maxdepth 1 -name '*.png' | wc -l)
echo "suite $suite: $images reference images; gooch $gooch"
time_runs "gooch check" "$check_cmd"
time_runs "gooch render + idiff per image" "$idiff_cmd"
