#!/usr/bin/env python3
"""Whole-process time of comparing two 1024x1024 PNGs: `gooch compare` against
OpenImageIO's `idiff` (Debian openimageio-tools) and against NVIDIA's FLIP
tool (github.com/NVlabs/flip, its C++ `flip` built separately; never a
dependency of gooch).

Each command is a cold process, run ROUNDS times, interleaved round by round
(a, b, c, ..., a, b, c, ...) so that the load of a shared machine reaches all
alike; per command the median and the minimum (the floor) of the wall times
are printed, and each gooch row's ratio against its rival (median / median,
min / min). Outputs go to a temporary folder.

  tools/bench-compare.py [--rounds 21] [--gooch build/ci/gooch] [--flip /tmp/flip/flip] [--markdown]

The pair: two renders of the paper suite (references/paper/sphere-gooch.png
and sphere-gooch-exact.png, the same sphere shaded by two Gooch variants)
scaled to 1024x1024 with oiiotool, written as RGBA 8-bit PNGs (zlib level 6,
as most tools write them). The rows compare like with like: both sides read
both PNGs and print their metrics; the FLIP rows both compute LDR-FLIP and
print its mean and weighted quartiles, once without and once with the magma
error map written as a PNG (NVIDIA's tool writes one unless -nerm).
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def default_gooch():
    for b in ("build/release/gooch", "build/ci/gooch"):
        p = os.path.join(HERE, b)
        if os.access(p, os.X_OK):
            return p
    return os.path.join(HERE, "build/ci/gooch")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=21)
    ap.add_argument("--gooch", default=os.environ.get("GOOCH", default_gooch()))
    ap.add_argument("--flip", default=os.environ.get("NVIDIA_FLIP", shutil.which("flip") or "/tmp/flip/flip"))
    ap.add_argument("--idiff", default=shutil.which("idiff") or "idiff")
    ap.add_argument("--markdown", action="store_true", help="print the table as Markdown too")
    args = ap.parse_args()
    for name, path in (("gooch", args.gooch), ("idiff", args.idiff), ("NVIDIA flip", args.flip)):
        if not (os.access(path, os.X_OK)):
            sys.exit(f"bench-compare: no {name} at {path}")
    oiiotool = shutil.which("oiiotool")
    if not oiiotool:
        sys.exit("bench-compare: oiiotool not found (Debian: openimageio-tools)")

    work = tempfile.mkdtemp(prefix="gooch-bench-compare.")
    try:
        ref, test = os.path.join(work, "ref.png"), os.path.join(work, "test.png")
        for src, dst in (("sphere-gooch.png", ref), ("sphere-gooch-exact.png", test)):
            subprocess.run([oiiotool, os.path.join(HERE, "references/paper", src), "--resize", "1024x1024",
                            "--compression", "zip:6", "-o", dst], check=True)
        out = os.path.join(work, "out")
        os.makedirs(out)
        g, f = args.gooch, args.flip
        # (label, argv, rival label or None)
        rows = [
            ("idiff", [args.idiff, ref, test], None),
            ("gooch compare", [g, "compare", ref, test], "idiff"),
            ("NVIDIA flip, no map (-nerm)", [f, "-r", ref, "-t", test, "-nerm", "-d", out], None),
            ("gooch compare --flip", [g, "compare", ref, test, "--flip"], "NVIDIA flip, no map (-nerm)"),
            ("NVIDIA flip, magma map", [f, "-r", ref, "-t", test, "-d", out], None),
            ("gooch compare --flip-map", [g, "compare", ref, test, "--flip-map", os.path.join(out, "g.png")],
             "NVIDIA flip, magma map"),
        ]
        # Each must run (exit codes: gooch 0/1/2 are verdicts; idiff 0-2 likewise; flip 0).
        for label, argv, _ in rows:
            r = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            if r.returncode not in (0, 1, 2):
                sys.exit(f"bench-compare: {label} exited {r.returncode}:\n{r.stdout}")
            if label in ("gooch compare --flip", "NVIDIA flip, no map (-nerm)"):
                print(f"--- {label}\n{r.stdout.strip()}\n")
        times = {label: [] for label, _, _ in rows}
        for _ in range(args.rounds):
            for label, argv, _ in rows:
                t0 = time.perf_counter()
                subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                times[label].append(time.perf_counter() - t0)
        load = os.getloadavg()[0]
        print(f"{args.rounds} rounds, interleaved; load average {load:.1f} on {os.cpu_count()} cores")
        lines = ["| command (1024x1024 PNG pair) | median | min | vs | median ratio | min ratio |",
                 "|---|---|---|---|---|---|"]
        for label, _, rival in rows:
            med, lo = statistics.median(times[label]), min(times[label])
            vs = ratio_med = ratio_min = ""
            if rival:
                vs = rival
                ratio_med = f"{statistics.median(times[rival]) / med:.1f}x faster"
                ratio_min = f"{min(times[rival]) / lo:.1f}x faster"
            print(f"{label:32s} median {med * 1000:7.1f} ms  min {lo * 1000:7.1f} ms"
                  + (f"   {ratio_med} (min: {ratio_min}) than {rival}" if rival else ""))
            lines.append(f"| `{label}` | {med * 1000:.0f} ms | {lo * 1000:.0f} ms | {vs} | {ratio_med} | {ratio_min} |")
        if args.markdown:
            print("\n" + "\n".join(lines))
    finally:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
