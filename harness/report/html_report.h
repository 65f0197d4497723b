#pragma once
// A self-contained HTML report in one folder: index.html plus the images the
// caller has written there (CaseResult::images holds their paths relative to
// the folder). Failures first (by status severity, then suite/name); a
// summary of counts per status at the top; per case the reference, actual
// and diff side by side, an image that swaps reference and actual on hover
// or click, the mask and FLIP map when present, the metrics, the tolerance
// that applied and the parameters.
//
// The markup is generated here rather than from a template file: its shape
// follows the data (any number of cases, images and table rows), and one
// escape function on every interpolated string is easier to audit than a
// template language. The style sheet and script are files
// (harness/report/report.css, report.js), embedded at build time and
// inlined. The output is well-formed XHTML5 (parses as XML as well as HTML).

#include <optional>
#include <string>
#include <string_view>

#include "harness/report/results.h"

namespace gooch::report {

struct HtmlReportOptions {
  std::optional<std::string> bench_plot;  // path of a benchmark plot, relative to the report folder
  std::string title;                      // default: "gooch report: <suite>"
};

// The page. When `report_dir` is not empty an image whose file is missing
// there is shown as a "missing" placeholder instead of a broken link.
std::string html_report(const RunResults& results, const HtmlReportOptions& options = {},
                        const std::string& report_dir = "");

// Writes <report_dir>/index.html (creating the folder); ExitCode::output on failure.
void write_html_report(const std::string& report_dir, const RunResults& results, const HtmlReportOptions& options = {});

// Every HTML page gooch writes (this report, the figures index) starts here:
// the doctype, the head with `title` and the embedded style sheet
// (report.css), and the opening <body>. The one place the style comes from.
std::string html_page_start(std::string_view title);

// A whole page: html_page_start(title), `body` (well-formed XHTML whose text
// the caller has escaped), and the closing tags.
std::string html_page(std::string_view title, std::string_view body);

// & < > " ' as character references: safe in text and in quoted attributes.
std::string escape_html(std::string_view text);

// Percent-encodes a relative path for href/src (bytes outside A-Z a-z 0-9 - . _ ~ /).
std::string url_path(std::string_view path);

// The embedded style sheet and script by file name: "report.css", "report.js".
std::string_view report_asset(std::string_view name);

}  // namespace gooch::report
