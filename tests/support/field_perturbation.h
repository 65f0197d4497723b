#pragma once
// For tests of keys made from a struct's fields (harness/core/fields.h):
// every leaf field that visit() reaches, changed one at a time. A test asks
// that each change changes the key, so a field added to visit() is covered
// without writing it into the test. Leaves: numbers and enums (+1), bools
// (flipped), strings and paths ("x" appended), glm vectors and matrices
// (first component + 1), optionals (emptied, or filled), vectors and maps
// (one more element). Structs with visit() and variants are walked into;
// pointers are left alone (they point at shared data).

#include <filesystem>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>

#include "harness/core/fields.h"

namespace gooch::testing {

namespace detail {

// Walks the leaves of `value` in visit() order; calls leaf(path, field&) for
// each (fields reached through a const visit() are members of a mutable
// object here, so changing them through const_cast is defined).
template <typename T, typename Leaf>
void walk_leaves(T& value, const std::string& path, Leaf& leaf) {
  using U = std::remove_cvref_t<T>;
  if constexpr (gooch::detail::ConstVisitable<U> || gooch::detail::MutableVisitable<U>) {
    value.visit([&](const char* name, const auto& field) {
      auto& mutable_field = const_cast<std::remove_cvref_t<decltype(field)>&>(field);
      walk_leaves(mutable_field, path.empty() ? std::string(name) : path + "." + name, leaf);
    });
  } else if constexpr (gooch::detail::IsVariant<U>::value) {
    std::visit([&](auto& alternative) { walk_leaves(alternative, path, leaf); }, value);
  } else if constexpr (std::is_pointer_v<U>) {
    // shared data: a test changes what it points at itself
  } else {
    leaf(path, value);
  }
}

template <typename U>
void perturb(U& v) {
  if constexpr (std::is_same_v<U, bool>) {
    v = !v;
  } else if constexpr (std::is_enum_v<U>) {
    v = U(std::underlying_type_t<U>(v) + 1);
  } else if constexpr (std::is_arithmetic_v<U>) {
    v = U(v + 1);
  } else if constexpr (std::is_same_v<U, std::string>) {
    v += "x";
  } else if constexpr (std::is_same_v<U, std::filesystem::path>) {
    v += "x";
  } else if constexpr (gooch::detail::IsOptional<U>::value) {
    if (v) {
      v.reset();
    } else {
      v.emplace();
    }
  } else if constexpr (gooch::detail::IsMap<U>::value) {
    v.emplace(typename U::key_type{}, typename U::mapped_type{});
    if constexpr (std::is_same_v<typename U::key_type, std::string>) v.emplace("x", typename U::mapped_type{});
  } else if constexpr (gooch::detail::IsVector<U>::value) {
    v.emplace_back();
  } else if constexpr (gooch::detail::GlmLike<U>) {
    perturb(v[0]);
  } else {
    static_assert(sizeof(U) == 0, "field_perturbation: add a way to change this type");
  }
}

}  // namespace detail

// Calls check(changed, path) once for each leaf of `value`: `changed` is a
// copy of `value` with that leaf (named by its dotted path) changed.
template <typename T>
void for_each_field_change(const T& value, const std::function<void(const T& changed, const std::string& path)>& check) {
  int leaves = 0;
  {
    T copy = value;
    auto count = [&](const std::string&, auto&) { ++leaves; };
    detail::walk_leaves(copy, "", count);
  }
  for (int k = 0; k < leaves; ++k) {
    T changed = value;
    int index = 0;
    std::string changed_path;
    auto change = [&](const std::string& path, auto& field) {
      if (index++ != k) return;
      detail::perturb(field);
      changed_path = path;
    };
    detail::walk_leaves(changed, "", change);
    check(changed, changed_path);
  }
}

}  // namespace gooch::testing
