#!/usr/bin/env python3
"""The CI examples in docs/ci, run here as the CI systems would run them.

  ci_examples_test.py parse --source DIR
      both YAML files parse and hold the jobs and steps the run below uses.
  ci_examples_test.py github|gitlab --source DIR --gooch BIN --work DIR
      runs the example's gooch commands, taken from the YAML itself, as N
      processes side by side with the variables the CI system sets (GitHub:
      GOOCH_SHARD from the matrix, GITHUB_ACTIONS, GITHUB_STEP_SUMMARY, ...;
      GitLab: CI_NODE_INDEX 1..N, CI_NODE_TOTAL, GITLAB_CI, CI_PROJECT_DIR),
      hands the shards' folders on as the artifacts steps would, merges, and
      checks the annotations, the summary or the JUnit attachments, and that
      the merged results equal an unsharded run's less times. Twice: first
      with no recorded times (cut by count), then with the times the merge
      wrote (cut by duration).

The suite is a copy of references/samples1 in which one case fails (its
lighting changed) and one has no reference, so that there is something to
annotate. Exit 0 when everything holds, 1 with the reasons otherwise.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

SUITE = "references/ci-sample"  # in the work folder, what the examples' SUITE names
FAILING, MISSING = "sphere-phong", "teapot-tone"
problems = []


def check(ok, what):
    if not ok:
        problems.append(what)
        print("FAIL: " + what, flush=True)
    return ok


def load(source, name):
    with open(os.path.join(source, "docs", "ci", name)) as f:
        return yaml.safe_load(f)


def github_jobs(doc):
    # YAML 1.1 reads the key `on` as true.
    assert doc.get("on", doc.get(True)) is not None, "github-actions.yml: no `on`"
    return doc["jobs"]


def step(job, step_id):
    for s in job["steps"]:
        if s.get("id") == step_id:
            return s
    raise AssertionError("no step with id " + step_id)


def uses(job, action):
    return [s for s in job["steps"] if s.get("uses", "").startswith(action)]


def parse(source):
    gh = github_jobs(load(source, "github-actions.yml"))
    shards = gh["check"]["strategy"]["matrix"]["shard"]
    check(shards == list(range(1, len(shards) + 1)), "github: matrix.shard is 1..N")
    check("--shard auto" in step(gh["check"], "shard")["run"], "github: the shard step uses --shard auto")
    check("report merge" in step(gh["merge"], "merge")["run"], "github: the merge step merges")
    check(len(uses(gh["check"], "actions/upload-artifact")) == 1, "github: the shard job uploads its folder")
    check(len(uses(gh["merge"], "actions/download-artifact")) == 1, "github: the merge job downloads them")
    gl = load(source, "gitlab-ci.yml")
    check(isinstance(gl["check"]["parallel"], int) and gl["check"]["parallel"] > 1, "gitlab: check has parallel: N")
    check(any("--shard auto" in line for line in gl["check"]["script"]), "gitlab: check uses --shard auto")
    check(gl["merge"]["artifacts"]["reports"]["junit"] == "out/merged/junit.xml", "gitlab: merge reports its JUnit")


def expand(text, context):
    """GitHub's ${{ expr }} for the few expressions the example uses."""
    def one(m):
        expr = m.group(1).strip()
        if expr not in context:
            raise AssertionError("the example uses ${{ %s }}, which this test does not know" % expr)
        return str(context[expr])
    return re.sub(r"\$\{\{(.*?)\}\}", one, text)


def prepare(source, gooch, work):
    if os.path.exists(work):
        shutil.rmtree(work)
    suite = os.path.join(work, SUITE)
    shutil.copytree(os.path.join(source, "references", "samples1"), suite)
    path = os.path.join(suite, "suite.toml")
    with open(path) as f:
        text = f.read()
    text = text.replace('name = "samples1"', 'name = "ci-sample"')
    # One case renders differently from its reference (a darker Phong), one has none.
    text = text.replace('lighting = { model = "phong", kd = [1.0, 1.0, 1.0], ka = 0.0 }',
                        'lighting = { model = "phong", kd = [0.5, 0.5, 0.5], ka = 0.0 }')
    with open(path, "w") as f:
        f.write(text)
    for ext in (".png", ".provenance.json"):
        os.remove(os.path.join(suite, MISSING + ext))
    lines = {}
    rows = text.split("\n")
    for i, row in enumerate(rows):
        if row.strip() == "[[case]]":
            name = re.search(r'name = "([^"]+)"', rows[i + 1]).group(1)
            lines[name] = i + 1
    return lines


def run(cmd, env, cwd):
    return subprocess.run(["bash", "-c", cmd], env=env, cwd=cwd, capture_output=True, text=True)


def side_by_side(commands, cwd):
    """The N jobs at once, as the CI runs them."""
    procs = [subprocess.Popen(["bash", "-c", c], env=e, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True) for c, e in commands]
    return [(p.wait(), *p.communicate()) for p in procs]


def less_times(results):
    results = dict(results)
    results.pop("started_at", None)
    results.pop("profile", None)
    cases = []
    for c in results["cases"]:
        c = dict(c)
        for k in ("render_ms", "compare_ms", "prepare_ms", "profile"):
            c.pop(k, None)
        cases.append(c)
    results["cases"] = cases
    return results


def read_json(path):
    with open(path) as f:
        return json.load(f)


def base_env(gooch, work):
    env = dict(os.environ)
    for k in list(env):
        if k.startswith(("GITHUB_", "GITLAB_", "CI_", "CIRCLE_", "BUILDKITE_", "GOOCH_")) or k == "CI":
            del env[k]
    env["PATH"] = os.path.dirname(os.path.abspath(gooch)) + os.pathsep + env["PATH"]
    env["SUITE"] = SUITE
    env.setdefault("MESA_SHADER_CACHE_DIR", os.path.join(work, "mesa-shader-cache"))
    return env


def unsharded(gooch, work, env):
    r = run("gooch check %s --ci none --out out/whole" % SUITE, env, work)
    check(r.returncode == 3, "unsharded run: exit 3 (a missing reference), got %d: %s" % (r.returncode, r.stderr))
    return less_times(read_json(os.path.join(work, "out", "whole", "results.json")))


def check_merged_equals(work, merged_dir, whole, label):
    merged = less_times(read_json(os.path.join(work, merged_dir, "results.json")))
    if not check(merged == whole, label + ": the merged results equal the unsharded run's less times"):
        for a, b in zip(merged["cases"], whole["cases"]):
            if a != b:
                print("  first difference:\n  merged %s\n  whole  %s" % (json.dumps(a)[:600], json.dumps(b)[:600]))
                break
        for k in merged:
            if k != "cases" and merged.get(k) != whole.get(k):
                print("  %s: merged %r, whole %r" % (k, merged.get(k), whole.get(k)))


def github(source, gooch, work):
    lines = prepare(source, gooch, work)
    doc = load(source, "github-actions.yml")
    jobs = github_jobs(doc)
    check_job, merge_job = jobs["check"], jobs["merge"]
    shards = check_job["strategy"]["matrix"]["shard"]
    n = len(shards)
    env0 = base_env(gooch, work)
    env0.update({"GITHUB_ACTIONS": "true", "CI": "true", "GITHUB_WORKSPACE": work,
                 "GITHUB_SERVER_URL": "https://github.com", "GITHUB_REPOSITORY": "o/r", "GITHUB_RUN_ID": "7",
                 "GITHUB_SHA": "abc123"})
    whole = unsharded(gooch, work, env0)
    upload = uses(check_job, "actions/upload-artifact")[0]["with"]
    download = uses(merge_job, "actions/download-artifact")[0]["with"]
    for round_ in ("by count", "by duration"):
        shutil.rmtree(os.path.join(work, "out", "merged"), ignore_errors=True)
        commands = []
        for shard in shards:
            ctx = {"matrix.shard": shard, "strategy.job-total": n, "github.run_id": "7"}
            env = dict(env0)
            for k, v in check_job.get("env", {}).items():
                env[k] = expand(str(v), ctx)
            commands.append((expand(step(check_job, "shard")["run"], ctx), env))
        outcomes = side_by_side(commands, work)
        for i, (rc, out, err) in enumerate(outcomes):
            check(rc in (0, 2, 3), "github %s: shard %d exits 0, 2 or 3, got %d: %s" % (round_, i + 1, rc, err))
            check(("shard %d/%d (--shard auto: GOOCH_SHARD=%d/%d)" % (i + 1, n, i + 1, n)) in out,
                  "github %s: shard %d says where its shard came from: %s" % (round_, i + 1, out[:300]))
            said = "shards cut by time" if round_ == "by duration" else "shards cut by count"
            check(said in out, "github %s: shard %d says '%s': %s" % (round_, i + 1, said, out[:400]))
            check("::error" not in out, "github %s: the shards do not annotate (--ci none)" % round_)
        # upload-artifact of `path` as `name`; download-artifact of them all into path/<name>.
        for shard in shards:
            ctx = {"matrix.shard": shard}
            src = os.path.join(work, expand(upload["path"], ctx))
            dst = os.path.join(work, download["path"], expand(upload["name"], ctx))
            shutil.rmtree(dst, ignore_errors=True)
            shutil.copytree(src, dst)
            shutil.rmtree(src)
        summary = os.path.join(work, "step_summary.md")
        with open(summary, "w") as f:
            f.write("earlier step output\n")
        env = dict(env0)
        env["GITHUB_STEP_SUMMARY"] = summary
        r = run(expand(step(merge_job, "merge")["run"], {}), env, work)
        check(r.returncode == 3, "github %s: merge exits 3 (a missing reference), got %d: %s" % (round_, r.returncode, r.stderr))
        annotations = [l for l in r.stdout.splitlines() if l.startswith("::")]
        check(len(annotations) == 2, "github %s: two annotations, got %s" % (round_, annotations))
        for case, status in ((FAILING, "fail"), (MISSING, "missing-reference")):
            want = "::error file=%s/suite.toml,line=%d,title=ci-sample/%s (%s)::%s" % (SUITE, lines[case], case, status, status)
            check(any(a.startswith(want) for a in annotations), "github %s: annotation %s in %s" % (round_, want, annotations))
        with open(summary) as f:
            md = f.read()
        check(md.startswith("earlier step output\n## gooch report merge: ci-sample: missing-reference\n"),
              "github %s: the summary is appended: %s" % (round_, md[:200]))
        check("| fail | 1 |" in md and "| missing-reference | 1 |" in md and "| pass | 4 |" in md,
              "github %s: the summary counts by status" % round_)
        link = "[%s/suite.toml:%d](https://github.com/o/r/blob/abc123/%s/suite.toml#L%d)" % (
            SUITE, lines[FAILING], SUITE, lines[FAILING])
        check(link in md, "github %s: the summary links the failing case's line: %s" % (round_, link))
        check("Report: out/merged/index.html, in the artifacts of [this run](https://github.com/o/r/actions/runs/7)" in md,
              "github %s: the summary says where the report is" % round_)
        check(len(md.encode()) <= 1 << 20 and "data:" not in md, "github %s: within 1 MiB, no data: URI" % round_)
        check_merged_equals(work, "out/merged", whole, "github " + round_)
        merged = read_json(os.path.join(work, "out", "merged", "results.json"))
        failing = [c for c in merged["cases"] if c["name"] == FAILING][0]
        for role in ("actual", "diff"):
            check(os.path.isfile(os.path.join(work, "out", "merged", failing["images"][role])),
                  "github %s: the merged report holds the %s image" % (round_, role))
        durations = os.path.join(work, "gooch-durations.json")
        check(os.path.isfile(durations), "github %s: the merge wrote the durations for the next run" % round_)
        shutil.rmtree(os.path.join(work, download["path"], "gooch-shard-1"), ignore_errors=True)
    # A shard missing is refused, naming it.
    r = run(expand(step(merge_job, "merge")["run"], {}), env, work)
    check(r.returncode == 6 and "shard 1/%d is missing" % n in r.stderr,
          "github: a missing shard is refused, exit 6 naming it: %d %s" % (r.returncode, r.stderr))


def gitlab(source, gooch, work):
    lines = prepare(source, gooch, work)
    doc = load(source, "gitlab-ci.yml")
    n = doc["check"]["parallel"]
    env0 = base_env(gooch, work)
    for k, v in doc.get("variables", {}).items():
        if k != "SUITE":  # the test's own suite stands in for the example's
            env0[k] = str(v)
    env0.update({"GITLAB_CI": "true", "CI": "true", "CI_PROJECT_DIR": work})
    whole = unsharded(gooch, work, env0)
    for round_ in ("by count", "by duration"):
        shutil.rmtree(os.path.join(work, "out", "merged"), ignore_errors=True)
        commands = []
        for index in range(1, n + 1):
            env = dict(env0)
            env.update({"CI_NODE_INDEX": str(index), "CI_NODE_TOTAL": str(n)})
            commands.append((" && ".join(doc["check"]["script"]), env))
        for i, (rc, out, err) in enumerate(side_by_side(commands, work)):
            check(rc in (0, 2, 3), "gitlab %s: job %d exits 0, 2 or 3, got %d: %s" % (round_, i + 1, rc, err))
            check("CI_NODE_INDEX=%d, CI_NODE_TOTAL=%d (GitLab)" % (i + 1, n) in out,
                  "gitlab %s: job %d read its shard from CI_NODE_INDEX: %s" % (round_, i + 1, out[:300]))
        r = run(" && ".join(doc["merge"]["script"]), env0, work)
        check(r.returncode == 3, "gitlab %s: merge exits 3, got %d: %s" % (round_, r.returncode, r.stderr))
        check("::error" not in r.stdout, "gitlab %s: no GitHub annotations" % round_)
        junit = os.path.join(work, doc["merge"]["artifacts"]["reports"]["junit"])
        tree = ET.parse(junit)
        cases = {tc.get("name"): tc for tc in tree.iter("testcase")}
        tc = cases[FAILING]
        check(tc.find("failure") is not None, "gitlab %s: the failing case has <failure>" % round_)
        check(tc.get("file") == SUITE + "/suite.toml" and tc.get("line") == str(lines[FAILING]),
              "gitlab %s: the case names its suite line: %s:%s" % (round_, tc.get("file"), tc.get("line")))
        out = tc.find("system-out").text or ""
        attached = re.findall(r"\[\[ATTACHMENT\|([^\]]+)\]\]", out)
        check(attached == ["out/merged/images/%s.actual.png" % FAILING, "out/merged/images/%s.diff.png" % FAILING],
              "gitlab %s: the actual and diff images are attached: %s" % (round_, attached))
        for a in attached:
            check(os.path.isfile(os.path.join(work, a)), "gitlab %s: %s exists in the merge job's artifacts" % (round_, a))
        check(all(p.startswith("out/merged/") for p in attached) and "out/merged/" in doc["merge"]["artifacts"]["paths"],
              "gitlab %s: the attachments lie in the artifacts' paths" % round_)
        check_merged_equals(work, "out/merged", whole, "gitlab " + round_)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("mode", choices=["parse", "github", "gitlab"])
    p.add_argument("--source", required=True)
    p.add_argument("--gooch")
    p.add_argument("--work")
    a = p.parse_args()
    parse(a.source)
    if a.mode == "github":
        github(a.source, a.gooch, os.path.abspath(a.work))
    elif a.mode == "gitlab":
        gitlab(a.source, a.gooch, os.path.abspath(a.work))
    if problems:
        print("%d problem(s)" % len(problems))
        return 1
    if a.work and os.path.isdir(a.work):
        shutil.rmtree(a.work)
    print("ok: %s" % a.mode)
    return 0


if __name__ == "__main__":
    sys.exit(main())
