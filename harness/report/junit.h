#pragma once
// JUnit XML (pugixml) for CI systems: <testsuites> holding one <testsuite>
// with one <testcase> per case (classname = suite, name = case name, time in
// seconds = render + compare). fail and missing-reference carry <failure>,
// error carries <error>, unchanged carries <skipped>; pass and warn have no
// child but a warn's reason goes to <system-out>. The counts (tests,
// failures, errors, skipped) are attributes of both elements. Each
// <testcase> carries `file` and `line`: the suite file and the line of its
// [[case]] header.
//
// GitLab shows images of a JUnit test case in the merge request when its
// <system-out> holds `[[ATTACHMENT|path]]`, the path relative to the
// project's folder (docs.gitlab.com/ci/testing/unit_test_reports):
// JunitOptions::gitlab_attachments adds one for the actual image and one for
// the difference of every case that has them.

#include <string>

#include "harness/report/results.h"

namespace gooch::report {

struct JunitOptions {
  bool gitlab_attachments = false;
  // The report's folder as the attachment paths start (relative to the CI
  // project's folder); the cases' image paths are relative to the report.
  std::string report_dir;
};

std::string junit_xml(const RunResults& results, const JunitOptions& options = {});
// ExitCode::output on failure.
void write_junit(const std::string& path, const RunResults& results, const JunitOptions& options = {});

}  // namespace gooch::report
