#include "harness/report/profile_report.h"

#include <algorithm>

#include "harness/core/printf_text.h"

namespace gooch::report {

namespace {

std::vector<StageTime> rows(const profile::StageTotals& main, const profile::StageTotals* other) {
  std::vector<StageTime> out;
  for (std::size_t i = 0; i < profile::kStageCount; ++i) {
    const profile::Totals& m = main[i];
    const profile::Totals o = other ? (*other)[i] : profile::Totals{};
    if (m.count + m.hits + o.count + o.hits == 0) continue;
    StageTime t;
    t.stage = std::string(profile::stage_name(profile::Stage(i)));
    t.main_ms = m.ms;
    t.other_ms = o.ms;
    t.count = m.count + o.count;
    t.hits = m.hits + o.hits;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

RunProfile run_profile(const profile::Snapshot& snapshot) {
  RunProfile p;
  p.wall_ms = snapshot.wall_ms;
  p.stages = rows(snapshot.main, &snapshot.other);
  return p;
}

std::vector<StageTime> case_profile(const profile::Snapshot& snapshot, int case_index) {
  const auto it = snapshot.per_case.find(case_index);
  if (it == snapshot.per_case.end()) return {};
  // Per case the threads are not told apart: main_ms holds both.
  return rows(it->second, nullptr);
}

std::string profile_table(const RunProfile& profile, const std::vector<CaseResult>& cases, std::size_t slowest) {
  std::string t = printf_text("profile: wall %.1f ms; stages on the main thread (the critical path) and on other "
                         "threads (overlapping it)\n",
                         profile.wall_ms);
  t += printf_text("  %-22s %10s %7s %10s %7s %6s\n", "stage", "main ms", "% wall", "other ms", "count", "hits");
  double other = 0;
  for (const StageTime& s : profile.stages) {
    t += printf_text("  %-22s %10.1f %6.1f%% %10.1f %7llu %6llu\n", s.stage.c_str(), s.main_ms,
                profile.wall_ms > 0 ? 100.0 * s.main_ms / profile.wall_ms : 0.0, s.other_ms,
                static_cast<unsigned long long>(s.count), static_cast<unsigned long long>(s.hits));
    other += s.other_ms;
  }
  const double main = profile.main_ms();
  t += printf_text("  %-22s %10.1f %6.1f%% %10.1f\n", "sum", main, profile.wall_ms > 0 ? 100.0 * main / profile.wall_ms : 0.0,
              other);
  t += printf_text("  %-22s %10.1f %6.1f%%   (start-up before the clock started, and what no stage covers)\n",
              "unaccounted", profile.wall_ms - main,
              profile.wall_ms > 0 ? 100.0 * (profile.wall_ms - main) / profile.wall_ms : 0.0);
  std::vector<const CaseResult*> order;
  for (const CaseResult& c : cases) {
    if (!c.profile.empty()) order.push_back(&c);
  }
  const auto total = [](const CaseResult* c) {
    double sum = 0;
    for (const StageTime& s : c->profile) sum += s.main_ms + s.other_ms;
    return sum;
  };
  std::stable_sort(order.begin(), order.end(), [&](const CaseResult* a, const CaseResult* b) { return total(a) > total(b); });
  if (!order.empty()) {
    t += "  slowest cases (ms, all threads; largest stages):\n";
    for (std::size_t i = 0; i < std::min(slowest, order.size()); ++i) {
      std::vector<StageTime> s = order[i]->profile;
      std::stable_sort(s.begin(), s.end(), [](const StageTime& a, const StageTime& b) {
        return a.main_ms + a.other_ms > b.main_ms + b.other_ms;
      });
      std::string top;
      for (std::size_t k = 0; k < std::min<std::size_t>(3, s.size()); ++k) {
        top += printf_text("%s%s %.1f", k ? ", " : "", s[k].stage.c_str(), s[k].main_ms + s[k].other_ms);
      }
      t += printf_text("    %-32s %8.1f  (", order[i]->name.c_str(), total(order[i])) + top + ")\n";
    }
  }
  return t;
}

}  // namespace gooch::report
