#include "harness/report/junit.h"

#include <filesystem>
#include <map>
#include <vector>
#include <pugixml.hpp>
#include <sstream>

#include "harness/core/files.h"

namespace gooch::report {
namespace {

std::string metrics_text(const CaseResult& c) {
  if (!c.metrics) return "";
  const CompareResults& m = *c.metrics;
  std::ostringstream s;
  s << "mean_abs " << m.mean_abs << " rms " << m.rms << " max " << m.max_error << " at (" << m.max_x << ","
    << m.max_y << ") channel " << m.max_channel << "; " << m.count_fail << " pixels differ (fraction "
    << m.fraction_failing << ")";
  if (m.flip_mean) s << "; FLIP mean " << *m.flip_mean;
  return s.str();
}

void fill_suite(pugi::xml_node suite, const RunResults& results, const std::string& renderer_key,
                const std::vector<const CaseResult*>& cases, const JunitOptions& options);

void fill(pugi::xml_document& doc, const RunResults& results, const JunitOptions& options) {
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  const std::string name = results.suite.empty() ? "gooch" : results.suite;
  auto counts = [&](pugi::xml_node n, const std::string& title, const std::vector<const CaseResult*>& cases) {
    int failures = 0, errors = 0, skipped = 0;
    double seconds = 0;
    for (const CaseResult* c : cases) {
      failures += c->status == Status::fail || c->status == Status::missing_reference;
      errors += c->status == Status::error;
      skipped += c->status == Status::unchanged || c->status == Status::skip;
      seconds += (c->render_ms + c->compare_ms) / 1000.0;
    }
    n.append_attribute("name") = title.c_str();
    n.append_attribute("tests") = int(cases.size());
    n.append_attribute("failures") = failures;
    n.append_attribute("errors") = errors;
    n.append_attribute("skipped") = skipped;
    n.append_attribute("time") = seconds;
  };
  // One <testsuite> for the run; in a merge of shards of different renderer
  // keys, one a key, in the order the keys first appear.
  std::vector<std::string> keys;
  std::map<std::string, std::vector<const CaseResult*>> by_key;
  std::vector<const CaseResult*> all;
  for (const CaseResult& c : results.cases) {
    if (!by_key.count(c.renderer_key)) keys.push_back(c.renderer_key);
    by_key[c.renderer_key].push_back(&c);
    all.push_back(&c);
  }
  if (keys.empty()) keys.push_back("");
  pugi::xml_node suites = doc.append_child("testsuites");
  counts(suites, name, all);
  for (const std::string& key : keys) {
    pugi::xml_node suite = suites.append_child("testsuite");
    counts(suite, key.empty() ? name : name + " [" + key + "]", by_key[key]);
    fill_suite(suite, results, key.empty() ? results.renderer_key : key, by_key[key], options);
  }
}

void fill_suite(pugi::xml_node suite, const RunResults& results, const std::string& renderer_key,
                const std::vector<const CaseResult*>& cases, const JunitOptions& options) {
  if (!results.started_at.empty()) suite.append_attribute("timestamp") = results.started_at.c_str();
  pugi::xml_node properties = suite.append_child("properties");
  for (const auto& [key, value] : {std::pair<const char*, const std::string&>{"tool_version", results.tool_version},
                                   {"renderer", results.renderer},
                                   {"renderer_key", renderer_key},
                                   {"shard", results.shard}}) {
    pugi::xml_node p = properties.append_child("property");
    p.append_attribute("name") = key;
    p.append_attribute("value") = value.c_str();
  }
  for (const CaseResult* case_result : cases) {
    const CaseResult& c = *case_result;
    pugi::xml_node tc = suite.append_child("testcase");
    tc.append_attribute("classname") = c.suite.c_str();
    tc.append_attribute("name") = c.name.c_str();
    tc.append_attribute("time") = (c.render_ms + c.compare_ms) / 1000.0;
    if (!c.suite_file.empty()) {
      tc.append_attribute("file") = c.suite_file.c_str();
      if (c.line > 0) tc.append_attribute("line") = c.line;
    }
    const std::string details = metrics_text(c);
    if (!c.baseline.empty() || !c.adjustments.empty()) {
      // Which baseline the case was judged against (keyed or the default),
      // and what was changed to run it here.
      pugi::xml_node props = tc.append_child("properties");
      const auto property = [&](const char* key, const std::string& value) {
        pugi::xml_node p = props.append_child("property");
        p.append_attribute("name") = key;
        p.append_attribute("value") = value.c_str();
      };
      if (!c.baseline.empty()) property("baseline", baseline_text(c));
      for (const std::string& a : c.adjustments) property("changed", a);
    }
    auto child = [&](const char* element) {
      pugi::xml_node n = tc.append_child(element);
      n.append_attribute("message") = c.message.empty() ? to_string(c.status) : c.message.c_str();
      n.append_attribute("type") = to_string(c.status);
      if (!details.empty()) n.text() = details.c_str();
    };
    std::string out_text;
    switch (c.status) {
      case Status::fail:
      case Status::missing_reference: child("failure"); break;
      case Status::error: child("error"); break;
      case Status::unchanged: tc.append_child("skipped").append_attribute("message") = "unchanged since it last passed"; break;
      case Status::warn: out_text += "warn: " + c.message + "\n" + details + "\n"; break;
      case Status::skip: tc.append_child("skipped").append_attribute("message") = c.message.c_str(); break;
      case Status::flaky: {
        // Surefire's element for a test that failed and then passed on a rerun
        // (Jenkins and GitLab read it); the test counts as passed.
        pugi::xml_node f = tc.append_child("flakyFailure");
        f.append_attribute("message") = c.message.c_str();
        f.append_attribute("type") = "flaky";
        if (!details.empty()) f.text() = details.c_str();
        break;
      }
      case Status::pass: break;
    }
    if (options.gitlab_attachments) {
      for (const char* role : {"actual", "diff"}) {
        const auto it = c.images.find(role);
        if (it == c.images.end()) continue;
        const std::filesystem::path path = (std::filesystem::path(options.report_dir) / it->second).lexically_normal();
        out_text += "[[ATTACHMENT|" + path.generic_string() + "]]\n";
      }
    }
    if (!out_text.empty()) tc.append_child("system-out").text() = out_text.c_str();
    if (!c.warnings.empty()) {
      std::string text;
      for (const std::string& w : c.warnings) text += "warning: " + w + "\n";
      tc.append_child("system-err").text() = text.c_str();
    }
  }
}

}  // namespace

std::string junit_xml(const RunResults& results, const JunitOptions& options) {
  pugi::xml_document doc;
  fill(doc, results, options);
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

// Through the one atomic writer (harness/core/files.h), not pugixml's
// save_file, which writes the target in place.
void write_junit(const std::string& path, const RunResults& results, const JunitOptions& options) {
  write_text_atomically(path, junit_xml(results, options));
}

}  // namespace gooch::report
