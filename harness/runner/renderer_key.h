#pragma once
// The renderer key: a short, stable identity of what rendered an image, and
// the rule that picks a case's baseline by it (docs/suite-format.md,
// "Baselines per renderer").
//
// A key is fields joined by '-', most general first, each read from what
// the driver reports (GL_RENDERER, GL_VERSION, GL_VENDOR), nothing from the
// environment:
//   renderer  GL_RENDERER before any '(' in lower case, runs of other
//             characters as '_' ("llvmpipe", "softpipe", "nvidia_geforce_rtx_4090_pcie_sse2")
//   bits      llvmpipe only: the vector width it compiled for, from
//             GL_RENDERER ("llvmpipe (LLVM 15.0.6, 256 bits)" -> "256";
//             LP_NATIVE_VECTOR_WIDTH and GALLIUM_OVERRIDE_CPU_CAPS change it)
//   driver    "mesa22.3.6" from GL_VERSION, else the vendor's first word and
//             the version after the GL version ("nvidia535.104.05")
// e.g. "llvmpipe-256-mesa22.3.6", "llvmpipe-128-mesa22.3.6",
// "softpipe-mesa22.3.6". Field values hold only [a-z0-9._], so the key is
// its own file name (file_stem keeps it as it is).
//
// The CPU features llvmpipe compiled for are not a field: no GL query
// reports them, so GALLIUM_OVERRIDE_CPU_CAPS=sse2 and =sse4.1 make the same
// key (llvmpipe-128-...) and are one renderer as far as baselines go (the
// provenance files record the CPU's SIMD flags beside the key).
//
// A stored key matches the running one when its fields are the first fields
// of the running key, whole fields only ("llvmpipe-128" matches
// "llvmpipe-128-mesa22.3.6", "llvmpipe-12" matches nothing); among the
// matching ones the longest (the exact key first) is the most specific. No
// key (the default baseline) matches every renderer and comes last.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/compare/image_compare.h"
#include "harness/core/renderer_key.h"
#include "harness/gl/context.h"

namespace gooch::runner {

struct RendererKey {
  // (name, value), most general first: renderer, [bits,] driver.
  std::vector<std::pair<std::string, std::string>> fields;
  std::string text() const;  // the values joined by '-'
  bool operator==(const RendererKey&) const = default;
};

RendererKey renderer_key(const gl::ContextInfo& info);

// A case's baseline: the file and the key it is kept for ("" for the default).
struct Baseline {
  std::filesystem::path path;
  std::string key;
  std::string describe() const;  // "sphere@llvmpipe-128.png (renderer key llvmpipe-128)"
};

// The most specific baseline of `reference` that exists for `running`: a
// keyed file (keyed_reference in paths.h) for the longest matching prefix,
// else the default `reference` itself (whether or not it exists).
Baseline select_baseline(const std::filesystem::path& reference, const std::string& running);

// The keyed tolerance of the longest key in `keyed` that matches `running`,
// with that key; nullopt when none does.
std::optional<std::pair<std::string, compare::Tolerance>> select_tolerance(
    const std::map<std::string, compare::Tolerance>& keyed, const std::string& running);

}  // namespace gooch::runner
