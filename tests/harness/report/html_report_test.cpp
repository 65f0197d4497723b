// Tests of harness/report/html_report: the page is well-formed (parsed as
// XML by pugixml), every image and link it references exists in the report
// folder, names and messages are escaped, and failures come first.
#include "harness/report/html_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <vector>

#include "tests/harness/report/sample_results.h"
#include "tests/support/slurp.h"

namespace gooch::report {
namespace {

namespace fs = std::filesystem;

std::string percent_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

class HtmlReport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gooch-html-test-" + std::to_string(getpid()));
    fs::create_directories(dir / "images");
    // Every image of the sample run except the torus FLIP map, which must
    // then show as missing rather than as a broken link.
    for (const CaseResult& c : run.cases) {
      for (const auto& [role, path] : c.images) {
        if (path != "images/torus-flip.png") std::ofstream(dir / path) << "png";
      }
    }
    std::ofstream(dir / "bench.svg") << "<svg/>";
  }
  void TearDown() override { fs::remove_all(dir); }

  RunResults run = testing::sample_run();
  fs::path dir;
};

TEST_F(HtmlReport, WellFormedWithExistingReferencesAndEscapedNames) {
  HtmlReportOptions options;
  options.bench_plot = "bench.svg";
  write_html_report(dir.string(), run, options);
  const std::string html = gooch::testing::slurp(dir / "index.html");

  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_string(html.c_str());
  ASSERT_TRUE(parsed) << parsed.description() << " at offset " << parsed.offset;
  const pugi::xml_node body = doc.child("html").child("body");
  ASSERT_TRUE(body);

  // Every src, data-a, data-b and href names a file in the report folder.
  int references = 0;
  for (const pugi::xpath_node& n : doc.select_nodes("//@src | //@data-a | //@data-b | //@href")) {
    const std::string path = percent_decode(n.attribute().value());
    EXPECT_TRUE(fs::is_regular_file(dir / path)) << path;
    ++references;
  }
  EXPECT_GE(references, 8);
  EXPECT_TRUE(doc.select_node("//a[@href='bench.svg']"));
  EXPECT_FALSE(doc.select_node("//img[contains(@src, 'torus-flip')]"));
  EXPECT_TRUE(doc.select_node("//div[@class='missing' and text()='no FLIP']"));
  // The file name with a space is percent-encoded.
  EXPECT_TRUE(doc.select_node("//img[@src='images/torus%20ref.png']"));

  // Escaping: the raw markup never holds the name's < & " ', yet the parsed
  // text is the name itself.
  const std::string& name = run.cases[2].name;
  EXPECT_EQ(html.find(name), std::string::npos);
  EXPECT_EQ(html.find("<b>not bold</b>"), std::string::npos);
  EXPECT_NE(html.find("torus &lt;metal&gt; &amp; &quot;quotes&quot; &#39;too&#39;"), std::string::npos);
  bool found = false;
  for (const pugi::xpath_node& h : doc.select_nodes("//section/h2")) {
    found = found || std::string(h.node().last_child().value()) == "paper/" + name;
  }
  EXPECT_TRUE(found);
  EXPECT_TRUE(doc.select_node("//p[@class='message' and contains(text(), '<b>not bold</b>')]"));

  // The swap image alternates reference and actual.
  EXPECT_TRUE(doc.select_node("//img[@data-a='images/sphere-gooch.reference.png' and "
                              "@data-b='images/sphere-gooch.actual.png']"));
}

TEST_F(HtmlReport, FailuresFirstAndSummaryCounts) {
  const std::string html = html_report(run, {}, dir.string());
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(html.c_str()));
  std::vector<std::string> order;
  for (const pugi::xpath_node& h : doc.select_nodes("//section/h2")) order.push_back(h.node().last_child().value());
  const std::vector<std::string> expected = {
      "paper/broken",       "paper/missing-one", "paper/" + run.cases[2].name, "paper/warned",
      "paper/cube-lambert", "paper/sphere-gooch", "paper/skipped"};
  EXPECT_EQ(order, expected);
  const pugi::xpath_node summary = doc.select_node("//p[@class='summary-line']");
  ASSERT_TRUE(summary);
  EXPECT_EQ(std::string(summary.node().text().get()).rfind("2 passed, 1 failed, 1 warned", 0), 0u)
      << summary.node().text().get();
  EXPECT_TRUE(doc.select_node("//p[@class='summary']/span[@class='s-error' and text()='1 error']"));
}

// A merge of shards of different renderers: the cases grouped by key, each
// naming its key; within a key, failures first.
TEST_F(HtmlReport, MixedRenderersAreGroupedByKey) {
  RunResults mixed = run;
  for (CaseResult& c : mixed.cases) c.renderer_key = c.status == Status::error ? "z-softpipe" : "a-llvmpipe";
  const std::string html = html_report(mixed, {}, dir.string());
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(html.c_str()));
  std::vector<std::string> order;
  for (const pugi::xpath_node& h : doc.select_nodes("//section/h2")) order.push_back(h.node().last_child().value());
  ASSERT_EQ(order.size(), mixed.cases.size());
  EXPECT_EQ(order.front(), "paper/missing-one");  // the worst of a-llvmpipe
  EXPECT_EQ(order.back(), "paper/broken");        // z-softpipe's only case, the worst of all
  EXPECT_TRUE(doc.select_node("//section[h2[text()='paper/broken']]/p[text()='renderer key: z-softpipe']"));
}

TEST_F(HtmlReport, WarningsAreListedInTheirCaseAndCountedAtTheTop) {
  const std::string html = html_report(run, {}, dir.string());
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(html.c_str()));
  const pugi::xpath_node_set items = doc.select_nodes("//section[h2[text()='paper/sphere-gooch']]/ul[@class='warnings']/li");
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(std::string(items[0].node().text().get()), "warning: faces are wound <inward> & \"odd\"");
  EXPECT_EQ(html.find("<inward>"), std::string::npos);  // escaped in the markup
  EXPECT_EQ(doc.select_nodes("//ul[@class='warnings']").size(), 1u);  // only the case that has them
  EXPECT_TRUE(doc.select_node("//p[@class='warnings' and text()='1 case carries warnings: see the case sections']"));
}

TEST(HtmlEscape, AllFiveCharacters) {
  EXPECT_EQ(escape_html("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(url_path("images/a b#1.png"), "images/a%20b%231.png");
  EXPECT_FALSE(report_asset("report.css").empty());
  EXPECT_FALSE(report_asset("report.js").empty());
}

// Every page gooch writes takes its style from one place: the figures index
// (report::html_page) and the run report carry the same embedded report.css.
TEST(HtmlPage, EveryPageCarriesTheOneStyleSheet) {
  const std::string page = html_page("figures <&>", "<h1>a</h1>\n<img class=\"sheet\" src=\"x.png\" alt=\"x\"/>\n");
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(page.c_str())) << page;
  const pugi::xml_node html = doc.child("html");
  EXPECT_STREQ(html.child("head").child_value("title"), "figures <&>");
  std::string style;  // the style element's text, CDATA sections included
  for (const pugi::xml_node n : html.child("head").child("style").children()) style += n.value();
  const std::string css(report_asset("report.css"));
  ASSERT_FALSE(css.empty());
  EXPECT_NE(style.find(css), std::string::npos) << style.substr(0, 200);
  EXPECT_NE(css.find("img.sheet"), std::string::npos);  // the figures index's rules live there too
  EXPECT_STREQ(html.child("body").child_value("h1"), "a");

  const std::string report = html_report(testing::sample_run());
  EXPECT_EQ(report.rfind(html_page_start("gooch report: " + testing::sample_run().suite), 0), 0u)
      << "the run report starts with the same head";
}

}  // namespace
}  // namespace gooch::report
