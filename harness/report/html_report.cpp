#include "harness/report/html_report.h"

#include "harness/core/embedded_file.h"


#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/printf_text.h"
#include "harness/report/console.h"

namespace gooch::report {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  return printf_text("%.6g", v);
}

class Page {
 public:
  explicit Page(const std::string& report_dir) : dir_(report_dir) {}

  void raw(std::string_view s) { out_ += s; }
  void text(std::string_view s) { out_ += escape_html(s); }
  // <tag attr="value"...>, attributes escaped.
  void open(std::string_view tag, std::initializer_list<std::pair<std::string_view, std::string>> attributes = {}) {
    out_ += "<";
    out_ += tag;
    for (const auto& [name, value] : attributes) {
      out_ += " ";
      out_ += name;
      out_ += "=\"" + escape_html(value) + "\"";
    }
    out_ += ">";
  }
  // A line break after block elements keeps the file readable; none after
  // inline ones, where it would become text.
  void close(std::string_view tag) {
    out_ += "</";
    out_ += tag;
    out_ += ">";
    if (tag != "span" && tag != "a" && tag != "th" && tag != "td") out_ += "\n";
  }
  void element(std::string_view tag, std::string_view content,
               std::initializer_list<std::pair<std::string_view, std::string>> attributes = {}) {
    open(tag, attributes);
    text(content);
    close(tag);
  }

  bool image_exists(const std::string& path) const {
    if (dir_.empty()) return true;
    std::error_code ec;
    return fs::is_regular_file(fs::path(dir_) / path, ec);
  }

  void figure(const std::string& caption, const std::string* path) {
    open("figure");
    if (path && image_exists(*path)) {
      // Lazily: a report of a thousand cases loads the images of the ones in view.
      raw("<img src=\"" + escape_html(url_path(*path)) + "\" alt=\"" + escape_html(caption) +
          "\" loading=\"lazy\" decoding=\"async\"/>");
    } else {
      element("div", "no " + caption, {{"class", "missing"}});
    }
    element("figcaption", caption);
    close("figure");
  }

  void row(std::string_view key, const std::string& value) {
    open("tr");
    element("th", key);
    element("td", value);
    close("tr");
  }

  std::string take() { return std::move(out_); }

 private:
  std::string dir_;
  std::string out_;
};

const std::string* find_image(const CaseResult& c, const char* role) {
  auto it = c.images.find(role);
  return it == c.images.end() ? nullptr : &it->second;
}

void metrics_table(Page& p, const CaseResult& c) {
  if (!c.metrics) return;
  const CompareResults& m = *c.metrics;
  p.open("table");
  p.element("caption", "metrics");
  p.row("size", std::to_string(m.width) + "x" + std::to_string(m.height));
  if (m.size_mismatch) {
    p.row("size mismatch", m.message);
  } else {
    static const char* channels = "RGBA";
    p.row("mean |d|", num(m.mean_abs));
    p.row("rms", num(m.rms));
    p.row("psnr", num(m.psnr) + " dB");
    p.row("max", num(m.max_error) + " at (" + std::to_string(m.max_x) + "," + std::to_string(m.max_y) + ") " +
                     (m.max_channel >= 0 && m.max_channel < 4 ? std::string(1, channels[m.max_channel]) : "?"));
    p.row("max after shift test", num(m.max_fail_error));
    p.row("pixels over threshold", std::to_string(m.count_over));
    p.row("pixels failing", std::to_string(m.count_fail) + " (fraction " + num(m.fraction_failing) + ")");
  }
  if (m.flip_mean) p.row("FLIP mean", num(*m.flip_mean));
  if (m.flip_p95) p.row("FLIP weighted p95", num(*m.flip_p95));
  if (m.flip_max) p.row("FLIP max", num(*m.flip_max));
  if (m.flip_percentile) p.row(std::string("FLIP weighted p") + num(m.flip_percentile->first), num(m.flip_percentile->second));
  p.close("table");
}

void tolerance_table(Page& p, const Tolerance& t) {
  p.open("table");
  p.element("caption", "tolerance");
  p.row("threshold", num(t.threshold));
  p.row("max_fraction", num(t.max_fraction));
  p.row("hard_max", num(t.hard_max));
  p.row("shift_radius", std::to_string(t.shift_radius));
  if (t.warn_fraction >= 0) p.row("warn_fraction", num(t.warn_fraction));
  if (t.flip_mean) p.row("flip_mean", num(*t.flip_mean));
  if (t.flip_percentile) p.row("flip_percentile", std::string("p") + num(t.flip_percentile->first) + " <= " + num(t.flip_percentile->second));
  p.close("table");
}

void case_section(Page& p, const CaseResult& c, int index) {
  const std::string status_class = std::string("s-") + to_string(c.status);
  p.open("section", {{"class", "case " + status_class}, {"id", "case-" + std::to_string(index)},
                     {"data-index", std::to_string(index - 1)}});
  p.open("h2");
  p.element("span", status_label(c.status), {{"class", "badge " + status_class}});
  p.text(c.id());
  p.close("h2");
  if (!c.message.empty()) p.element("p", c.message, {{"class", "message"}});
  if (const std::string b = baseline_text(c); !b.empty()) p.element("p", "baseline: " + b, {{"class", "baseline"}});
  if (!c.renderer_key.empty()) p.element("p", "renderer key: " + c.renderer_key, {{"class", "baseline"}});
  if (!c.adjustments.empty()) {
    p.open("ul", {{"class", "warnings"}});
    for (const std::string& a : c.adjustments) p.element("li", "changed: " + a);
    p.close("ul");
  }
  if (!c.warnings.empty()) {
    p.open("ul", {{"class", "warnings"}});
    for (const std::string& w : c.warnings) p.element("li", "warning: " + w);
    p.close("ul");
  }

  // The images and tables in a <template>: inert until review.js shows the
  // case, so that a report of a thousand cases is parsed, not laid out and
  // loaded, before the first one is shown.
  p.raw("<template class=\"details\">");
  const std::string* reference = find_image(c, "reference");
  const std::string* actual = find_image(c, "actual");
  if (!c.images.empty()) {
    p.open("div", {{"class", "images"}});
    p.figure("reference", reference);
    // A passing case's render is not encoded (it equals the reference within
    // tolerance; check --write-images keeps it): no empty frame for it.
    if (actual || c.status != Status::pass) p.figure("actual", actual);
    if (const std::string* diff = find_image(c, "diff")) p.figure("difference", diff);
    if (reference && actual && p.image_exists(*reference) && p.image_exists(*actual)) {
      p.open("figure", {{"class", "swap"}});
      p.raw("<img loading=\"lazy\" src=\"" + escape_html(url_path(*reference)) + "\" data-a=\"" + escape_html(url_path(*reference)) +
            "\" data-b=\"" + escape_html(url_path(*actual)) +
            "\" data-a-label=\"reference\" data-b-label=\"actual\" alt=\"reference and actual, swapped on hover\"/>");
      p.open("figcaption");
      p.text("hover or click to swap: ");
      p.element("span", "reference");
      p.close("figcaption");
      p.close("figure");
    }
    if (const std::string* mask = find_image(c, "mask")) p.figure("error mask", mask);
    if (const std::string* flip = find_image(c, "flip")) p.figure("FLIP", flip);
    for (const auto& [role, path] : c.images) {
      if (role != "reference" && role != "actual" && role != "diff" && role != "mask" && role != "flip") {
        p.figure(role, &path);
      }
    }
    p.close("div");
  }
  metrics_table(p, c);
  tolerance_table(p, c.tolerance);
  if (!c.parameters.empty()) {
    p.open("table");
    p.element("caption", "parameters");
    for (const auto& [key, value] : c.parameters) p.row(key, value);
    p.close("table");
  }
  p.open("table");
  p.element("caption", "time");
  p.row("render", num(c.render_ms) + " ms");
  p.row("compare", num(c.compare_ms) + " ms");
  // --profile: the case's stages, every thread's time together.
  for (const StageTime& st : c.profile) {
    p.row(st.stage, num(st.main_ms + st.other_ms) + " ms" + (st.hits ? " (" + std::to_string(st.hits) + " hits)" : ""));
  }
  p.close("table");
  p.raw("</template>\n");
  p.close("section");
}

// --profile: where the run's time went (harness/core/profile.h explains the
// accounting: main thread = critical path, other threads overlap it).
void profile_section(Page& p, const RunProfile& profile) {
  p.open("table", {{"class", "profile"}});
  p.element("caption", "profile: wall " + num(profile.wall_ms) +
                           " ms; the main thread's stages are the critical path, other threads overlap them");
  p.raw("<tr><th>stage</th><th>main thread ms</th><th>% of wall</th><th>other threads ms</th><th>count</th>"
        "<th>hits</th></tr>\n");
  const auto cells = [&](const std::string& stage, double main, const std::string& other, const std::string& count,
                         const std::string& hits) {
    p.raw("<tr><td>" + escape_html(stage) + "</td><td>" + num(main) + "</td><td>" +
          num(profile.wall_ms > 0 ? 100.0 * main / profile.wall_ms : 0.0) + "</td><td>" + other + "</td><td>" + count +
          "</td><td>" + hits + "</td></tr>\n");
  };
  double other = 0;
  for (const StageTime& s : profile.stages) {
    cells(s.stage, s.main_ms, num(s.other_ms), std::to_string(s.count), std::to_string(s.hits));
    other += s.other_ms;
  }
  cells("sum", profile.main_ms(), num(other), "", "");
  cells("unaccounted (start-up, reports)", profile.wall_ms - profile.main_ms(), "", "", "");
  p.close("table");
}

// What review.js needs of each case, as JSON that is text to both an HTML
// and an XML parser: '<', '>' and '&' as \u escapes.
std::string review_data(const std::vector<const CaseResult*>& order) {
  nlohmann::json cases = nlohmann::json::array();
  for (const CaseResult* c : order) {
    nlohmann::json images = nlohmann::json::object();
    for (const auto& [role, path] : c->images) images[role] = url_path(path);
    nlohmann::json j = {{"id", c->id()},          {"name", c->name}, {"status", to_string(c->status)},
                        {"message", c->message}, {"images", images}, {"accept", c->manifest.has_value()}};
    if (c->metrics) {
      const CompareResults& m = *c->metrics;
      j["width"] = m.width;
      j["height"] = m.height;
      if (std::isfinite(m.rms)) j["rms"] = m.rms;
      if (std::isfinite(m.max_error)) j["max_error"] = m.max_error;
      j["max_x"] = m.max_x;
      j["max_y"] = m.max_y;
      if (m.flip_mean && std::isfinite(*m.flip_mean)) j["flip_mean"] = *m.flip_mean;
      if (m.flip_max && std::isfinite(*m.flip_max)) j["flip_max"] = *m.flip_max;
    }
    cases.push_back(std::move(j));
  }
  const std::string text = cases.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '<': out += "\\u003c"; break;
      case '>': out += "\\u003e"; break;
      case '&': out += "\\u0026"; break;
      default: out += ch;
    }
  }
  return out;
}

}  // namespace

std::span<const EmbeddedFile> report_asset_table();  // generated (cmake/GoochEmbed.cmake)

std::string_view report_asset(std::string_view name) {
  return find_embedded(report_asset_table(), std::string("harness/report/") + std::string(name));
}

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string url_path(std::string_view path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (char ch : path) {
    const auto b = static_cast<unsigned char>(ch);
    if ((b >= 'A' && b <= 'Z') || (b >= 'a' && b <= 'z') || (b >= '0' && b <= '9') || ch == '-' || ch == '.' ||
        ch == '_' || ch == '~' || ch == '/') {
      out += ch;
    } else {
      out += '%';
      out += hex[b >> 4];
      out += hex[b & 15];
    }
  }
  return out;
}

std::string html_page_start(std::string_view title) {
  std::string out =
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  out += "<title>" + escape_html(title) + "</title>\n";
  // CDATA inside comments: raw text to an HTML parser, literal text to an XML one.
  out += "<style>/*<![CDATA[*/\n";
  out += report_asset("report.css");
  out += "/*]]>*/</style>\n</head>\n<body>\n";
  return out;
}

std::string html_page(std::string_view title, std::string_view body) {
  std::string out = html_page_start(title);
  out += body;
  out += "</body>\n</html>\n";
  return out;
}

std::string html_report(const RunResults& results, const HtmlReportOptions& options, const std::string& report_dir) {
  Page p(report_dir);
  const std::string title = options.title.empty() ? "gooch report: " + results.suite : options.title;
  p.raw(html_page_start(title));
  p.element("h1", title);

  std::string run;
  for (const auto& [label, value] : {std::pair<const char*, const std::string&>{"tool ", results.tool_version},
                                     {"renderer ", results.renderer},
                                     {"renderer key ", results.renderer_key},
                                     {"started ", results.started_at},
                                     {"shard ", results.shard}}) {
    if (value.empty()) continue;
    run += (run.empty() ? "" : ", ") + std::string(label) + value;
  }
  if (!run.empty()) p.element("p", run, {{"class", "run"}});

  const std::map<Status, int> counts = results.counts();
  p.open("p", {{"class", "summary"}});
  for (int s = int(Status::error); s >= 0; --s) {
    const Status status = Status(s);
    if (counts.at(status) == 0) continue;
    p.element("span", std::to_string(counts.at(status)) + " " + to_string(status),
              {{"class", std::string("s-") + to_string(status)}});
  }
  p.close("p");
  p.element("p", summary_line(counts) + " (worst: " + to_string(results.worst()) + ")", {{"class", "summary-line"}});
  const auto warned = std::count_if(results.cases.begin(), results.cases.end(),
                                    [](const CaseResult& c) { return !c.warnings.empty(); });
  if (warned > 0) {
    p.element("p", std::to_string(warned) + (warned == 1 ? " case carries" : " cases carry") +
                       " warnings: see the case sections",
              {{"class", "warnings"}});
  }
  if (options.bench_plot) {
    p.open("p");
    p.element("a", "benchmark plot", {{"href", url_path(*options.bench_plot)}});
    p.close("p");
  }

  if (results.profile) profile_section(p, *results.profile);

  std::vector<const CaseResult*> order;
  for (const CaseResult& c : results.cases) order.push_back(&c);
  // Grouped by renderer key where a merge of mixed renderers set one (else all are ""), failures first.
  std::stable_sort(order.begin(), order.end(), [](const CaseResult* a, const CaseResult* b) {
    if (a->renderer_key != b->renderer_key) return a->renderer_key < b->renderer_key;
    if (a->status != b->status) return int(a->status) > int(b->status);
    return std::tie(a->suite, a->name) < std::tie(b->suite, b->name);
  });
  p.raw("<div id=\"cases\">\n");
  int index = 0;
  for (const CaseResult* c : order) case_section(p, *c, ++index);
  p.raw("</div>\n");

  // The cases as data for the reviewer's page (review.js), in section order.
  p.raw("<script type=\"application/json\" id=\"gooch-cases\">");
  p.raw(review_data(order));
  p.raw("</script>\n");
  p.raw("<style>/*<![CDATA[*/\n");
  p.raw(report_asset("review.css"));
  p.raw("/*]]>*/</style>\n");
  p.raw("<script>//<![CDATA[\n");
  p.raw(report_asset("report.js"));
  p.raw(report_asset("review.js"));
  p.raw("//]]></script>\n</body>\n</html>\n");
  return p.take();
}

void write_html_report(const std::string& report_dir, const RunResults& results, const HtmlReportOptions& options) {
  std::error_code ec;
  fs::create_directories(report_dir, ec);
  if (ec) throw Error(ExitCode::output, report_dir + ": cannot create the report folder: " + ec.message());
  const std::string html = html_report(results, options, report_dir);
  const fs::path target = fs::path(report_dir) / "index.html";
  write_text_atomically(target, html);
}

}  // namespace gooch::report
