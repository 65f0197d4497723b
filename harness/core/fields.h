#pragma once
// Structs that name their fields once, in a visit(f) member calling
// f("field", value) for every field (the lighting parameter structs, the
// suite's case specs), can be fed field by field to a hash without a second
// list of fields to keep in step: feed_fields() walks visit(), recursing into
// structs that have one, and into optionals, vectors, maps, pairs and
// variants. A cache key made this way cannot go stale when a field is added
// to visit(); the tests that pin each struct's field count against its
// visit() (structured bindings of every field) catch a field added to the
// struct but not to visit().
//
// A sink is anything with bytes(const void* data, std::size_t size).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace gooch {

namespace detail {

template <typename T>
concept ConstVisitable = requires(const T& t) { t.visit([](const char*, const auto&) {}); };
template <typename T>
concept MutableVisitable = requires(T& t) { t.visit([](const char*, auto&) {}); };

template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <typename T>
struct IsVector : std::false_type {};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type {};
template <typename T>
struct IsMap : std::false_type {};
template <typename K, typename V, typename C, typename A>
struct IsMap<std::map<K, V, C, A>> : std::true_type {};
template <typename T>
struct IsPair : std::false_type {};
template <typename A, typename B>
struct IsPair<std::pair<A, B>> : std::true_type {};
template <typename T>
struct IsVariant : std::false_type {};
template <typename... T>
struct IsVariant<std::variant<T...>> : std::true_type {};

// glm vectors and matrices: components indexed by [], length() from the type.
template <typename T>
concept GlmLike = requires(const T& t) {
  { T::length() } -> std::convertible_to<int>;
  t[0];
};

// Numbers, or glm vectors of them, whose bytes are their value with no
// padding: a vector of them can be fed as one block.
template <typename T>
concept DenseNumbers = (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) ||
                       (GlmLike<T> && std::is_trivially_copyable_v<T> &&
                        sizeof(T) == std::size_t(T::length()) * sizeof(typename T::value_type));

template <typename Sink>
void feed_text(Sink& sink, std::string_view s) {
  const std::uint64_t n = s.size();
  sink.bytes(&n, sizeof n);  // length-prefixed: ("ab","c") and ("a","bc") differ
  sink.bytes(s.data(), s.size());
}

}  // namespace detail

// Feeds `value` to `sink`: for a struct with visit(), each field's name and
// value in visit() order; a pointer feeds whether it is null and what it
// points to.
template <typename Sink, typename T>
void feed_fields(Sink& sink, const T& value) {
  using U = std::remove_cvref_t<T>;
  if constexpr (detail::ConstVisitable<U>) {
    value.visit([&](const char* name, const auto& field) {
      detail::feed_text(sink, name);
      feed_fields(sink, field);
    });
  } else if constexpr (detail::MutableVisitable<U>) {
    U copy = value;  // visit() of the lighting structs hands out references to set fields by name
    copy.visit([&](const char* name, auto& field) {
      detail::feed_text(sink, name);
      feed_fields(sink, std::as_const(field));
    });
  } else if constexpr (std::is_pointer_v<U>) {
    feed_fields(sink, value != nullptr);
    if (value) feed_fields(sink, *value);
  } else if constexpr (std::is_same_v<U, bool>) {
    const std::uint8_t b = value ? 1 : 0;
    sink.bytes(&b, 1);
  } else if constexpr (std::is_arithmetic_v<U> || std::is_enum_v<U>) {
    sink.bytes(&value, sizeof value);
  } else if constexpr (std::is_convertible_v<const U&, std::string_view>) {
    detail::feed_text(sink, std::string_view(value));
  } else if constexpr (std::is_same_v<U, std::filesystem::path>) {
    detail::feed_text(sink, value.string());
  } else if constexpr (detail::IsOptional<U>::value) {
    feed_fields(sink, value.has_value());
    if (value) feed_fields(sink, *value);
  } else if constexpr (detail::IsVector<U>::value || detail::IsMap<U>::value) {
    const std::uint64_t n = value.size();
    sink.bytes(&n, sizeof n);
    using E = typename U::value_type;
    if constexpr (detail::IsVector<U>::value && detail::DenseNumbers<E>) {
      sink.bytes(value.data(), value.size() * sizeof(E));  // a mesh's vertices in one go
    } else {
      for (const auto& element : value) feed_fields(sink, element);
    }
  } else if constexpr (detail::IsPair<U>::value) {
    feed_fields(sink, value.first);
    feed_fields(sink, value.second);
  } else if constexpr (detail::IsVariant<U>::value) {
    const std::uint64_t index = value.index();
    sink.bytes(&index, sizeof index);
    std::visit([&](const auto& alternative) { feed_fields(sink, alternative); }, value);
  } else if constexpr (detail::GlmLike<U>) {
    for (int i = 0; i < U::length(); ++i) feed_fields(sink, value[i]);
  } else {
    static_assert(sizeof(U) == 0, "feed_fields: give this type a visit() or a case here");
  }
}

// How many fields visit() lists (for the tests that pin it to the struct).
template <typename T>
int visited_field_count(const T& value) {
  int n = 0;
  if constexpr (detail::ConstVisitable<T>) {
    value.visit([&](const char*, const auto&) { ++n; });
  } else {
    T copy = value;
    copy.visit([&](const char*, auto&) { ++n; });
  }
  return n;
}

}  // namespace gooch
