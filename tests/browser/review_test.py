#!/usr/bin/python3
"""The reviewer's page in a real browser (headless Chromium driven by
Selenium), served by `gooch review` from a real red run:

- filter chips show the right cases, search narrows them;
- the slider and blink views change what the canvas shows;
- the zoom readout equals the images' pixel values at three known pixels
  (read from the PNG files here with Pillow);
- Accept writes the keyed baseline and the next `gooch check` passes; Undo
  puts the old state back; Accept all shown accepts what the filter shows;
- a request without the token, with a wrong Host, or naming a case that is
  not in the manifest is refused and changes nothing.

Usage: review_test.py GOOCH_BINARY. Exit 0 pass, 1 fail, 77 skipped (what it
needs is missing; under CI=true that is a failure, never a skip).
"""
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

SKIP = 77


def missing(what):
    if os.environ.get("CI") == "true":
        print(f"review_test: {what} is missing, and under CI=true a browser test never skips "
              "(tools/setup-deps.sh installs it from deps/debian-packages.txt)", file=sys.stderr)
        sys.exit(1)
    print(f"review_test: skipped: {what} is missing (tools/setup-deps.sh installs it)")
    sys.exit(SKIP)


try:
    from PIL import Image
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.common.exceptions import StaleElementReferenceException
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait
except ImportError as e:
    missing(f"a Python module ({e.name}: Debian's python3-selenium, python3-pil)")

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
DRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
for path, package in ((CHROMIUM, "chromium"), (DRIVER, "chromium-driver")):
    if not os.access(path, os.X_OK):
        missing(f"{path} (Debian's {package})")

GOOCH = sys.argv[1]
failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def gooch(*args, expect=None):
    r = subprocess.run([GOOCH, *args], capture_output=True, text=True)
    if expect is not None and r.returncode != expect:
        raise SystemExit(f"gooch {' '.join(args)}: exit {r.returncode}, expected {expect}\n{r.stdout}{r.stderr}")
    return r


SUITE = """name = "review"
[defaults]
resolution = 48
samples = 1
lighting = { model = "gooch" }
tolerance = { threshold = 0.0 }
[[case]]
name = "sphere"
model = { procedural = "sphere", tessellation = 3 }
[[case]]
name = "cube"
model = { procedural = "cube" }
[[case]]
name = "torus"
model = { procedural = "torus" }
"""


def snapshot(folder):
    files = {}
    for root, _, names in os.walk(folder):
        for n in names:
            p = os.path.join(root, n)
            with open(p, "rb") as f:
                files[os.path.relpath(p, folder)] = hashlib.sha256(f.read()).hexdigest()
    return files


def request(url, method="GET", body=None, headers=None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(url, data=data, method=method, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


def main():
    work = tempfile.mkdtemp(prefix="gooch-review-test-")
    server = None
    driver = None
    try:
        suite = os.path.join(work, "suite")
        os.makedirs(suite)
        with open(os.path.join(suite, "suite.toml"), "w") as f:
            f.write(SUITE)
        gooch("bless", suite, expect=0)
        # The sphere judged against the cube's image: it fails; the torus has no reference.
        shutil.copy(os.path.join(suite, "cube.png"), os.path.join(suite, "sphere.png"))
        os.remove(os.path.join(suite, "torus.png"))
        red = os.path.join(work, "red")
        gooch("check", suite, "--out", red, expect=3)
        with open(os.path.join(red, "results.json")) as f:
            results = json.load(f)
        key = results["renderer_key"]
        status = {c["name"]: c["status"] for c in results["cases"]}
        check(status == {"sphere": "fail", "cube": "pass", "torus": "missing-reference"}, f"the red run: {status}")

        server = subprocess.Popen([GOOCH, "review", red, suite, "--exit-after-idle", "120"],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        url = None
        deadline = time.time() + 30
        while time.time() < deadline and url is None:
            line = server.stdout.readline()
            if not line:
                break
            print("gooch review: " + line.rstrip())
            if line.startswith("review: http://"):
                url = line.split("review: ", 1)[1].strip()
        if url is None:
            raise SystemExit("gooch review printed no URL")
        base, token = url.split("/?token=")
        check(base.startswith("http://127.0.0.1:"), f"served on 127.0.0.1 only: {base}")
        check(len(token) == 64, "the token is 32 random bytes")

        # ---- Refusals: nothing changes ----------------------------------------------
        before = snapshot(suite)
        for path in ("/", "/index.html", "/api/state", "/images/sphere.actual.png", "/results.json"):
            code, _ = request(base + path)
            check(code == 403, f"GET {path} without the token: {code}")
        code, _ = request(base + "/?token=" + "0" * 64)
        check(code == 403, f"a wrong token: {code}")
        code, _ = request(base + "/api/accept", "POST", {"cases": ["sphere"]})
        check(code == 403, f"POST /api/accept without the token: {code}")
        code, _ = request(base + "/api/accept", "POST", {"cases": ["sphere"]},
                          {"Cookie": "gooch_review=" + "f" * 64})
        check(code == 403, f"POST /api/accept with a forged cookie: {code}")
        code, _ = request(base + "/?token=" + token, headers={"Host": "attacker.example:80"})
        check(code == 403, f"a request for another Host (DNS rebinding): {code}")
        for names in (["cube"], ["../../sphere"], ["sphere", "nosuchcase"]):
            code, body = request(base + "/api/accept?token=" + token, "POST", {"cases": names})
            check(code == 409 and b"not in the run's manifest" in body, f"accept {names}: {code} {body[:120]!r}")
        code, _ = request(base + "/../suite/suite.toml?token=" + token)
        check(code in (400, 404), f"a path outside the report: {code}")
        code, _ = request(base + "/suite.toml?token=" + token)
        check(code == 404, f"a file the report does not name: {code}")
        check(snapshot(suite) == before, "the refused requests changed nothing in the suite")

        # ---- The page ---------------------------------------------------------------
        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for a in ("--headless", "--no-sandbox", "--disable-gpu", "--window-size=1400,1000"):
            options.add_argument(a)
        driver = webdriver.Chrome(service=Service(DRIVER), options=options)
        wait = WebDriverWait(driver, 20)
        driver.get(url)
        wait.until(lambda d: d.find_element(By.TAG_NAME, "body").get_attribute("data-review-ready") == "3")
        # The worst case comes first (report order): the viewer shows it on load.
        viewer = driver.find_element(By.ID, "viewer")
        check(viewer.get_attribute("data-case") == "torus",
              f"the first case shown is the worst one, missing its reference ({viewer.get_attribute('data-case')})")

        def visible():
            names = []
            for s in driver.find_elements(By.CSS_SELECTOR, "section.case"):
                if s.is_displayed():
                    names.append(s.find_element(By.TAG_NAME, "h2").text.split("review/")[-1].split()[0])
            return sorted(names)

        def chip(name):
            return driver.find_element(By.CSS_SELECTOR, f'.chip[data-status="{name}"]')

        check(chip("fail").text == "fail 1" and chip("pass").text == "pass 1"
              and chip("missing-reference").text == "missing-reference 1" and chip("all").text == "all 3",
              "chips count by status")
        chip("fail").click()
        check(visible() == ["sphere"], f"chip fail shows the failing case: {visible()}")
        chip("missing-reference").click()
        check(visible() == ["torus"], f"chip missing-reference: {visible()}")
        chip("all").click()
        check(visible() == ["cube", "sphere", "torus"], f"chip all: {visible()}")
        search = driver.find_element(By.ID, "search")
        search.send_keys("cub")
        check(visible() == ["cube"], f"search narrows: {visible()}")
        search.clear()
        driver.execute_script("document.getElementById('search').dispatchEvent(new Event('input'))")
        check(visible() == ["cube", "sphere", "torus"], "search cleared")

        # A click on a case makes it the one in the viewer.
        driver.find_element(By.CSS_SELECTOR, "#case-2 h2").click()
        check(viewer.get_attribute("data-case") == "sphere", "a click selects the case")
        wait.until(lambda d: "reference" in (viewer.get_attribute("data-loaded") or "")
                   and "actual" in (viewer.get_attribute("data-loaded") or ""))

        def canvas_pixels(canvas_id="view"):
            return driver.execute_script(
                "var c = document.getElementById(arguments[0]);"
                "return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data).join(',');",
                canvas_id)

        def mode(name):
            driver.find_element(By.CSS_SELECTOR, f'#viewer [data-mode="{name}"]').click()

        # Slider: all reference at 0, all actual at 100.
        mode("slider")
        slider = driver.find_element(By.ID, "slider")

        def set_slider(v):
            driver.execute_script("arguments[0].value = arguments[1];"
                                  "arguments[0].dispatchEvent(new Event('input'));", slider, v)

        set_slider(100)
        at_left = canvas_pixels()
        set_slider(0)
        at_right = canvas_pixels()
        check(at_left != at_right, "the slider changes what is shown")
        mode("reference")
        reference_view = canvas_pixels()
        mode("actual")
        actual_view = canvas_pixels()
        check(actual_view != reference_view, "actual and reference views differ for a failing case")
        # Blink: the canvas alternates between the reference and the actual image.
        mode("blink")
        seen = set()
        pixels = set()
        for _ in range(12):
            seen.add(driver.find_element(By.ID, "view").get_attribute("data-showing"))
            pixels.add(canvas_pixels())
            time.sleep(0.15)
        check(seen == {"reference", "actual"} and len(pixels) == 2, f"blink alternates: {seen}, {len(pixels)} frames")
        mode("side")
        check(driver.find_element(By.ID, "view-b").is_displayed(), "side by side shows two canvases")

        # ---- Zoom readout at three known pixels --------------------------------------
        actual_png = Image.open(os.path.join(red, "images", "sphere.actual.png")).convert("RGBA")
        reference_png = Image.open(os.path.join(red, "images", "sphere.reference.png")).convert("RGBA")
        mode("actual")
        for _ in range(3):
            driver.find_element(By.ID, "zoom-in").click()
        canvas = driver.find_element(By.ID, "view")
        check(canvas.get_attribute("data-zoom") == "8", "zoomed to 8x")
        sphere = [c for c in results["cases"] if c["name"] == "sphere"][0]
        worst = (sphere["metrics"]["max_x"], sphere["metrics"]["max_y"])
        readout = driver.find_element(By.ID, "readout")
        # The background's corner, the worst pixel, and the first pixel in
        # reading order where the two images differ that is not the worst.
        differing = next((x, y) for y in range(actual_png.height) for x in range(actual_png.width)
                         if actual_png.getpixel((x, y)) != reference_png.getpixel((x, y)) and (x, y) != worst)
        for x, y in ((0, 0), differing, worst):
            x0 = int(canvas.get_attribute("data-x0"))
            y0 = int(canvas.get_attribute("data-y0"))
            z = int(canvas.get_attribute("data-zoom"))
            w = int(canvas.get_attribute("width"))
            h = int(canvas.get_attribute("height"))
            ActionChains(driver).move_to_element_with_offset(
                canvas, int((x - x0 + 0.5) * z - w / 2), int((y - y0 + 0.5) * z - h / 2)).perform()
            got = (readout.get_attribute("data-x"), readout.get_attribute("data-y"),
                   readout.get_attribute("data-actual"), readout.get_attribute("data-reference"),
                   readout.get_attribute("data-difference"))
            a = actual_png.getpixel((x, y))
            r = reference_png.getpixel((x, y))
            want = (str(x), str(y), ",".join(map(str, a)), ",".join(map(str, r)),
                    ",".join(str(p - q) for p, q in zip(a, r)))
            check(got == want, f"readout at ({x}, {y}): {got} == {want}")
        driver.find_element(By.ID, "worst").click()
        check((readout.get_attribute("data-x"), readout.get_attribute("data-y")) == tuple(map(str, worst)),
              "jump to the worst pixel reads it out")
        check(canvas.get_attribute("data-zoom") == "16", "jump to the worst pixel zooms in")

        # j / k
        body = driver.find_element(By.TAG_NAME, "body")
        body.send_keys("j")
        check(viewer.get_attribute("data-case") == "cube", f"j: next case ({viewer.get_attribute('data-case')})")
        body.send_keys("k")
        check(viewer.get_attribute("data-case") == "sphere", "k: previous case")

        # ---- Accept, Undo, Accept all shown --------------------------------------------
        keyed = os.path.join(suite, f"sphere@{key}.png")
        accept = driver.find_element(By.ID, "accept")
        wait.until(lambda d: accept.is_displayed() and accept.is_enabled())
        accept.click()
        wait.until(lambda d: os.path.exists(keyed) and not accept.is_enabled())
        with open(keyed, "rb") as f, open(os.path.join(red, "images", "sphere.actual.png"), "rb") as g:
            check(f.read() == g.read(), "Accept wrote the run's image as the keyed baseline")
        r = gooch("check", suite, "--case", "sphere", "--out", os.path.join(work, "after-accept"))
        check(r.returncode == 0, f"the next check passes: exit {r.returncode}")
        driver.find_element(By.ID, "undo").click()
        wait.until(lambda d: not os.path.exists(keyed))
        check(snapshot(suite) == before, "Undo put the suite back as it was")
        # Undo's answer re-renders the chips after the file is gone: click
        # the element as it is once the page has settled.
        def click_settled(find):
            def attempt(_):
                try:
                    find().click()
                    return True
                except StaleElementReferenceException:
                    return False
            wait.until(attempt)
        click_settled(lambda: chip("missing-reference"))
        click_settled(lambda: driver.find_element(By.ID, "accept-all"))
        torus = os.path.join(suite, f"torus@{key}.png")
        wait.until(lambda d: os.path.exists(torus))
        check(not os.path.exists(keyed), "Accept all shown accepted only the shown case")
        r = gooch("check", suite, "--case", "torus", "--out", os.path.join(work, "after-all"))
        check(r.returncode == 0, f"the torus passes on its accepted baseline: exit {r.returncode}")
    finally:
        if driver is not None:
            driver.quit()
        if server is not None:
            server.terminate()
            try:
                out, _ = server.communicate(timeout=10)
                print("gooch review: " + out.replace("\n", "\ngooch review: "))
                check(server.returncode == 0, f"gooch review stops on SIGTERM with exit 0 ({server.returncode})")
            except subprocess.TimeoutExpired:
                server.kill()
                failures.append("gooch review did not stop on SIGTERM")
        shutil.rmtree(work, ignore_errors=True)
    if failures:
        print(f"review_test: {len(failures)} check(s) failed", file=sys.stderr)
        sys.exit(1)
    print("review_test: all checks passed")


if __name__ == "__main__":
    main()
