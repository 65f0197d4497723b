#include "harness/bench/bench_output.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/report/html_report.h"

extern char** environ;

namespace gooch::bench {

namespace fs = std::filesystem;

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

std::vector<std::string> row_fields(const BenchRow& r) {
  return {r.case_name,
          r.knob,
          r.value,
          std::to_string(r.width),
          std::to_string(r.height),
          std::to_string(r.samples),
          r.format,
          std::to_string(r.tessellation),
          r.per_vertex ? "true" : "false",
          r.model,
          r.lines ? "true" : "false",
          number(r.median_ms),
          number(r.min_ms),
          number(r.floor_constant_ms),
          number(r.floor_constant_min_ms),
          number(r.floor_clear_ms),
          number(r.shading_cost()),
          number(r.rms),
          number(r.max_error),
          number(r.flip_mean),
          r.pareto_rms ? "true" : "false",
          r.pareto_flip ? "true" : "false"};
}

// The cases in the order they first appear.
std::vector<std::string> case_order(const std::vector<BenchRow>& rows) {
  std::vector<std::string> names;
  for (const BenchRow& r : rows) {
    if (std::find(names.begin(), names.end(), r.case_name) == names.end()) names.push_back(r.case_name);
  }
  return names;
}

// gnuplot data: one block a case (separated by two blank lines: gnuplot's `index`).
std::string points_data(const std::vector<BenchRow>& rows, const std::vector<std::string>& cases) {
  std::ostringstream s;
  s << "# median_ms rms flip_mean label (one block a case)\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (i) s << "\n\n";
    s << "# " << cases[i] << "\n";
    for (const BenchRow& r : rows) {
      if (r.case_name != cases[i]) continue;
      std::string label = r.knob + "=" + r.value;
      std::replace(label.begin(), label.end(), '"', '\'');
      s << number(r.median_ms) << " " << number(r.rms) << " " << number(r.flip_mean) << " \"" << label << "\"\n";
    }
  }
  return s.str();
}

std::string front_data(const std::vector<BenchRow>& rows, const std::vector<std::string>& cases, bool flip) {
  std::ostringstream s;
  s << "# median_ms " << (flip ? "flip_mean" : "rms") << " label, on the case's Pareto front, by time\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (i) s << "\n\n";
    s << "# " << cases[i] << "\n";
    std::vector<CostError> points;
    std::vector<std::string> labels;
    for (const BenchRow& r : rows) {
      if (r.case_name != cases[i]) continue;
      points.push_back({r.median_ms, flip ? r.flip_mean : r.rms});
      labels.push_back(r.knob + "=" + r.value);
      std::replace(labels.back().begin(), labels.back().end(), '"', '\'');
    }
    for (std::size_t k : pareto_front(points)) {
      s << number(points[k].cost) << " " << number(points[k].error) << " \"" << labels[k] << "\"\n";
    }
  }
  return s.str();
}

// gnuplot takes its settings as one -e string of single-quoted values.
std::string gnuplot_string(const std::string& s) {
  if (s.find('\'') != std::string::npos) {
    throw Error(ExitCode::output, "bench plot: the path or name '" + s + "' contains a single quote, which gnuplot's -e cannot take");
  }
  return "'" + s + "'";
}

// posix_spawnp rather than std::system: no shell, so no quoting of paths, and
// a missing gnuplot shows as ENOENT instead of the shell's exit code 127.
void run_gnuplot(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  std::vector<std::string> storage = args;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc == ENOENT) {
    throw Error(ExitCode::unsupported,
                "bench plot: gnuplot is not installed (Debian: apt-get install gnuplot-nox); the tables are written");
  }
  if (rc != 0) throw Error(ExitCode::output, std::string("bench plot: cannot start gnuplot: ") + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream f(log);
    std::stringstream text;
    text << f.rdbuf();
    throw Error(ExitCode::output, "bench plot: gnuplot failed (" + log.string() + "):\n" + text.str());
  }
}

std::string index_page(const std::vector<BenchRow>& rows, const std::string& suite_name, const OutputFiles& files) {
  using report::escape_html;
  using report::url_path;
  std::ostringstream p;
  const std::string title = "gooch bench: " + suite_name;
  p << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n"
    << "<title>" << escape_html(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:1em}table{border-collapse:collapse;font-size:85%}"
       "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}td.t{text-align:left}tr.front{background:#efe}"
       "img{max-width:100%}</style>\n</head>\n<body>\n"
    << "<h1>" << escape_html(title) << "</h1>\n"
    << "<p>Median frame time (render, resolve, readback) against the error from the ground truth; each case's "
       "Pareto front is the line. Floors: the same mesh and target with a constant-colour shader, and a frame that "
       "only clears and reads back. Tables: <a href=\""
    << url_path(files.csv.filename().string()) << "\">bench.csv</a>, <a href=\""
    << url_path(files.json.filename().string()) << "\">bench.json</a>.</p>\n"
    << "<p><a href=\"" << url_path(files.plot.filename().string()) << "\"><img src=\""
    << url_path(files.plot.filename().string()) << "\" alt=\"frame time against error\"/></a></p>\n<table>\n<tr>";
  for (const std::string& c : csv_columns()) p << "<th>" << escape_html(c) << "</th>";
  p << "</tr>\n";
  for (const BenchRow& r : rows) {
    p << "<tr" << (r.pareto_rms || r.pareto_flip ? " class=\"front\"" : "") << ">";
    const std::vector<std::string> f = row_fields(r);
    for (std::size_t i = 0; i < f.size(); ++i) p << "<td" << (i < 3 ? " class=\"t\"" : "") << ">" << escape_html(f[i]) << "</td>";
    p << "</tr>\n";
  }
  p << "</table>\n</body>\n</html>\n";
  return p.str();
}

}  // namespace

std::vector<std::size_t> pareto_front(const std::vector<CostError>& points) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isnan(points[i].cost) && !std::isnan(points[i].error)) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (points[a].cost != points[b].cost) return points[a].cost < points[b].cost;
    return points[a].error < points[b].error;
  });
  // By cost, then error: a point is on the front when its error is below
  // every cheaper (or equally cheap, earlier) point's.
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (std::size_t i : order) {
    if (points[i].error < best) {
      front.push_back(i);
      best = points[i].error;
    }
  }
  return front;
}

void mark_pareto_fronts(std::vector<BenchRow>& rows) {
  for (const std::string& name : case_order(rows)) {
    std::vector<std::size_t> members;
    std::vector<CostError> by_rms, by_flip;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].case_name != name) continue;
      members.push_back(i);
      by_rms.push_back({rows[i].median_ms, rows[i].rms});
      by_flip.push_back({rows[i].median_ms, rows[i].flip_mean});
    }
    // Rows of one configuration under several knobs carry equal numbers: mark them all.
    const auto mark = [&](const std::vector<CostError>& points, bool BenchRow::*flag) {
      std::set<std::pair<double, double>> on_front;
      for (std::size_t k : pareto_front(points)) on_front.insert({points[k].cost, points[k].error});
      for (std::size_t k = 0; k < members.size(); ++k) {
        rows[members[k]].*flag = on_front.count({points[k].cost, points[k].error}) > 0;
      }
    };
    mark(by_rms, &BenchRow::pareto_rms);
    mark(by_flip, &BenchRow::pareto_flip);
  }
}

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> columns{
      "case",      "knob",         "value",      "width",      "height", "samples", "format", "tessellation",
      "per_vertex", "model",       "lines",      "median_ms",  "min_ms", "floor_constant_ms", "floor_constant_min_ms",
      "floor_clear_ms", "shading_cost", "rms",   "max",        "flip_mean", "pareto_rms", "pareto_flip"};
  return columns;
}

std::string to_csv(const std::vector<BenchRow>& rows) {
  std::string s;
  const auto line = [&](const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i) s += ',';
      s += csv_field(fields[i]);
    }
    s += "\n";
  };
  line(csv_columns());
  for (const BenchRow& r : rows) line(row_fields(r));
  return s;
}

nlohmann::json to_json(const std::vector<BenchRow>& rows, const std::string& suite_name) {
  nlohmann::json j;
  j["suite"] = suite_name;
  j["tool_version"] = GOOCH_VERSION;
  j["rows"] = nlohmann::json::array();
  for (const BenchRow& r : rows) {
    j["rows"].push_back({{"case", r.case_name},
                         {"knob", r.knob},
                         {"value", r.value},
                         {"width", r.width},
                         {"height", r.height},
                         {"samples", r.samples},
                         {"format", r.format},
                         {"tessellation", r.tessellation},
                         {"per_vertex", r.per_vertex},
                         {"model", r.model},
                         {"lines", r.lines},
                         {"median_ms", r.median_ms},
                         {"min_ms", r.min_ms},
                         {"floor_constant_ms", r.floor_constant_ms},
                         {"floor_constant_min_ms", r.floor_constant_min_ms},
                         {"floor_clear_ms", r.floor_clear_ms},
                         {"shading_cost", r.shading_cost()},
                         {"rms", r.rms},
                         {"max", r.max_error},
                         {"flip_mean", r.flip_mean},
                         {"pareto_rms", r.pareto_rms},
                         {"pareto_flip", r.pareto_flip}});
  }
  return j;
}

fs::path plot_script_path() {
  if (const char* env = std::getenv("GOOCH_PLOT_SCRIPT"); env && *env) return env;
  return fs::path(GOOCH_SOURCE_DIR) / "tools" / "plot_bench.gp";
}

OutputFiles write_bench_outputs(const std::vector<BenchRow>& rows, const std::string& suite_name,
                                const fs::path& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error(ExitCode::output, out_dir.string() + ": cannot create: " + ec.message());
  OutputFiles files{out_dir / "bench.csv", out_dir / "bench.json", out_dir / "bench.png", out_dir / "index.html"};
  write_text_atomically(files.csv, to_csv(rows));
  write_text_atomically(files.json, to_json(rows, suite_name).dump(2) + "\n");

  const std::vector<std::string> cases = case_order(rows);
  const fs::path points = out_dir / "bench_points.dat", front_rms = out_dir / "bench_front_rms.dat",
                 front_flip = out_dir / "bench_front_flip.dat";
  write_text_atomically(points, points_data(rows, cases));
  write_text_atomically(front_rms, front_data(rows, cases, false));
  write_text_atomically(front_flip, front_data(rows, cases, true));
  const fs::path script = plot_script_path();
  if (!fs::exists(script)) {
    throw Error(ExitCode::input, "bench plot: the gnuplot script " + script.string() +
                                     " does not exist (set GOOCH_PLOT_SCRIPT to tools/plot_bench.gp)");
  }
  std::string names;
  for (const std::string& c : cases) {
    if (!names.empty()) names += ' ';
    names += c;
  }
  const std::string settings = "points=" + gnuplot_string(points.string()) +
                               "; front_rms=" + gnuplot_string(front_rms.string()) +
                               "; front_flip=" + gnuplot_string(front_flip.string()) +
                               "; output=" + gnuplot_string(files.plot.string()) +
                               "; cases=" + gnuplot_string(names) + "; ncases=" + std::to_string(cases.size()) +
                               "; title_text=" + gnuplot_string("gooch bench: " + suite_name);
  run_gnuplot({"gnuplot", "-e", settings, script.string()}, out_dir / "bench_gnuplot.log");
  write_text_atomically(files.index, index_page(rows, suite_name, files));
  return files;
}

}  // namespace gooch::bench
