#pragma once
// The files of `gooch bench` in its output folder: bench.csv and bench.json
// (one row a configuration), the plot of time against error with each case's
// Pareto front (bench.png, drawn by gnuplot from tools/plot_bench.gp and the
// data files bench_points.dat / bench_front_rms.dat / bench_front_flip.dat),
// and index.html linking the plot and the tables. With rows of the
// `silhouettes` knob, a second plot of the silhouette methods' time against
// their line coverage error and FLIP (bench_line_methods.png, from
// tools/plot_bench_lines.gp and bench_line_methods.dat).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/bench/bench.h"
#include "harness/bench/bench_scale.h"

namespace gooch::bench {

struct CostError {
  double cost = 0, error = 0;
};

// Indices of the points no other point dominates (another point dominates
// when it is no worse in both and better in one; of exact duplicates the
// first is kept), sorted by cost ascending. Points with a NaN are never on
// the front.
std::vector<std::size_t> pareto_front(const std::vector<CostError>& points);

// Sets BenchRow::pareto_rms and pareto_flip, per case.
void mark_pareto_fronts(std::vector<BenchRow>& rows);

// The column names of bench.csv, in order (also the keys of bench.json's rows).
const std::vector<std::string>& csv_columns();
std::string to_csv(const std::vector<BenchRow>& rows);
nlohmann::json to_json(const std::vector<BenchRow>& rows, const std::string& suite_name);

struct OutputFiles {
  std::filesystem::path csv, json, plot, index;
  // bench_line_methods.png (tools/plot_bench_lines.gp): written when rows of
  // the `silhouettes` knob exist, else empty.
  std::filesystem::path line_plot;
};

// Writes every file into `out_dir` (created). Throws gooch::Error:
// ExitCode::output when a file cannot be written or gnuplot fails,
// ExitCode::unsupported naming gnuplot (Debian: gnuplot-nox) when it is not installed.
OutputFiles write_bench_outputs(const std::vector<BenchRow>& rows, const std::string& suite_name,
                                const std::filesystem::path& out_dir);

// gooch bench --scale: scale.csv (sweep, size, median_ms, min_ms), scale.json
// (the points and each sweep's fitted slope), scale.png (log-log, one panel a
// sweep, drawn by gnuplot from tools/plot_scale.gp beside plot_bench.gp and
// the data files scale_<sweep>.dat). Throws as write_bench_outputs.
struct ScaleFiles {
  std::filesystem::path csv, json, plot;
};
ScaleFiles write_scale_outputs(const std::vector<ScalePoint>& points, const std::string& suite_name,
                               const std::string& case_name, const std::filesystem::path& out_dir);

// tools/plot_bench.gp where data_file finds it (harness/core/data_files.h;
// GOOCH_PLOT_SCRIPT overrides it).
std::filesystem::path plot_script_path();

}  // namespace gooch::bench
