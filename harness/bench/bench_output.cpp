#include "harness/bench/bench_output.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "harness/core/data_files.h"
#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/printf_text.h"
#include "harness/report/html_report.h"

extern char** environ;

namespace gooch::bench {

namespace fs = std::filesystem;

namespace {

std::string number(double v) {
  if (std::isnan(v)) return "";  // not measured (a line coverage without lines)
  return printf_text("%.9g", v);
}

nlohmann::json or_null(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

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
          r.silhouettes,
          number(r.median_ms),
          number(r.min_ms),
          number(r.floor_constant_ms),
          number(r.floor_constant_min_ms),
          number(r.floor_clear_ms),
          number(r.shading_cost()),
          number(r.rms),
          number(r.max_error),
          number(r.flip_mean),
          number(r.line_coverage_error),
          number(r.line_missed),
          number(r.line_extra),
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

// The silhouette methods' rows of each case (knob "silhouettes"), for the
// line-methods plot: one block a case, one line a method.
std::string line_methods_data(const std::vector<BenchRow>& rows, const std::vector<std::string>& cases) {
  std::ostringstream s;
  s << "# median_ms line_coverage_error flip_mean method (one block a case)\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (i) s << "\n\n";
    s << "# " << cases[i] << "\n";
    for (const BenchRow& r : rows) {
      if (r.case_name != cases[i] || r.knob != "silhouettes") continue;
      s << number(r.median_ms) << " " << number(r.line_coverage_error) << " " << number(r.flip_mean) << " \""
        << r.value << "\"\n";
    }
  }
  return s.str();
}

bool has_line_methods(const std::vector<BenchRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const BenchRow& r) { return r.knob == "silhouettes"; });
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
// gnuplot draws to its stdout (output='/dev/stdout') and logs to its stderr,
// both pipes read here: the plot and the log reach the disk only through
// write_file_atomically, so a full disk is reported, never a short PNG that
// gnuplot's own unchecked writes would leave. Returns the PNG's bytes and
// writes the log to `log`.
std::string run_gnuplot(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  std::vector<std::string> storage = args;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  int out_pipe[2], err_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0) throw Error(ExitCode::output, std::string("bench plot: pipe: ") + std::strerror(errno));
  if (pipe2(err_pipe, O_CLOEXEC) != 0) {
    close(out_pipe[0]), close(out_pipe[1]);
    throw Error(ExitCode::output, std::string("bench plot: pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  close(err_pipe[1]);
  std::string png, text;
  if (rc == 0) {
    // Both pipes at once, so that neither fills while the other is read.
    pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
    std::string* sinks[2] = {&png, &text};
    int open_pipes = 2;
    char buf[1 << 16];
    while (open_pipes > 0) {
      if (poll(fds, 2, -1) < 0) {
        if (errno == EINTR) continue;
        break;
      }
      for (int k = 0; k < 2; ++k) {
        if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        const ssize_t n = read(fds[k].fd, buf, sizeof buf);
        if (n > 0) {
          sinks[k]->append(buf, std::size_t(n));
        } else if (n == 0 || errno != EINTR) {
          fds[k].fd = -1;
          --open_pipes;
        }
      }
    }
  }
  close(out_pipe[0]);
  close(err_pipe[0]);
  if (rc == ENOENT) {
    throw Error(ExitCode::unsupported,
                "bench plot: gnuplot is not installed (Debian: apt-get install gnuplot-nox); the tables are written");
  }
  if (rc != 0) throw Error(ExitCode::output, std::string("bench plot: cannot start gnuplot: ") + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  write_text_atomically(log, text);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || png.empty()) {
    throw Error(ExitCode::output, "bench plot: gnuplot failed (" + log.string() + "):\n" + text);
  }
  return png;
}

std::string index_page(const std::vector<BenchRow>& rows, const std::string& suite_name, const OutputFiles& files) {
  using report::escape_html;
  using report::url_path;
  std::ostringstream p;
  const std::string title = "gooch bench: " + suite_name;
  p << report::html_page_start(title)  // the report's style sheet (harness/report/report.css)
    << "<h1>" << escape_html(title) << "</h1>\n"
    << "<p>Median frame time (render, resolve, readback) against the error from the ground truth; each case's "
       "Pareto front is the line. Floors: the same mesh and target with a constant-colour shader, and a frame that "
       "only clears and reads back. Tables: <a href=\""
    << url_path(files.csv.filename().string()) << "\">bench.csv</a>, <a href=\""
    << url_path(files.json.filename().string()) << "\">bench.json</a>.</p>\n"
    << "<p><a href=\"" << url_path(files.plot.filename().string()) << "\"><img class=\"plot\" src=\""
    << url_path(files.plot.filename().string()) << "\" alt=\"frame time against error\"/></a></p>\n";
  if (!files.line_plot.empty()) {
    p << "<p>Silhouette methods (knob <code>silhouettes</code>): frame time against the line coverage error (missed "
         "plus extra line pixels against the truth's exact silhouettes, over the truth's) and mean FLIP.</p>\n"
      << "<p><a href=\"" << url_path(files.line_plot.filename().string()) << "\"><img class=\"plot\" src=\""
      << url_path(files.line_plot.filename().string()) << "\" alt=\"silhouette methods: time against error\"/></a></p>\n";
  }
  p << "<table class=\"bench\">\n<tr>";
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
      "per_vertex", "model",       "lines",      "silhouettes", "median_ms",  "min_ms", "floor_constant_ms",
      "floor_constant_min_ms", "floor_clear_ms", "shading_cost", "rms", "max", "flip_mean", "line_coverage_error",
      "line_missed", "line_extra", "pareto_rms", "pareto_flip"};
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
                         {"silhouettes", r.silhouettes},
                         {"median_ms", r.median_ms},
                         {"min_ms", r.min_ms},
                         {"floor_constant_ms", r.floor_constant_ms},
                         {"floor_constant_min_ms", r.floor_constant_min_ms},
                         {"floor_clear_ms", r.floor_clear_ms},
                         {"shading_cost", r.shading_cost()},
                         {"rms", r.rms},
                         {"max", r.max_error},
                         {"flip_mean", r.flip_mean},
                         {"line_coverage_error", or_null(r.line_coverage_error)},
                         {"line_missed", or_null(r.line_missed)},
                         {"line_extra", or_null(r.line_extra)},
                         {"pareto_rms", r.pareto_rms},
                         {"pareto_flip", r.pareto_flip}});
  }
  return j;
}

fs::path plot_script_path() {
  if (const char* env = std::getenv("GOOCH_PLOT_SCRIPT"); env && *env) return env;
  return data_file("tools/plot_bench.gp");
}

OutputFiles write_bench_outputs(const std::vector<BenchRow>& rows, const std::string& suite_name,
                                const fs::path& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error(ExitCode::output, out_dir.string() + ": cannot create: " + ec.message());
  OutputFiles files{out_dir / "bench.csv", out_dir / "bench.json", out_dir / "bench.png", out_dir / "index.html", {}};
  write_text_atomically(files.csv, to_csv(rows));
  write_text_atomically(files.json, to_json(rows, suite_name).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");

  const std::vector<std::string> cases = case_order(rows);
  const fs::path points = out_dir / "bench_points.dat", front_rms = out_dir / "bench_front_rms.dat",
                 front_flip = out_dir / "bench_front_flip.dat";
  write_text_atomically(points, points_data(rows, cases));
  write_text_atomically(front_rms, front_data(rows, cases, false));
  write_text_atomically(front_flip, front_data(rows, cases, true));
  const fs::path script = plot_script_path();
  if (!input_exists(script)) {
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
                               "; output='/dev/stdout'" +
                               "; cases=" + gnuplot_string(names) + "; ncases=" + std::to_string(cases.size()) +
                               "; title_text=" + gnuplot_string("gooch bench: " + suite_name);
  write_file_atomically(files.plot, run_gnuplot({"gnuplot", "-e", settings, script.string()},
                                                out_dir / "bench_gnuplot.log"));
  if (has_line_methods(rows)) {
    // Only the cases with silhouette rows, so each case keeps one colour.
    std::vector<std::string> line_cases;
    for (const std::string& c : cases) {
      if (std::any_of(rows.begin(), rows.end(),
                      [&](const BenchRow& r) { return r.case_name == c && r.knob == "silhouettes"; })) {
        line_cases.push_back(c);
      }
    }
    const fs::path data = out_dir / "bench_line_methods.dat";
    write_text_atomically(data, line_methods_data(rows, line_cases));
    const fs::path line_script = script.parent_path() / "plot_bench_lines.gp";
    if (!fs::exists(line_script)) {
      throw Error(ExitCode::input, "bench plot: the gnuplot script " + line_script.string() + " does not exist");
    }
    std::string line_names;
    for (const std::string& c : line_cases) line_names += (line_names.empty() ? "" : " ") + c;
    files.line_plot = out_dir / "bench_line_methods.png";
    const std::string line_settings = "points=" + gnuplot_string(data.string()) +
                                      "; output='/dev/stdout'" +
                                      "; cases=" + gnuplot_string(line_names) +
                                      "; ncases=" + std::to_string(line_cases.size()) +
                                      "; title_text=" + gnuplot_string("gooch bench: " + suite_name);
    write_file_atomically(files.line_plot, run_gnuplot({"gnuplot", "-e", line_settings, line_script.string()},
                                                       out_dir / "bench_gnuplot_lines.log"));
  }
  write_text_atomically(files.index, index_page(rows, suite_name, files));
  return files;
}

ScaleFiles write_scale_outputs(const std::vector<ScalePoint>& points, const std::string& suite_name,
                               const std::string& case_name, const fs::path& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error(ExitCode::output, out_dir.string() + ": cannot create: " + ec.message());
  ScaleFiles files{out_dir / "scale.csv", out_dir / "scale.json", out_dir / "scale.png"};
  std::string csv = "sweep,size,median_ms,min_ms\n";
  nlohmann::json j = {{"suite", suite_name}, {"case", case_name}, {"points", nlohmann::json::array()},
                      {"fits", nlohmann::json::object()}};
  for (const ScalePoint& p : points) {
    char line[160];
    std::snprintf(line, sizeof line, "%s,%.0f,%.4f,%.4f\n", p.sweep.c_str(), p.size, p.median_ms, p.min_ms);
    csv += line;
    j["points"].push_back({{"sweep", p.sweep}, {"size", p.size}, {"median_ms", p.median_ms}, {"min_ms", p.min_ms}});
  }
  const fs::path script = plot_script_path().parent_path() / "plot_scale.gp";
  if (!input_exists(script)) {
    throw Error(ExitCode::input, "bench plot: the gnuplot script " + script.string() + " does not exist");
  }
  std::string settings = "output='/dev/stdout'; title_text=" +
                         gnuplot_string("gooch bench --scale: " + suite_name + "/" + case_name);
  for (const std::string& sweep : scale_sweeps()) {
    const ScaleFit fit = fit_log_log(points, sweep);
    j["fits"][sweep] = {{"slope", std::isnan(fit.slope) ? nlohmann::json(nullptr) : nlohmann::json(fit.slope)},
                        {"intercept", std::isnan(fit.intercept) ? nlohmann::json(nullptr) : nlohmann::json(fit.intercept)}};
    std::string data;
    for (const ScalePoint& p : points) {
      if (p.sweep != sweep) continue;
      char line[128];
      std::snprintf(line, sizeof line, "%.0f %.6g %.6g\n", p.size, p.median_ms, p.min_ms);
      data += line;
    }
    const fs::path file = out_dir / ("scale_" + sweep + ".dat");
    write_text_atomically(file, data);
    char fit_text[64];
    std::snprintf(fit_text, sizeof fit_text, "%.6g %.6g", std::isnan(fit.slope) ? 0.0 : fit.slope,
                  std::isnan(fit.intercept) ? 0.0 : fit.intercept);
    settings += "; data_" + sweep + "=" + gnuplot_string(file.string()) + "; fit_" + sweep + "=" +
                gnuplot_string(fit_text);
  }
  write_text_atomically(files.csv, csv);
  write_text_atomically(files.json, j.dump(2) + "\n");
  write_file_atomically(files.plot, run_gnuplot({"gnuplot", "-e", settings, script.string()},
                                                out_dir / "scale_gnuplot.log"));
  return files;
}

}  // namespace gooch::bench
