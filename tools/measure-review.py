#!/usr/bin/python3
"""Measures what docs/performance.md reports for reviewing a red run:

  load   the reviewer's page of a 1000-case red run, served by `gooch review`,
         in headless Chromium: from navigation to the first case shown (its
         first image drawn in the viewer), ROUNDS page loads interleaved with
         the page of a 2-case run (the floor on the same machine and load; one case
         cannot be made red by swapping references).
  bless  accepting 100 failing cases: `gooch bless --from RUN` against
         re-rendering them with `gooch bless`, ROUNDS rounds interleaved, the
         references put back to the failing ones before each.

Usage: tools/measure-review.py GOOCH [load|bless|both] [ROUNDS]
Prints each round, then median and min. Work files go under /tmp/review-measure.
"""
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

GOOCH = os.path.abspath(sys.argv[1])
WHAT = sys.argv[2] if len(sys.argv) > 2 else "both"
ROUNDS = int(sys.argv[3]) if len(sys.argv) > 3 else 5
WORK = "/tmp/review-measure"


def suite_text(n, resolution, samples):
    lines = ['name = "measure"', "[defaults]", f"resolution = {resolution}", f"samples = {samples}",
             'lighting = { model = "gooch" }', "tolerance = { threshold = 0.0 }"]
    for i in range(n):
        shape = ("sphere", "cube", "torus")[i % 3]
        lines += ["[[case]]", f'name = "case-{i:04d}"', f'model = {{ procedural = "{shape}" }}',
                  f"transform = {{ rotate = [0.0, {i * 7 % 360}.0, 0.0] }}"]
    return "\n".join(lines) + "\n"


def red_run(name, n, resolution, samples):
    """A suite of n cases blessed, each reference then replaced by another
    case's image (so every case fails with a diff), and its red check."""
    root = os.path.join(WORK, name)
    shutil.rmtree(root, ignore_errors=True)
    suite = os.path.join(root, "suite")
    os.makedirs(suite)
    with open(os.path.join(suite, "suite.toml"), "w") as f:
        f.write(suite_text(n, resolution, samples))
    subprocess.run([GOOCH, "bless", suite], check=True, stdout=subprocess.DEVNULL)
    pngs = sorted(p for p in os.listdir(suite) if p.endswith(".png"))
    for i, p in enumerate(pngs):
        shutil.copy(os.path.join(suite, pngs[(i + 1) % len(pngs)]), os.path.join(root, p))
    for p in pngs:
        shutil.copy(os.path.join(root, p), os.path.join(suite, p))
    red = os.path.join(root, "red")
    r = subprocess.run([GOOCH, "check", suite, "--out", red], stdout=subprocess.DEVNULL)
    assert r.returncode == 2, r.returncode
    return root, suite, red, pngs


def summary(label, values):
    print(f"{label}: median {statistics.median(values):.0f} ms, min {min(values):.0f} ms, "
          f"max {max(values):.0f} ms ({len(values)} rounds)")


def uptime():
    with open("/proc/loadavg") as f:
        return f.read().split()[:3]


def serve(red, suite):
    server = subprocess.Popen([GOOCH, "review", red, suite, "--exit-after-idle", "300"], stdout=subprocess.PIPE,
                              text=True)
    while True:
        line = server.stdout.readline()
        if line.startswith("review: http://"):
            return server, line.split("review: ", 1)[1].strip()


def measure_load():
    """Interleaved with the same page of a 2-case run (the browser's own floor
    on this machine, at this load)."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.support.ui import WebDriverWait
    _, suite, red, _ = red_run("load", 1000, 32, 1)
    _, one_suite, one_red, _ = red_run("one", 2, 32, 1)
    size = os.path.getsize(os.path.join(red, "index.html"))
    print(f"1000-case report: index.html {size / 1e6:.1f} MB, load average {uptime()}")
    servers = [serve(red, suite), serve(one_red, one_suite)]
    options = webdriver.ChromeOptions()
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--window-size=1400,1000"):
        options.add_argument(a)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.set_page_load_timeout(300)
    times = {"1000 cases": [], "2 cases": []}
    try:
        for i in range(ROUNDS):
            for label, (_, url) in (("1000 cases", servers[0]), ("2 cases", servers[1])):
                driver.get("about:blank")
                driver.get(url)
                WebDriverWait(driver, 300).until(lambda d: d.execute_script("return window.goochFirstCaseShownMs"))
                t = driver.execute_script("return window.goochFirstCaseShownMs")
                times[label].append(t)
                print(f"round {i + 1}: {label}: first case shown {t:.0f} ms after navigation")
    finally:
        driver.quit()
        for server, _ in servers:
            server.terminate()
            server.wait()
    for label, values in times.items():
        summary(f"navigation to first case shown, {label}", values)
    print(f"load average after: {uptime()}")


def measure_bless():
    root, suite, red, pngs = red_run("bless", 100, 256, 4)
    print(f"100 failing cases at 256x256, 4 samples; load average {uptime()}")

    def restore():
        for p in pngs:
            shutil.copy(os.path.join(root, p), os.path.join(suite, p))
        for p in os.listdir(suite):
            if "@" in p:
                os.remove(os.path.join(suite, p))

    def timed(args):
        restore()
        t0 = time.perf_counter()
        subprocess.run([GOOCH, *args], check=True, stdout=subprocess.DEVNULL)
        return (time.perf_counter() - t0) * 1000

    from_run, rerender = [], []
    for i in range(ROUNDS):
        a = timed(["bless", suite, "--from", red, "--default"])
        b = timed(["bless", suite])
        from_run.append(a)
        rerender.append(b)
        print(f"round {i + 1}: bless --from {a:.0f} ms, bless (render) {b:.0f} ms, ratio {b / a:.1f}")
    restore()
    summary("bless --from RUN --default (100 cases)", from_run)
    summary("bless, rendering the 100 cases", rerender)
    print(f"load average after: {uptime()}")


os.makedirs(WORK, exist_ok=True)
os.environ.setdefault("MESA_SHADER_CACHE_DIR", os.path.join(WORK, "mesa-shader-cache"))
if WHAT in ("load", "both"):
    measure_load()
if WHAT in ("bless", "both"):
    measure_bless()
shutil.rmtree(WORK, ignore_errors=True)
