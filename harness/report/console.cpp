#include "harness/report/console.h"

#include <unistd.h>

#include <cstdio>

#include "harness/core/printf_text.h"

namespace gooch::report {
namespace {

// Literal formats only (-Wformat-nonliteral): 4 significant digits, and
// milliseconds to one decimal.
std::string g4(double v) {
  return printf_text("%.4g", v);
}

std::string f1(double v) {
  return printf_text("%.1f", v);
}

}  // namespace

const char* status_label(Status s) {
  switch (s) {
    case Status::unchanged: return "SAME";
    case Status::pass: return "PASS";
    case Status::skip: return "SKIP";
    case Status::warn: return "WARN";
    case Status::flaky: return "FLAKY";
    case Status::fail: return "FAIL";
    case Status::missing_reference: return "MISS";
    case Status::error: return "ERROR";
  }
  return "?";
}

std::string case_line(const CaseResult& c) {
  std::string label = status_label(c.status);
  label.resize(5, ' ');
  std::string line = label + " " + c.id();
  if (c.metrics && !c.metrics->size_mismatch) {
    const CompareResults& m = *c.metrics;
    static const char* channels = "RGBA";
    line += "  rms " + g4(m.rms) + " max " + g4(m.max_error) + " @ (" +
            std::to_string(m.max_x) + "," + std::to_string(m.max_y) + ") " +
            (m.max_channel >= 0 && m.max_channel < 4 ? std::string(1, channels[m.max_channel])
                                                     : std::to_string(m.max_channel));
    if (m.flip_mean) line += " flip " + g4(*m.flip_mean);
  }
  const double ms = c.render_ms + c.compare_ms;
  if (ms > 0) line += "  " + f1(ms) + " ms";
  if (!c.message.empty()) line += "  - " + c.message;
  // Only keyed choices are named: every other case used its default reference.
  if (!c.baseline_key.empty() || !c.tolerance_key.empty()) line += "  [baseline " + baseline_text(c) + "]";
  // Where to look, for every case that did not pass: the suite line that defines it.
  const bool passed = c.status == Status::pass || c.status == Status::unchanged || c.status == Status::skip;
  if (!passed && !c.location().empty()) line += "  at " + c.location();
  return line;
}

std::string summary_line(const std::map<Status, int>& counts) {
  auto n = [&](Status s) {
    auto it = counts.find(s);
    return std::to_string(it == counts.end() ? 0 : it->second);
  };
  // Named only when there are some, so that the line CI scripts read stays as it was.
  std::string more;
  if (n(Status::flaky) != "0") more += ", " + n(Status::flaky) + " flaky";
  if (n(Status::skip) != "0") more += ", " + n(Status::skip) + " skipped";
  return n(Status::pass) + " passed, " + n(Status::fail) + " failed, " + n(Status::warn) + " warned, " +
         n(Status::missing_reference) + " missing references, " + n(Status::error) + " errors, " +
         n(Status::unchanged) + " unchanged" + more;
}

std::string baseline_summary_line(const RunResults& r) {
  int keyed = 0;
  for (const CaseResult& c : r.cases) keyed += !c.baseline_key.empty() || !c.tolerance_key.empty();
  return "renderer key " + r.renderer_key + ": " + std::to_string(keyed) + " of " + std::to_string(r.cases.size()) +
         " cases judged by a keyed baseline or tolerance";
}

ConsoleProgress::ConsoleProgress(std::FILE* out, int total) : ConsoleProgress(out, total, isatty(fileno(out)) != 0) {}

ConsoleProgress::ConsoleProgress(std::FILE* out, int total, bool terminal)
    : out_(out), total_(total), terminal_(terminal) {}

void ConsoleProgress::clear() {
  if (!progress_shown_) return;
  std::fputs("\r\033[K", out_);  // carriage return, erase to end of line
  progress_shown_ = false;
}

void ConsoleProgress::start(const std::string& case_id) {
  if (!terminal_) return;
  clear();
  const int width = int(std::to_string(total_).size());
  std::fprintf(out_, "[%*d/%d] %s", width, done_ + 1, total_, case_id.c_str());
  std::fflush(out_);
  progress_shown_ = true;
}

void ConsoleProgress::finish(const CaseResult& c) {
  clear();
  ++done_;
  std::fprintf(out_, "%s\n", case_line(c).c_str());
  for (const std::string& a : c.adjustments) std::fprintf(out_, "      changed: %s\n", a.c_str());
  for (const std::string& w : c.warnings) std::fprintf(out_, "      warning: %s\n", w.c_str());
  std::fflush(out_);
}

}  // namespace gooch::report
