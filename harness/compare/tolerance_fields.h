#pragma once
// The fields of a Tolerance, declared once: their names, ranges, defaults and
// meanings. Everything that reads a tolerance goes through this list, so the
// ways of giving one cannot drift apart:
// - a suite's `tolerance` and `truth_tolerance` tables (harness/suite/suite_file.cpp),
// - `gooch compare`'s options, one a field: --threshold, --max-fraction, ...
//   (the suite's name, with '-' for '_'; the suite's spelling is accepted too),
// - the table in docs/suite-format.md (tolerance_table_markdown; a test keeps
//   the two equal).

#include <string>
#include <vector>

#include "harness/compare/image_compare.h"

namespace gooch::compare {

struct ToleranceField {
  enum class Kind {
    number,      // a real number in [lo, hi]
    integer,     // a whole number in [lo, hi]
    percentile,  // [p, max]: 0 < p < 100, max in [lo, hi]
  };
  const char* name;          // the suite's key: "threshold", "max_fraction", ...
  Kind kind;
  double lo, hi;
  const char* default_text;  // as the suite format documents it: "2/255", "off"
  const char* meaning;
  // Sets the field (`second` only for a percentile's max).
  void (*set)(Tolerance& t, double first, double second);

  // "--max-fraction"
  std::string option() const;
  // "[0, 1]", "integer 0..8", "0 < p < 100, max in [0, 1]"
  std::string range_text() const;
  // "" when (first, second) is in the field's range, else what was expected:
  // "expected a number in [0, 1], got 1.5".
  std::string check(double first, double second = 0) const;
};

// In the order of the suite format's table.
const std::vector<ToleranceField>& tolerance_fields();

// The table of docs/suite-format.md's "Tolerance" section.
std::string tolerance_table_markdown();

}  // namespace gooch::compare
