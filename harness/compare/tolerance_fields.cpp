#include "harness/compare/tolerance_fields.h"

#include <cmath>

#include "harness/core/printf_text.h"

namespace gooch::compare {
namespace {

std::string fmt(double v) {
  return printf_text("%g", v);
}

}  // namespace

const std::vector<ToleranceField>& tolerance_fields() {
  using K = ToleranceField::Kind;
  static const std::vector<ToleranceField> fields = {
      {"threshold", K::number, 0, 1, "2/255", "per-channel absolute difference above which a pixel differs",
       [](Tolerance& t, double v, double) { t.threshold = v; }},
      {"max_fraction", K::number, 0, 1, "0", "fraction of pixels allowed to differ after the shift test",
       [](Tolerance& t, double v, double) { t.max_fraction = v; }},
      {"hard_max", K::number, 0, 1, "1", "a remaining pixel differing by more than this fails the case outright",
       [](Tolerance& t, double v, double) { t.hard_max = v; }},
      {"shift_radius", K::integer, 0, 8, "0",
       "position deviation: a pixel passes when a pixel within r of it in the other image matches, checked in both "
       "directions (dEQP, Filament)",
       [](Tolerance& t, double v, double) { t.shift_radius = int(v); }},
      {"warn_fraction", K::number, 0, 1, "off", "a passing case with more differing pixels than this is `warn`",
       [](Tolerance& t, double v, double) { t.warn_fraction = v; }},
      {"flip_mean", K::number, 0, 1, "off", "LDR-FLIP mean must be at most this",
       [](Tolerance& t, double v, double) { t.flip_mean = v; }},
      {"flip_percentile", K::percentile, 0, 1, "off",
       "`[p, max]`: the weighted p-th percentile of FLIP at most `max`",
       [](Tolerance& t, double p, double max) { t.flip_percentile = std::pair(p, max); }},
  };
  return fields;
}

std::string ToleranceField::option() const {
  std::string o = std::string("--") + name;
  for (char& c : o) c = c == '_' ? '-' : c;
  return o;
}

std::string ToleranceField::range_text() const {
  switch (kind) {
    case Kind::number: return "[" + fmt(lo) + ", " + fmt(hi) + "]";
    case Kind::integer: return "integer " + fmt(lo) + ".." + fmt(hi);
    case Kind::percentile: return "0 < p < 100, max in [" + fmt(lo) + ", " + fmt(hi) + "]";
  }
  return "";
}

std::string ToleranceField::check(double first, double second) const {
  switch (kind) {
    case Kind::number:
      if (!std::isfinite(first) || first < lo || first > hi) {
        return "expected a number in " + range_text() + ", got " + fmt(first);
      }
      return "";
    case Kind::integer:
      if (!std::isfinite(first) || first != std::floor(first) || first < lo || first > hi) {
        return "expected an integer in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(first);
      }
      return "";
    case Kind::percentile:
      if (!(first > 0 && first < 100) || !std::isfinite(second) || second < lo || second > hi) {
        return "expected [p, max] with " + range_text() + ", got [" + fmt(first) + ", " + fmt(second) + "]";
      }
      return "";
  }
  return "";
}

std::string tolerance_table_markdown() {
  std::string s = "| key | option | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const ToleranceField& f : tolerance_fields()) {
    s += std::string("| `") + f.name + "` | `" + f.option() + (f.kind == ToleranceField::Kind::percentile ? " P MAX" : " V") +
         "` | " + f.default_text + " | " + f.range_text() + " | " + f.meaning + " |\n";
  }
  return s;
}

}  // namespace gooch::compare
