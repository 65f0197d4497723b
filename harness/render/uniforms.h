#pragma once
// Sets a lighting model's parameters as GLSL uniforms `<block>.<field>`,
// walking the struct's visit() list, so the names on both sides are the same
// by construction.

#include <algorithm>
#include <glm/glm.hpp>
#include <span>
#include <string_view>
#include <string>
#include <type_traits>

#include "harness/render/program.h"

namespace gooch::render {

// Sets every field but those in `skip` (fields the GLSL twin does not read).
template <typename Params>
void set_params(const Program& program, const std::string& block, Params params,
                std::span<const std::string_view> skip = {}) {
  params.visit([&](const char* name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if (std::find(skip.begin(), skip.end(), std::string_view(name)) != skip.end()) return;
    const std::string u = block + "." + name;
    if constexpr (std::is_same_v<T, double>) {
      program.set(u, float(value));
    } else if constexpr (std::is_same_v<T, bool>) {
      program.set(u, value);
    } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
      program.set(u, int(value));
    } else if constexpr (std::is_same_v<T, glm::dvec3>) {
      program.set(u, glm::vec3(value));
    } else if constexpr (std::is_same_v<T, glm::dvec2>) {
      program.set(u, glm::vec2(value));
    } else {
      static_assert(sizeof(T) == 0, "set_params: add a case for this field type");
    }
  });
}

}  // namespace gooch::render
