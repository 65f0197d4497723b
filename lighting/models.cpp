#include "lighting/models.h"

#include <array>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>

#include "harness/core/error.h"

namespace gooch::lighting {

namespace {

constexpr std::array<ModelInfo, std::variant_size_v<AnyParams>> kModels{{
    {"phong", "lighting/phong.glsl", "phong"},
    {"lambert", "lighting/lambert.glsl", "lambert"},
    {"solid_highlights", "lighting/solid_highlights.glsl", "solid_highlights"},
    {"restricted_phong", "lighting/restricted_phong.glsl", "restricted_phong"},
    {"tone", "lighting/tone.glsl", "tone"},
    {"scaled_color", "lighting/scaled_color.glsl", "scaled_color"},
    {"gooch", "lighting/gooch.glsl", "gooch"},
    {"two_light", "lighting/two_light.glsl", "two_light"},
    {"metal", "lighting/metal.glsl", "metal"},
    {"phong_metal", "lighting/phong_metal.glsl", "phong_metal"},
}};

template <size_t... I>
AnyParams make_alternative(size_t index, std::index_sequence<I...>) {
  AnyParams result;
  ((index == I ? (result = std::variant_alternative_t<I, AnyParams>{}, 0) : 0), ...);
  return result;
}

}  // namespace

std::span<const ModelInfo> model_list() { return kModels; }

const ModelInfo& model_info(const AnyParams& params) { return kModels[params.index()]; }

std::string_view model_name(const AnyParams& params) { return model_info(params).name; }

AnyParams default_params(std::string_view model) {
  for (size_t i = 0; i < kModels.size(); ++i) {
    if (kModels[i].name == model) return make_alternative(i, std::make_index_sequence<kModels.size()>{});
  }
  std::string valid;
  for (const ModelInfo& m : kModels) valid += (valid.empty() ? "" : ", ") + std::string(m.name);
  throw Error(ExitCode::input, "unknown lighting model '" + std::string(model) + "': expected one of " + valid);
}

Color shade(const AnyParams& params, const Vec3& n, const Vec3& l, const Vec3& v) {
  return std::visit(
      [&](const auto& p) -> Color {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, PhongParams>) return phong(p, n, l, v);
        if constexpr (std::is_same_v<P, LambertParams>) return lambert(p, n, l, v);
        if constexpr (std::is_same_v<P, SolidHighlightsParams>) return solid_highlights(p, n, l, v);
        if constexpr (std::is_same_v<P, RestrictedPhongParams>) return restricted_phong(p, n, l, v);
        if constexpr (std::is_same_v<P, ToneParams>) return tone(p, n, l, v);
        if constexpr (std::is_same_v<P, ScaledColorParams>) return scaled_color(p, n, l, v);
        if constexpr (std::is_same_v<P, GoochParams>) return gooch(p, n, l, v);
        if constexpr (std::is_same_v<P, TwoLightParams>) return two_light(p, n, l, v);
        if constexpr (std::is_same_v<P, MetalParams>) return metal(p, n, l, v);
        if constexpr (std::is_same_v<P, PhongMetalParams>) return phong_metal(p, n, l, v);
      },
      params);
}

ModelNeeds model_needs(const AnyParams& params) {
  ModelNeeds needs;
  std::visit(
      [&](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (requires { p.ks; }) needs.highlights = p.ks > 0.0;
        if constexpr (std::is_same_v<P, TwoLightParams>) {
          needs.highlight_pass = needs.highlights;
          needs.per_vertex = p.per_vertex;
        }
        if constexpr (std::is_same_v<P, MetalParams>) needs.stripe_table = true;
      },
      params);
  return needs;
}

std::span<const std::string_view> cpu_only_fields(const AnyParams& params) {
  return std::visit(
      [](const auto& p) -> std::span<const std::string_view> {
        if constexpr (requires { std::decay_t<decltype(p)>::cpu_only_fields; }) {
          return std::decay_t<decltype(p)>::cpu_only_fields;
        } else {
          return {};
        }
      },
      params);
}

std::vector<std::string> field_names(const AnyParams& params) {
  std::vector<std::string> names;
  AnyParams copy = params;
  visit_fields(copy, [&](const char* name, auto&) { names.emplace_back(name); });
  return names;
}

namespace {

std::string number_text(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::ostringstream s;
  s << v;
  return s.str();
}

template <typename T>
std::string range_text(const FieldRange& r) {
  if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else if constexpr (std::is_integral_v<T>) {
    if (!r.names.empty()) {
      std::string names;
      for (size_t i = 0; i < r.names.size(); ++i) {
        names += (i == 0 ? "" : i + 1 == r.names.size() ? " or " : ", ") + ("`\"" + std::string(r.names[i]) + "\"`");
      }
      return names + " (or " + number_text(r.lo) + ".." + number_text(r.hi) + ")";
    }
    return "integer " + number_text(r.lo) + ".." + number_text(r.hi);
  } else if constexpr (std::is_same_v<T, Vec3>) {
    return "each in [" + number_text(r.lo) + ", " + number_text(r.hi) + "]";
  } else {
    return "[" + number_text(r.lo) + ", " + number_text(r.hi) + "]";
  }
}

template <typename T>
std::string value_text(const T& v, [[maybe_unused]] const FieldRange& r) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_same_v<T, Vec3>) {
    return "[" + number_text(v.x) + ", " + number_text(v.y) + ", " + number_text(v.z) + "]";
  } else {
    const std::string_view name = r.name_of(double(v));
    return name.empty() ? number_text(double(v)) : "`\"" + std::string(name) + "\"`";
  }
}

}  // namespace

std::string cross_field_error(const AnyParams& params) {
  return std::visit(
      [](const auto& p) -> std::string {
        if constexpr (requires { p.cross_field_error(); }) {
          return p.cross_field_error();
        } else {
          return "";
        }
      },
      params);
}

std::string parameter_table_markdown() {
  std::string table = "| model | field | default | range |\n|---|---|---|---|\n";
  std::string rules;
  for (const ModelInfo& m : kModels) {
    AnyParams p = default_params(m.name);
    bool first = true;
    visit_fields(p, [&](const char* name, const auto& value, const FieldRange& range) {
      using T = std::decay_t<decltype(value)>;
      table += "| " + (first ? "`" + std::string(m.name) + "`" : std::string()) + " | `" + name + "` | " +
               value_text(value, range) + " | " + range_text<T>(range) + " |\n";
      first = false;
    });
    std::visit(
        [&](const auto& params) {
          if constexpr (requires { params.cross_field_rule; }) {
            rules += "- `" + std::string(m.name) + "`: " + params.cross_field_rule + "\n";
          }
        },
        p);
  }
  return table + "\nRules across fields:\n\n" + rules;
}

}  // namespace gooch::lighting
