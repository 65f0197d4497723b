#pragma once
// The documented range of a lighting parameter, declared once, beside the
// field and its default, in the struct's visit() list:
//
//   template <typename F> void visit(F&& f) {
//     field(f, "kd", kd, kUnitRange);
//     field(f, "exponent", exponent, kExponentRange);
//   }
//
// Visitors that take (name, value) see what they always saw; visitors that
// take (name, value, range) also get the range. The suite reader enforces
// the ranges when a suite is read (harness/suite/suite_file.cpp), the stress
// suite drives each field to the ends and beyond (harness/stress), and
// docs/suite-format.md lists them (a test keeps the table in step).

#include <span>
#include <string_view>
#include <type_traits>

namespace gooch::lighting {

// A closed interval [lo, hi]; a vector field holds every component in it.
// Integer fields hold whole numbers in it. Booleans carry no range. An
// integer field that picks one of a few behaviours may also name its values:
// names[i] is the value lo + i, and a suite can give either (the name is
// what the docs and the reports show).
struct FieldRange {
  double lo = 0.0, hi = 1.0;
  std::span<const std::string_view> names{};
  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
  // The name of value v, or empty when the field names none.
  std::string_view name_of(double v) const {
    if (names.empty() || !contains(v) || v != double(static_cast<long long>(v))) return {};
    const auto i = static_cast<std::size_t>(v - lo);
    return i < names.size() ? names[i] : std::string_view{};
  }
};

inline constexpr FieldRange kUnitRange{0.0, 1.0};
// Phong exponents: pow(x, 1e4) is already a point highlight; GLSL's float pow
// stays within the stress bound up to there (harness/stress).
inline constexpr FieldRange kExponentRange{0.0, 1e4};

// Calls f(name, value, range) when f takes a range, else f(name, value).
template <typename F, typename T>
void field(F& f, const char* name, T& value, const FieldRange& range) {
  if constexpr (std::is_invocable_v<F&, const char*, T&, const FieldRange&>) {
    f(name, value, range);
  } else {
    f(name, value);
  }
}

// A field without a range (booleans).
template <typename F, typename T>
void field(F& f, const char* name, T& value) {
  static_assert(std::is_same_v<T, bool> || std::is_same_v<T, const bool>, "give every numeric field its range");
  if constexpr (std::is_invocable_v<F&, const char*, T&, const FieldRange&>) {
    f(name, value, FieldRange{0.0, 1.0});
  } else {
    f(name, value);
  }
}

}  // namespace gooch::lighting
