#!/usr/bin/env python3
"""The size of GitHub's step summary for a big run: `gooch report merge
--ci github` of one results.json of CASES cases, FAILING of them failing
with the messages, metrics, baselines and suite lines a real failure has.

  tools/summary-size.py --gooch build/ci/gooch --work /tmp/ci/summary [--cases 10000 --failing 1000]
"""
import argparse
import json
import os
import shutil
import subprocess


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--gooch", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--cases", type=int, default=10000)
    p.add_argument("--failing", type=int, default=1000)
    a = p.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(os.path.join(a.work, "run"))
    cases = []
    for i in range(a.cases):
        c = {"suite": "big", "name": "model-%05d-gooch-edges" % i, "status": "pass", "message": "",
             "location": {"file": "suites/big/suite.toml", "line": 12 + 7 * i}, "images": {},
             "render_ms": 5.0, "compare_ms": 1.0,
             "baseline": {"file": "model-%05d-gooch-edges.png" % i, "renderer_key": ""}}
        if i < a.failing:
            c["status"] = "fail"
            c["message"] = ("7839 pixels differ (fraction 0.306211 > max_fraction 0.002000); failing pixels: "
                            "62% surface, 30% silhouette lines, 8% crease lines")
            c["metrics"] = {"width": 384, "height": 384, "size_mismatch": False, "mean_abs": 0.01, "rms": 0.1048,
                            "psnr": 19.6, "max_error": 0.4824, "max_x": 129, "max_y": 25, "max_channel": 0,
                            "max_fail_error": 0.48, "count_over": 8000, "count_fail": 7839,
                            "fraction_failing": 0.306211}
        cases.append(c)
    run = {"format": "gooch-results", "version": 2, "suite": "big", "tool_version": "x", "renderer": "llvmpipe",
           "renderer_key": "llvmpipe-256-avx512-mesa22.3.6", "started_at": "", "shard": "1/1", "cases": cases}
    with open(os.path.join(a.work, "run", "results.json"), "w") as f:
        json.dump(run, f)
    summary = os.path.join(a.work, "summary.md")
    env = dict(os.environ, GITHUB_STEP_SUMMARY=summary, GITHUB_SERVER_URL="https://github.com",
               GITHUB_REPOSITORY="owner/repo", GITHUB_RUN_ID="123456789", GITHUB_SHA="0" * 40)
    r = subprocess.run([a.gooch, "report", "merge", os.path.join(a.work, "run", "results.json"), "--out",
                        os.path.join(a.work, "merged"), "--ci", "github"], env=env, capture_output=True, text=True)
    # The run itself fails (its cases do); the summary is what is measured.
    annotations = sum(1 for l in r.stdout.splitlines() if l.startswith("::error"))
    with open(summary, "rb") as f:
        md = f.read()
    rows = sum(1 for l in md.decode().splitlines() if l.startswith("| big/"))
    print("%d cases, %d failing: summary %d bytes (%.1f%% of 1 MiB), %d rows listed; %d annotations; exit %d" % (
        a.cases, a.failing, len(md), 100.0 * len(md) / (1 << 20), rows, annotations, r.returncode))


if __name__ == "__main__":
    main()
