#include "harness/stress/stress_result.h"

#include <cmath>
#include <limits>

#include "harness/core/printf_text.h"

namespace gooch::stress {

void WorstError::update(double e, double tolerance, const std::string& at) {
  update_lazy(e, tolerance, [&] { return at; });
}

StressResult make_result(std::string name, std::uint64_t evaluations, const WorstError& worst, double tolerance,
                         std::string note) {
  StressResult r;
  r.name = std::move(name);
  r.evaluations = evaluations;
  r.worst_error = worst.error;
  r.where = worst.where;
  r.tolerance = tolerance;
  r.status = worst.error <= tolerance ? Status::pass : Status::fail;
  r.note = std::move(note);
  return r;
}

std::string format_result(const StressResult& r) {
  std::string s = printf_text("%-44s %10llu evals  worst %-9.3g tol %-8.3g %s", r.name.c_str(),
                              static_cast<unsigned long long>(r.evaluations), r.worst_error, r.tolerance,
                              r.status == Status::pass ? "PASS" : r.status == Status::fail ? "FAIL" : to_string(r.status));
  if (!r.where.empty()) s += "  at " + r.where;
  if (!r.note.empty()) s += "  (" + r.note + ")";
  return s;
}

Status worst_status(const std::vector<StressResult>& results) {
  Status s = Status::pass;
  for (const StressResult& r : results) s = worst(s, r.status);
  return s;
}

}  // namespace gooch::stress
