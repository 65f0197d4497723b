#include "harness/report/ci_report.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/printf_text.h"

namespace gooch::report {
namespace {

bool needs_attention(Status s) { return int(s) >= int(Status::warn); }
bool is_error_level(Status s) { return int(s) >= int(Status::fail); }

std::string g4(double v) { return printf_text("%.4g", v); }

// The suite file as GitHub wants it: relative to the workspace.
std::string annotation_path(const std::string& file, const std::string& workspace) {
  const std::filesystem::path p(file);
  if (!p.is_absolute() || workspace.empty()) return file;
  const std::filesystem::path rel = p.lexically_relative(std::filesystem::path(workspace).lexically_normal());
  if (rel.empty() || *rel.begin() == "..") return file;
  return rel.generic_string();
}

std::string metrics_text(const CaseResult& c) {
  if (!c.metrics) return "";
  const CompareResults& m = *c.metrics;
  if (m.size_mismatch) return m.message.empty() ? "size mismatch" : m.message;
  std::string text = "rms " + g4(m.rms) + ", max " + g4(m.max_error) + " at (" + std::to_string(m.max_x) + "," +
                     std::to_string(m.max_y) + "), " + g4(m.fraction_failing * 100.0) + "% of pixels fail";
  if (m.flip_mean) text += ", FLIP mean " + g4(*m.flip_mean);
  return text;
}

// What an annotation says: the reason, the metrics, the baseline.
std::string annotation_message(const CaseResult& c) {
  std::string text = std::string(to_string(c.status)) + (c.message.empty() ? "" : ": " + c.message);
  if (const std::string m = metrics_text(c); !m.empty()) text += "\n" + m;
  if (const std::string b = baseline_text(c); !b.empty()) text += "\nbaseline: " + b;
  if (!c.renderer_key.empty()) text += "\nrenderer key: " + c.renderer_key;
  return text;
}

// The cases a summary lists: those that did not pass, worst first, then by key and id.
std::vector<const CaseResult*> attention_cases(const RunResults& results) {
  std::vector<const CaseResult*> out;
  for (const CaseResult& c : results.cases) {
    if (needs_attention(c.status)) out.push_back(&c);
  }
  std::stable_sort(out.begin(), out.end(), [](const CaseResult* a, const CaseResult* b) {
    if (a->status != b->status) return int(a->status) > int(b->status);
    if (a->renderer_key != b->renderer_key) return a->renderer_key < b->renderer_key;
    return a->id() < b->id();
  });
  return out;
}

// A link target as Markdown reads it between ( and ): spaces and brackets encoded.
std::string link_target(const std::string& url) {
  std::string out;
  for (unsigned char ch : url) {
    if (ch <= ' ' || ch == '(' || ch == ')' || ch == '<' || ch == '>' || ch == '\\' || ch == '"' || ch >= 0x7f) {
      out += printf_text("%%%02X", unsigned(ch));
    } else {
      out += char(ch);
    }
  }
  return out;
}

}  // namespace

CiSystem ci_system(const std::string& choice, const char* github_actions, const char* gitlab_ci) {
  if (choice == "github") return CiSystem::github;
  if (choice == "gitlab") return CiSystem::gitlab;
  if (choice == "none") return CiSystem::none;
  if (choice != "auto") throw Error(ExitCode::usage, "--ci: expected auto, github, gitlab or none, got '" + choice + "'");
  if (github_actions && std::strcmp(github_actions, "true") == 0) return CiSystem::github;
  if (gitlab_ci && std::strcmp(gitlab_ci, "true") == 0) return CiSystem::gitlab;
  return CiSystem::none;
}

const char* to_string(CiSystem s) {
  switch (s) {
    case CiSystem::none: return "none";
    case CiSystem::github: return "github";
    case CiSystem::gitlab: return "gitlab";
  }
  return "?";
}

std::string github_escape_data(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '%') out += "%25";
    else if (ch == '\r') out += "%0D";
    else if (ch == '\n') out += "%0A";
    else out += ch;
  }
  return out;
}

std::string github_escape_property(const std::string& text) {
  std::string out;
  for (char ch : github_escape_data(text)) {
    if (ch == ':') out += "%3A";
    else if (ch == ',') out += "%2C";
    else out += ch;
  }
  return out;
}

std::string github_annotations(const RunResults& results, const std::string& workspace) {
  std::string out;
  for (const CaseResult* c : attention_cases(results)) {
    std::string properties;
    if (!c->suite_file.empty()) {
      properties = "file=" + github_escape_property(annotation_path(c->suite_file, workspace));
      if (c->line > 0) properties += ",line=" + std::to_string(c->line);
      properties += ",";
    }
    properties += "title=" + github_escape_property(c->id() + " (" + to_string(c->status) + ")");
    out += std::string(is_error_level(c->status) ? "::error " : "::warning ") + properties +
           "::" + github_escape_data(annotation_message(*c)) + "\n";
  }
  return out;
}

std::string markdown_cell(const std::string& text, std::size_t max_bytes) {
  // Every ASCII punctuation character may be backslash-escaped in CommonMark
  // (and GitHub's Markdown); these are the ones that could start emphasis,
  // code, a link or an image, HTML, an entity, math or a table cell (a cell
  // never starts a line, so list and heading marks need none).
  static const std::string special = "\\`*_{}[]()<>#!|~&$";
  std::string out;
  std::size_t used = 0;  // bytes of `text` taken
  for (; used < text.size(); ++used) {
    const unsigned char ch = static_cast<unsigned char>(text[used]);
    std::string piece;
    if (ch < 0x20 || ch == 0x7f) {
      piece = " ";
    } else if (special.find(char(ch)) != std::string::npos) {
      piece = std::string("\\") + char(ch);
    } else {
      piece = std::string(1, char(ch));
    }
    if (out.size() + piece.size() > max_bytes) break;
    out += piece;
  }
  if (used < text.size()) {
    while (!out.empty() && out.size() + 3 > max_bytes) out.pop_back();
    // Back to a UTF-8 boundary: a last character cut short goes.
    std::size_t start = out.size();
    while (start > 0 && (static_cast<unsigned char>(out[start - 1]) & 0xC0) == 0x80) --start;
    if (start > 0 && static_cast<unsigned char>(out[start - 1]) >= 0xC0) {
      const unsigned char lead = static_cast<unsigned char>(out[start - 1]);
      const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : 2;
      if (out.size() - (start - 1) < length) out.resize(start - 1);
    }
    // Never an escape without what it escapes. A backslash of the text is
    // itself escaped ("\\"): an odd run at the end is a cut escape.
    std::size_t run = 0;
    while (run < out.size() && out[out.size() - 1 - run] == '\\') ++run;
    if (run % 2 == 1) out.pop_back();
    out += "...";
  }
  return out;
}

std::string github_summary(const RunResults& results, const SummaryOptions& options) {
  const auto counts = results.counts();
  const std::vector<const CaseResult*> listed = attention_cases(results);
  const std::size_t cell = std::max<std::size_t>(options.max_cell, 16);
  std::string head = "## gooch " + options.command + ": " + markdown_cell(results.suite, cell) + ": " +
                     std::string(to_string(results.worst())) +
                     (results.shard == "1/1" ? "" : " (shard " + markdown_cell(results.shard, cell) + ")") + "\n\n";
  head += "| status | cases |\n|---|---:|\n";
  for (const auto& [status, n] : counts) {
    if (n > 0) head += "| " + std::string(to_string(status)) + " | " + std::to_string(n) + " |\n";
  }
  head += "| all | " + std::to_string(results.cases.size()) + " |\n\n";
  const bool mixed = std::any_of(results.cases.begin(), results.cases.end(),
                                 [](const CaseResult& c) { return !c.renderer_key.empty(); });
  head += std::string(mixed ? "Renderer keys (shards of different renderers, grouped by key): "
                            : "Renderer key: ") + markdown_cell(results.renderer_key.empty() ? "(none)" : results.renderer_key, cell) +
          "\n\n";
  if (!options.report.empty()) {
    head += "Report: " + markdown_cell(options.report, cell);
    if (!options.run_url.empty()) head += ", in the artifacts of [this run](" + link_target(options.run_url) + ")";
    head += "\n\n";
  }
  std::string table;
  if (!listed.empty()) {
    table = "### Cases that did not pass (" + std::to_string(listed.size()) + ")\n\n| case | status | suite line | " +
            std::string(mixed ? "renderer key | " : "") + "metrics | baseline | why |\n|---|---|---|" +
            std::string(mixed ? "---|" : "") + "---|---|---|\n";
  }
  // What is said when rows are left out; its size is reserved up front.
  const auto left_out = [&](std::size_t n) {
    return "\n" + std::to_string(n) + " more cases that did not pass are not listed (GitHub keeps 1 MiB of summary " +
           "a step); every case is in the report.\n";
  };
  const std::size_t reserve = left_out(listed.size()).size();
  if (head.size() > options.budget) return "";
  if (head.size() + table.size() + reserve > options.budget) {
    return listed.empty() || head.size() + left_out(listed.size()).size() > options.budget
               ? head
               : head + left_out(listed.size());
  }
  std::string out = head + table;
  std::size_t shown = 0;
  for (const CaseResult* c : listed) {
    std::string where = "";
    if (!c->suite_file.empty()) {
      const std::string path = annotation_path(c->suite_file, options.workspace);
      const std::string text = markdown_cell(c->location().empty() ? path : path + ":" + std::to_string(c->line), cell);
      const bool relative = !std::filesystem::path(path).is_absolute();
      where = !options.blob_url.empty() && relative
                  ? "[" + text + "](" + link_target(options.blob_url + "/" + path +
                                                    (c->line > 0 ? "#L" + std::to_string(c->line) : "")) + ")"
                  : text;
    }
    std::string row = "| " + markdown_cell(c->id(), cell) + " | " + to_string(c->status) + " | " + where + " | ";
    if (mixed) row += markdown_cell(c->renderer_key, cell) + " | ";
    row += markdown_cell(metrics_text(*c), cell) + " | " + markdown_cell(baseline_text(*c), cell) + " | " +
           markdown_cell(c->message, cell) + " |\n";
    const std::size_t after = out.size() + row.size();
    const bool last = shown + 1 == listed.size();
    if (after + (last ? 0 : reserve) > options.budget) break;
    out += row;
    ++shown;
  }
  if (shown < listed.size()) out += left_out(listed.size() - shown);
  return out;
}

}  // namespace gooch::report
