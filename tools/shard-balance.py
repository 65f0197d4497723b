#!/usr/bin/env python3
"""How even gooch's shards are: the longest shard's time over the mean,
cut by count against cut by recorded durations (check --durations).

  tools/shard-balance.py --gooch build/ci/gooch --work /tmp/ci/balance [--rounds 3]

Writes a suite of 304 cases whose costs differ about 100x: 4 on meshes of
1.05M-1.3M triangles (icosphere 8, UV sphere 64, torus 64, teapot 32, each
its own mesh) and 300 on a small UV sphere, all 256x256. The cut by count
takes every N-th case by name, so how it falls depends on the names: two
namings are measured, "spread" (the big cases 1 apart by name: one a shard
at N = 4) and "together" (the big cases 4 apart: all in one shard at N = 2
and 4). For each: bless, one unsharded `check --write-durations`, then for
N = 2 and 4 every shard of both cuts, one after another, each as a fresh CI
job (its own empty out/, so meshes are built, not read from the mesh
cache); rounds interleaved. A shard's time is its process's wall time and,
less sensitive to a loaded host, its CPU time (user + system, all threads).
Prints each round and the medians, with the load average.
"""
import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time

SMALL = 300
BIG = ['{ procedural = "icosphere", tessellation = 8 }', '{ procedural = "sphere", tessellation = 64 }',
       '{ procedural = "torus", tessellation = 64 }', '{ procedural = "teapot", tessellation = 32 }']


def write_suite(folder, spacing):
    """Cases c000..c303 in name order; the big ones every `spacing`-th."""
    os.makedirs(folder, exist_ok=True)
    lines = ['name = "balance"', "", "[defaults]", "resolution = [256, 256]", "samples = 1", ""]
    big_at = {spacing * i: model for i, model in enumerate(BIG)}
    small = 0
    for i in range(SMALL + len(BIG)):
        lines += ["[[case]]", 'name = "c%03d"' % i]
        if i in big_at:
            lines += ["model = " + big_at[i], 'lighting = { model = "gooch", kd = [0.5, 0.45, 0.30] }', ""]
        else:
            lines += ['model = { procedural = "sphere", tessellation = 2 }',
                      'lighting = { model = "phong", kd = [0.%02d, 0.5, 0.5], ka = 0.0 }' % (10 + small % 80), ""]
            small += 1
    with open(os.path.join(folder, "suite.toml"), "w") as f:
        f.write("\n".join(lines))


def timed(cmd, cwd):
    shutil.rmtree(os.path.join(cwd, "out"), ignore_errors=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if r.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (r.returncode, " ".join(cmd), r.stdout[-2000:]))
    return wall, cpu


def load():
    return open("/proc/loadavg").read().split()[0]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--gooch", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--rounds", type=int, default=3)
    a = p.parse_args()
    gooch = os.path.abspath(a.gooch)
    work = os.path.abspath(a.work)
    scenarios = {"spread": 1, "together": 4}
    for name, spacing in scenarios.items():
        suite = os.path.join(work, name, "suite")
        jobs = os.path.join(work, name, "job")
        os.makedirs(jobs, exist_ok=True)
        write_suite(suite, spacing)
        subprocess.run([gooch, "bless", suite], cwd=jobs, check=True, stdout=subprocess.DEVNULL)
        durations = os.path.join(work, name, "durations.json")
        wall, cpu = timed([gooch, "check", suite, "--ci", "none", "--write-durations", durations], jobs)
        print("%s: unsharded check %.1f s wall, %.1f s CPU (%d cases), load %s" % (
            name, wall, cpu, SMALL + len(BIG), load()), flush=True)
    ratios = {}
    for r in range(a.rounds):
        for name in scenarios:
            suite = os.path.join(work, name, "suite")
            jobs = os.path.join(work, name, "job")
            durations = os.path.join(work, name, "durations.json")
            for n in (2, 4):
                for cut in ("count", "durations"):
                    extra = ["--durations", durations] if cut == "durations" else []
                    times = [timed([gooch, "check", suite, "--ci", "none", "--shard", "%d/%d" % (k, n)] + extra, jobs)
                             for k in range(1, n + 1)]
                    for i, what in enumerate(("wall", "cpu")):
                        t = [x[i] for x in times]
                        ratios.setdefault((name, n, cut, what), []).append(max(t) / statistics.mean(t))
                    print("round %d %-8s N=%d %-9s wall %s s, CPU %s s: longest/mean %.3f wall, %.3f CPU (load %s)" % (
                        r + 1, name, n, cut, " ".join("%.1f" % x[0] for x in times),
                        " ".join("%.1f" % x[1] for x in times), ratios[(name, n, cut, "wall")][-1],
                        ratios[(name, n, cut, "cpu")][-1], load()), flush=True)
    print()
    for (name, n, cut, what), rs in sorted(ratios.items()):
        print("%-8s N=%d %-9s %-4s longest/mean median %.3f (min %.3f, max %.3f, %d rounds)" % (
            name, n, cut, what, statistics.median(rs), min(rs), max(rs), len(rs)))


if __name__ == "__main__":
    main()
