// Tests of harness/report/junit: the XML parses and its counts match the run.
#include "harness/report/junit.h"

#include <gtest/gtest.h>

#include <pugixml.hpp>

#include "tests/harness/report/sample_results.h"

namespace gooch::report {
namespace {

TEST(Junit, ParsesAndCountsMatch) {
  const RunResults run = testing::sample_run();
  const std::string xml = junit_xml(run);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_string(xml.c_str());
  ASSERT_TRUE(parsed) << parsed.description();
  const pugi::xml_node suite = doc.child("testsuites").child("testsuite");
  ASSERT_TRUE(suite);
  // From sample_run: fail + missing-reference are failures, error is an
  // error, unchanged is skipped.
  EXPECT_EQ(suite.attribute("tests").as_int(), int(run.cases.size()));
  EXPECT_EQ(suite.attribute("failures").as_int(), 2);
  EXPECT_EQ(suite.attribute("errors").as_int(), 1);
  EXPECT_EQ(suite.attribute("skipped").as_int(), 1);
  EXPECT_EQ(doc.child("testsuites").attribute("failures").as_int(), 2);

  int cases = 0, failures = 0, errors = 0, skipped = 0;
  for (pugi::xml_node tc : suite.children("testcase")) {
    ++cases;
    failures += bool(tc.child("failure"));
    errors += bool(tc.child("error"));
    skipped += bool(tc.child("skipped"));
  }
  EXPECT_EQ(cases, int(run.cases.size()));
  EXPECT_EQ(failures, 2);
  EXPECT_EQ(errors, 1);
  EXPECT_EQ(skipped, 1);

  // Names survive escaping; time is render + compare in seconds.
  const pugi::xml_node torus = suite.find_child_by_attribute("testcase", "name", run.cases[2].name.c_str());
  ASSERT_TRUE(torus);
  EXPECT_EQ(std::string(torus.child("failure").attribute("message").value()), run.cases[2].message);
  EXPECT_DOUBLE_EQ(torus.attribute("time").as_double(), (12.25 + 0.5) / 1000.0);
  EXPECT_EQ(std::string(torus.attribute("classname").value()), "paper");

  // A passing case's warnings are its system-err, one line each; cases
  // without warnings have none.
  const pugi::xml_node sphere = suite.find_child_by_attribute("testcase", "name", "sphere-gooch");
  ASSERT_TRUE(sphere);
  EXPECT_EQ(std::string(sphere.child("system-err").text().get()),
            "warning: faces are wound <inward> & \"odd\"\nwarning: 2 edges have more than two faces\n");
  EXPECT_FALSE(torus.child("system-err"));
}

}  // namespace
}  // namespace gooch::report

namespace gooch::report {
namespace {

TEST(Junit, SkipIsSkippedAndFlakyIsAFlakyFailureThatPasses) {
  RunResults run;
  CaseResult skipped, flaky;
  skipped.name = "a";
  skipped.status = Status::skip;
  skipped.message = "skipped on softpipe-mesa22.3.6: samples 4 exceeds GL_MAX_SAMPLES 1";
  flaky.name = "b";
  flaky.status = Status::flaky;
  flaky.message = "flaky: attempts fail, pass";
  flaky.adjustments = {"samples 4 -> 1"};
  run.cases = {skipped, flaky};
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(junit_xml(run).c_str()));
  const pugi::xml_node suite = doc.child("testsuites").child("testsuite");
  EXPECT_EQ(suite.attribute("skipped").as_int(), 1);
  EXPECT_EQ(suite.attribute("failures").as_int(), 0);
  EXPECT_EQ(suite.attribute("errors").as_int(), 0);
  const pugi::xml_node a = suite.find_child_by_attribute("testcase", "name", "a");
  EXPECT_STREQ(a.child("skipped").attribute("message").value(), skipped.message.c_str());
  const pugi::xml_node b = suite.find_child_by_attribute("testcase", "name", "b");
  EXPECT_STREQ(b.child("flakyFailure").attribute("message").value(), flaky.message.c_str());
  EXPECT_FALSE(b.child("failure"));
  EXPECT_STREQ(b.child("properties").find_child_by_attribute("property", "name", "changed").attribute("value").value(),
               "samples 4 -> 1");
}

// Each test case names where it is defined; GitLab's attachments name the
// actual and diff images from the project's folder, and only when asked.
TEST(Junit, CasesCarryTheirSuiteLineAndGitlabAttachments) {
  RunResults run = testing::sample_run();
  run.cases[2].images["diff"] = "images/torus-diff.png";
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(junit_xml(run).c_str()));
  const pugi::xml_node failing =
      doc.child("testsuites").child("testsuite").find_child_by_attribute("testcase", "name", run.cases[2].name.c_str());
  ASSERT_TRUE(failing);
  EXPECT_STREQ(failing.attribute("file").value(), "references/paper/suite.toml");
  EXPECT_EQ(failing.attribute("line").as_int(), 42);
  EXPECT_EQ(std::string(junit_xml(run)).find("[[ATTACHMENT|"), std::string::npos);

  JunitOptions gitlab;
  gitlab.gitlab_attachments = true;
  gitlab.report_dir = "out/check/paper";
  pugi::xml_document with;
  ASSERT_TRUE(with.load_string(junit_xml(run, gitlab).c_str()));
  const pugi::xml_node tc =
      with.child("testsuites").child("testsuite").find_child_by_attribute("testcase", "name", run.cases[2].name.c_str());
  EXPECT_EQ(std::string(tc.child("system-out").text().get()),
            "[[ATTACHMENT|out/check/paper/images/torus-actual.png]]\n[[ATTACHMENT|out/check/paper/images/torus-diff.png]]\n");
  // A case without images gets none.
  const pugi::xml_node broken =
      with.child("testsuites").child("testsuite").find_child_by_attribute("testcase", "name", "broken");
  EXPECT_FALSE(broken.child("system-out"));
}

// A merge of shards of different renderer keys: one <testsuite> a key, each
// naming its key, the counts per key and in all.
TEST(Junit, MixedRenderersAreOneTestsuiteAKey) {
  RunResults run = testing::sample_run();
  run.renderer_key = "llvmpipe-256+softpipe";
  for (std::size_t i = 0; i < run.cases.size(); ++i) run.cases[i].renderer_key = i < 3 ? "llvmpipe-256" : "softpipe";
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(junit_xml(run).c_str()));
  std::vector<pugi::xml_node> suites;
  for (pugi::xml_node s : doc.child("testsuites").children("testsuite")) suites.push_back(s);
  ASSERT_EQ(suites.size(), 2u);
  EXPECT_STREQ(suites[0].attribute("name").value(), "paper [llvmpipe-256]");
  EXPECT_EQ(suites[0].attribute("tests").as_int(), 3);
  EXPECT_EQ(suites[1].attribute("tests").as_int(), int(run.cases.size()) - 3);
  EXPECT_STREQ(suites[1].child("properties").find_child_by_attribute("property", "name", "renderer_key").attribute("value").value(),
               "softpipe");
  EXPECT_EQ(doc.child("testsuites").attribute("tests").as_int(), int(run.cases.size()));
}

}  // namespace
}  // namespace gooch::report
