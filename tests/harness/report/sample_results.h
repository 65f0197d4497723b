#pragma once
// A small RunResults with every status, metrics (with non-finite values)
// and awkward names, shared by the report tests.

#include <cmath>
#include <limits>

#include "harness/report/results.h"

namespace gooch::report::testing {

inline CaseResult sample_case(const std::string& name, Status status) {
  CaseResult c;
  c.suite = "paper";
  c.name = name;
  c.status = status;
  c.render_ms = 12.25;
  c.compare_ms = 0.5;
  c.parameters = {{"model", "gooch"}, {"b", "0.4"}};
  return c;
}

inline RunResults sample_run() {
  RunResults r;
  r.suite = "paper";
  r.tool_version = "0.1.0";
  r.renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
  r.renderer_key = "llvmpipe-256-avx2-mesa22.3.6";
  r.started_at = "2026-01-02T03:04:05Z";
  r.shard = "1/1";
  r.suite_hash = "0123456789abcdef";

  CaseResult pass = sample_case("sphere-gooch", Status::pass);
  CompareResults m;
  m.width = 64;
  m.height = 48;
  m.mean_abs = 0.0012;
  m.rms = 0.1 / 3.0;  // not short in decimal: checks exact round trips
  m.psnr = 10 * std::log10(1 / (m.rms * m.rms));
  m.max_error = 0.031;
  m.max_x = 10;
  m.max_y = 20;
  m.max_channel = 1;
  m.count_over = 3;
  m.count_fail = 0;
  m.flip_mean = 0.015;
  m.flip_p95 = 0.2;
  m.flip_max = 0.5;
  m.flip_percentile = std::pair{99.0, 0.4};
  pass.metrics = m;
  pass.tolerance.shift_radius = 1;
  pass.tolerance.flip_percentile = std::pair{99.0, 0.5};
  pass.images = {{"reference", "images/sphere-gooch.reference.png"}, {"actual", "images/sphere-gooch.actual.png"},
                 {"diff", "images/sphere-gooch.diff.png"}};
  // Warnings ride on any status, with markup to escape.
  pass.warnings = {"faces are wound <inward> & \"odd\"", "2 edges have more than two faces"};

  CaseResult identical = sample_case("cube-lambert", Status::pass);
  CompareResults same;
  same.width = same.height = 8;
  same.psnr = std::numeric_limits<double>::infinity();
  identical.metrics = same;

  CaseResult fail = sample_case("torus <metal> & \"quotes\" 'too'", Status::fail);
  fail.message = "12 pixels differ (fraction 0.12 > max_fraction 0.1) <b>not bold</b>";
  fail.tolerance.flip_mean = 0.05;
  fail.metrics = m;
  fail.baseline = "torus~20~3Cmetal~3E@llvmpipe-128.png";  // judged by a keyed baseline and tolerance
  fail.baseline_key = "llvmpipe-128";
  fail.tolerance_key = "llvmpipe";
  fail.suite_file = "references/paper/suite.toml";  // where it is defined
  fail.line = 42;
  fail.images = {{"reference", "images/torus ref.png"}, {"actual", "images/torus-actual.png"},
                 {"flip", "images/torus-flip.png"}};

  r.cases = {pass, identical, fail, sample_case("missing-one", Status::missing_reference),
             sample_case("broken", Status::error), sample_case("skipped", Status::unchanged),
             sample_case("warned", Status::warn)};
  r.cases[4].message = "cannot load mesh 'x.obj'";
  r.cases[6].message = "3 pixels differ";
  return r;
}

}  // namespace gooch::report::testing
