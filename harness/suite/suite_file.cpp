#include "harness/suite/suite_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>
#include <type_traits>

#include "harness/compare/tolerance_fields.h"
#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/core/renderer_key.h"

namespace gooch::suite {
namespace fs = std::filesystem;

namespace {

std::string position(const fs::path& file, const toml::source_region& src) {
  std::string s = file.string();
  if (src.begin.line > 0) s += ":" + std::to_string(src.begin.line) + ":" + std::to_string(src.begin.column);
  return s;
}

// Reads one TOML table with typed accessors; every key read is marked used,
// and finish() rejects the rest, naming them and the keys that were expected.
class Reader {
 public:
  Reader(const toml::table& table, const fs::path& file, std::string where)
      : table_(table), file_(file), where_(std::move(where)) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& what) const {
    const toml::source_region& src = node ? node->source() : table_.source();
    throw Error(ExitCode::input, position(file_, src) + ": " + where_ + ": " + key + ": " + what);
  }

  const toml::node* node(const std::string& key) {
    allowed_.insert(key);
    return table_.get(key);
  }

  std::optional<double> number(const std::string& key, double lo, double hi) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    double v;
    if (auto f = n->value_exact<double>()) {
      v = *f;
    } else if (auto i = n->value_exact<int64_t>()) {
      v = double(*i);
    } else {
      fail(n, key, std::string("expected a number, got ") + type_name(*n));
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(n, key, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
    }
    return v;
  }

  std::optional<int> integer(const std::string& key, int lo, int hi) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    auto i = n->value_exact<int64_t>();
    if (!i) fail(n, key, std::string("expected an integer, got ") + type_name(*n));
    if (*i < lo || *i > hi) {
      fail(n, key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                       std::to_string(*i));
    }
    return int(*i);
  }

  std::optional<bool> boolean(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    auto b = n->value_exact<bool>();
    if (!b) fail(n, key, std::string("expected true or false, got ") + type_name(*n));
    return *b;
  }

  std::optional<std::string> string(const std::string& key, const std::vector<std::string>& choices = {}) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    auto s = n->value_exact<std::string>();
    if (!s) fail(n, key, std::string("expected a string, got ") + type_name(*n));
    if (!choices.empty() && std::find(choices.begin(), choices.end(), *s) == choices.end()) {
      fail(n, key, "expected one of " + join(choices) + ", got \"" + *s + "\"");
    }
    return *s;
  }

  // A string of at most kMaxTextBytes bytes (titles, captions: drawn text).
  std::optional<std::string> text(const std::string& key) {
    std::optional<std::string> s = string(key);
    if (s && s->size() > kMaxTextBytes) {
      fail(node(key), key, "at most " + std::to_string(kMaxTextBytes) + " bytes of text, got " +
                               std::to_string(s->size()));
    }
    return s;
  }

  // Text drawn on a contact sheet (a case's caption, a figure's title and
  // caption): text() without control characters, which the sheet's font
  // cannot draw and its word wrap would not see (a tab or newline inside a
  // word, an escape sequence reaching a terminal through the report).
  std::optional<std::string> drawn_text(const std::string& key) {
    std::optional<std::string> s = text(key);
    if (s) {
      if (const std::string c = first_control_character(*s); !c.empty()) {
        fail(node(key), key, "drawn text must not contain control characters (" + c + ")");
      }
    }
    return s;
  }

  // An array of `count` numbers (or `alt_count` if nonzero) in [lo, hi].
  std::optional<std::vector<double>> numbers(const std::string& key, size_t count, double lo, double hi,
                                             size_t alt_count = 0) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    return numbers_of(n, key, count, lo, hi, alt_count);
  }

  std::vector<double> numbers_of(const toml::node* n, const std::string& key, size_t count, double lo, double hi,
                                 size_t alt_count = 0) const {
    const toml::array* a = n->as_array();
    const std::string want = alt_count ? std::to_string(count) + " or " + std::to_string(alt_count)
                                       : std::to_string(count);
    if (!a || (a->size() != count && (alt_count == 0 || a->size() != alt_count))) {
      fail(n, key, "expected an array of " + want + " numbers");
    }
    std::vector<double> out;
    for (const toml::node& e : *a) {
      double v;
      if (auto f = e.value_exact<double>()) {
        v = *f;
      } else if (auto i = e.value_exact<int64_t>()) {
        v = double(*i);
      } else {
        fail(&e, key, "expected an array of " + want + " numbers, found " + type_name(e));
      }
      if (!std::isfinite(v) || v < lo || v > hi) {
        fail(&e, key, "each element must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
      }
      out.push_back(v);
    }
    return out;
  }

  const toml::table* table(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(n, key, std::string("expected a table, got ") + type_name(*n));
    return n->as_table();
  }

  void finish() const {
    for (const auto& [k, v] : table_) {
      const std::string key(k.str());
      if (!allowed_.count(key)) {
        std::vector<std::string> keys(allowed_.begin(), allowed_.end());
        throw Error(ExitCode::input, position(file_, v.source()) + ": " + where_ + ": unknown key '" + key +
                                         "' (expected one of: " + join(keys) + ")");
      }
    }
  }

  void allow(const std::string& key) { allowed_.insert(key); }
  const fs::path& file() const { return file_; }
  const std::string& where() const { return where_; }
  const toml::table& raw() const { return table_; }

  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }
  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::table: return "a table";
      case toml::node_type::array: return "an array";
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a float";
      case toml::node_type::boolean: return "a boolean";
      default: return "a date/time";
    }
  }

 private:
  const toml::table& table_;
  const fs::path& file_;
  std::string where_;
  std::set<std::string> allowed_;
};

glm::dvec3 vec3_of(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// transform ranges. Measured on a unit sphere at 64x64 against an
// untransformed render, GL and the ground truth: scales 1e-8..1e12 render
// alike, 1e-10 does not (two decades kept on each side). The ground truth
// traces in single-precision world coordinates, so an offset t rounds points
// by about 6e-8 t: at 1e6 times the scale it lost the silhouette (GL held to
// 1e9), and 1e4 keeps that under a pixel up to about 3000 pixels across.
constexpr double kMinScale = 1e-6, kMaxScale = 1e10;
constexpr double kMaxTranslateOverScale = 1e4;
constexpr double kMaxTranslate = kMaxTranslateOverScale * kMaxScale;

// A path a suite names (a mesh `file`, a `reference`), relative to its
// folder: no control characters (a NUL would cut the path short), and it
// must resolve inside the folder, symbolic links followed, unless the
// command was given --read-outside-suite (reading only: bless checks again
// before it writes, see suite_runner.cpp).
fs::path suite_path(const Reader& r, const toml::node* n, const std::string& key, const std::string& text,
                    const fs::path& dir, const LoadOptions& options) {
  if (const std::string problem = path_problem(text); !problem.empty()) r.fail(n, key, problem);
  const fs::path path = fs::absolute(dir / text).lexically_normal();
  bool inside = false;
  try {
    inside = resolves_inside(path, dir);
  } catch (const Error& e) {
    r.fail(n, key, e.what());
  }
  if (!inside && !options.read_outside_suite) {
    r.fail(n, key, path.string() + " resolves outside the suite folder " + dir.string() +
                       " (symbolic links followed); a suite reads only inside its folder unless the command is "
                       "given --read-outside-suite");
  }
  return path;
}

// The shape a procedural name means, from the table the generators share
// (models/procedural.h); an unknown name fails at `node`, listing the names.
const models::ProceduralShape& procedural_shape(const Reader& r, const toml::node* node, const std::string& key,
                                                const std::string& name) {
  const models::ProceduralShape* shape = models::find_procedural(name);
  if (!shape) {
    std::vector<std::string> names;
    for (std::string_view n : models::procedural_names()) names.emplace_back(n);
    r.fail(node, key, "unknown procedural model '" + name + "' (expected one of " + Reader::join(names) + ")");
  }
  return *shape;
}

// An input file a suite names, checked when the suite is read so that a
// FIFO, a device, a folder or an oversized file is an error with the line
// that named it: read_input_file's checks, without reading. `required`: a
// missing file is an error too (a model file; a reference may be missing).
// The file can still be replaced before it is read; the read goes through
// read_input_file, which checks the opened file again, so what remains is
// only a later error instead of this early one.
void check_named_input(const Reader& r, const toml::node* n, const std::string& key, const fs::path& path,
                       std::uint64_t max_bytes, const char* what, bool required) {
  bool exists = false;
  try {
    exists = input_exists(path);
    if (exists) (void)check_input_file(path, max_bytes, what);
  } catch (const Error& e) {
    r.fail(n, key, e.what());
  }
  if (!exists && required) {
    r.fail(n, key, std::string("no such ") + (std::string(what) == "mesh file" ? "model file" : what) + ": " +
                       path.string());
  }
}

// Each read_* applies the keys present in one table to the case; the suite's
// [defaults] are applied first and the case's own table second, so a case
// overrides defaults key by key and every message points at the line that
// set the value.
void read_model(Reader& r, CaseSpec& c, const fs::path& dir, const LoadOptions& options) {
  const toml::node* n = r.node("model");
  if (!n) return;
  c.model = ModelSpec{};
  if (auto s = n->value_exact<std::string>()) {
    procedural_shape(r, n, "model", *s);
    c.model.procedural = *s;
    return;
  }
  if (!n->is_table()) r.fail(n, "model", "expected a procedural model name or a table {procedural = ..., file = ...}");
  Reader m(*n->as_table(), r.file(), r.where() + ": model");
  const auto procedural = m.string("procedural");
  const auto file = m.string("file");
  if (procedural.has_value() == file.has_value()) {
    m.fail(n, "model", "give exactly one of 'procedural' or 'file'");
  }
  if (file) {
    const toml::node* at = m.raw().get("file");
    c.model.file = suite_path(m, at, "file", *file, dir, options);
    check_named_input(m, at, "file", c.model.file, kMaxMeshFileBytes, "mesh file", true);
    if (auto b = m.boolean("fix_winding")) c.model.fix_winding = *b;
    if (auto s = m.string("normals", {"auto", "file", "generate"})) {
      c.model.normals = *s == "file"       ? models::NormalsPolicy::file
                        : *s == "generate" ? models::NormalsPolicy::generate
                                           : models::NormalsPolicy::automatic;
    }
    m.finish();  // a mesh file takes no tessellation and no shape options
    return;
  }
  // A procedural shape: its level and options as its table entry allows,
  // checked here rather than when the mesh is built.
  const models::ProceduralShape& shape = procedural_shape(m, m.raw().get("procedural"), "procedural", *procedural);
  c.model.procedural = *procedural;
  if (const toml::node* level = m.node("tessellation")) {
    const auto l = level->value_exact<int64_t>();
    if (!l || *l < 1 || *l > shape.max_level) {
      m.fail(level, "tessellation",
             "expected an integer in [1, " + std::to_string(shape.max_level) + "] for '" + std::string(shape.name) +
                 "' (its table in models/procedural.h), got " +
                 (l ? std::to_string(*l) : std::string(Reader::type_name(*level))));
    }
    c.model.tessellation = int(*l);
  }
  for (const auto& [k, v] : *n->as_table()) {
    const std::string key(k.str());
    if (key == "procedural" || key == "tessellation") continue;
    const models::ProceduralOption* option = models::find_option(shape, key);
    if (!option) {
      std::vector<std::string> keys{"procedural", "tessellation"};
      for (const models::ProceduralOption& o : shape.options) keys.emplace_back(o.name);
      m.fail(&v, key, "not an option of '" + std::string(shape.name) + "' (it takes: " + Reader::join(keys) + ")");
    }
    if (auto x = m.number(key, option->lo, option->hi)) c.model.options[key] = *x;
  }
  if (const std::string why = models::procedural_params_error(shape, procedural_params(c.model)); !why.empty()) {
    r.fail(n, "model", why);
  }
  m.finish();
}

// `preset = NAME` (lighting/gooch.h's cool_warm_presets) sets b, y, alpha
// and beta of a cool-to-warm model before the table's own fields, so keys
// beside it override it whatever their order in the file.
void read_cool_warm_preset(Reader& l, const toml::table& t, lighting::AnyParams& params) {
  std::vector<std::string> names;
  for (const lighting::CoolWarmPreset& p : lighting::cool_warm_presets()) names.emplace_back(p.name);
  const auto name = l.string("preset", names);
  if (!name) return;
  const lighting::CoolWarmPreset& preset = *lighting::find_cool_warm_preset(*name);
  int set = 0;
  lighting::visit_fields(params, [&](const char* field, auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
      const std::string f = field;
      if (f == "b") value = preset.b, ++set;
      if (f == "y") value = preset.y, ++set;
      if (f == "alpha") value = preset.alpha, ++set;
      if (f == "beta") value = preset.beta, ++set;
    }
  });
  if (set != 4) {
    l.fail(t.get("preset"), "preset",
           "model '" + std::string(lighting::model_name(params)) +
               "' has no cool-to-warm ends (b, y, alpha, beta); presets apply to gooch, two_light and metal");
  }
}

void read_lighting(Reader& r, CaseSpec& c) {
  const toml::table* t = r.table("lighting");
  if (!t) return;
  Reader l(*t, r.file(), r.where() + ": lighting");
  if (const auto name = l.string("model")) {
    try {
      // A different model starts from its own defaults; the same one keeps
      // what the suite's defaults set.
      if (!c.has_lighting || lighting::model_name(c.lighting) != *name) c.lighting = lighting::default_params(*name);
    } catch (const Error& e) {
      l.fail(t->get("model"), "model", e.what());
    }
    c.has_lighting = true;
  } else if (!c.has_lighting) {
    l.fail(t, "model", "missing: the lighting model's name (e.g. model = \"gooch\")");
  }
  if (auto b = l.boolean("per_vertex")) c.per_vertex = *b;
  if (auto b = l.boolean("srgb_output")) c.srgb_output = *b;
  read_cool_warm_preset(l, *t, c.lighting);
  // Each field in the range its struct declares beside it (lighting/field_range.h).
  lighting::visit_fields(c.lighting, [&](const char* field, auto& value, const lighting::FieldRange& range) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, double>) {
      if (auto v = l.number(field, range.lo, range.hi)) value = *v;
    } else if constexpr (std::is_same_v<T, bool>) {
      if (auto v = l.boolean(field)) value = *v;
    } else if constexpr (std::is_integral_v<T>) {
      const toml::node* n = t->get(field);
      if (!range.names.empty() && n && n->is_string()) {
        // A field that names its values takes the name (lighting/field_range.h).
        const std::vector<std::string> names(range.names.begin(), range.names.end());
        const auto name = l.string(field, names);
        value = T(range.lo) + T(std::find(names.begin(), names.end(), *name) - names.begin());
      } else if (auto v = l.integer(field, int(range.lo), int(range.hi))) {
        value = T(*v);
      }
    } else if constexpr (std::is_same_v<T, glm::dvec3>) {
      if (auto v = l.numbers(field, 3, range.lo, range.hi)) value = vec3_of(*v);
    } else {
      static_assert(sizeof(T) == 0, "read_lighting: add a case for this field type");
    }
  });
  l.finish();
}

void read_edges(Reader& r, CaseSpec& c) {
  const toml::node* n = r.node("edges");
  if (!n) return;
  if (auto b = n->value_exact<bool>()) {
    c.edges.silhouettes = c.edges.boundaries = c.edges.creases = *b;
    return;
  }
  if (!n->is_table()) r.fail(n, "edges", "expected true, false or a table");
  Reader e(*n->as_table(), r.file(), r.where() + ": edges");
  if (auto b = e.boolean("enabled")) c.edges.silhouettes = c.edges.boundaries = c.edges.creases = *b;
  if (auto b = e.boolean("silhouettes")) c.edges.silhouettes = *b;
  if (auto b = e.boolean("boundaries")) c.edges.boundaries = *b;
  if (auto b = e.boolean("creases")) c.edges.creases = *b;
  if (auto v = e.number("silhouette_width", 0.0, 64.0)) c.edges.silhouette_width = *v;
  if (auto v = e.number("boundary_width", 0.0, 64.0)) c.edges.boundary_width = *v;
  if (auto v = e.number("crease_width", 0.0, 64.0)) c.edges.crease_width = *v;
  if (auto v = e.number("crease_angle", 0.0, 180.0)) c.edges.crease_angle_degrees = *v;
  if (auto v = e.numbers("color", 3, 0.0, 1.0)) c.edges.color = vec3_of(*v);
  if (auto m = e.string("method", scene::silhouette_method_names())) {
    c.edges.silhouette_method = scene::parse_silhouette_method(*m);
  }
  e.finish();
}

// `shader.defines = { NAME = "value", OTHER = "" }`: the variant of the
// user's files to compile (harness/scene/user_shader.h, ShaderDefines),
// merged over the defaults' by name. Names and values are checked here, so
// a bad one is an error at its key or value, before anything is composed.
void read_shader_defines(Reader& sh, scene::UserShaderSpec& spec) {
  const toml::table* t = sh.table("defines");
  if (!t) return;
  for (const auto& [key, node] : *t) {
    const std::string name(key.str());
    const auto fail = [&](const toml::source_region& at, const std::string& what) {
      throw Error(ExitCode::input, position(sh.file(), at) + ": " + sh.where() + ": defines: " + what);
    };
    if (const std::string problem = scene::define_name_problem(name); !problem.empty()) fail(key.source(), problem);
    const auto value = node.value_exact<std::string>();
    if (!value) {
      fail(node.source(), "'" + name + "': expected a string, the macro's text (\"3\", or \"\" for a bare #define), got " +
                              Reader::type_name(node));
    }
    if (const std::string problem = scene::define_value_problem(*value); !problem.empty()) {
      fail(node.source(), "'" + name + "': " + problem);
    }
    spec.defines[name] = *value;
  }
}

// `shader = { vertex, fragment, include, attributes, output, uniforms, defines }`:
// the user's own GLSL (harness/scene/user_shader.h). Keys merge over the
// defaults' like every table, bindings by uniform name. What GL alone
// knows (the active uniforms, their types) is checked when the program is
// built, with the positions kept here (UniformBinding::where).
void read_shader(Reader& r, CaseSpec& c, const fs::path& dir, const LoadOptions& options) {
  const toml::table* t = r.table("shader");
  if (!t) return;
  Reader sh(*t, r.file(), r.where() + ": shader");
  // A case naming other stage files than the defaults' starts afresh (their
  // bindings were written for the defaults' program), as a case naming
  // another lighting model starts from that model's defaults.
  if (c.shader && (t->contains("vertex") || t->contains("fragment"))) c.shader.reset();
  if (!c.shader) c.shader.emplace();
  scene::UserShaderSpec& spec = *c.shader;
  spec.where = position(r.file(), t->source()) + ": " + r.where();
  for (const char* stage : {"vertex", "fragment"}) {
    if (auto f = sh.string(stage)) {
      const toml::node* at = t->get(stage);
      fs::path& path = std::string(stage) == "vertex" ? spec.vertex : spec.fragment;
      path = suite_path(sh, at, stage, *f, dir, options);
      check_named_input(sh, at, stage, path, scene::kMaxShaderFileBytes, "shader file", true);
    }
  }
  if (const toml::node* n = sh.node("include")) {
    const toml::array* a = n->as_array();
    if (!a) sh.fail(n, "include", "expected an array of folders (relative to the suite)");
    spec.include_dirs.clear();
    for (const toml::node& e : *a) {
      auto d = e.value_exact<std::string>();
      if (!d) sh.fail(&e, "include", "expected an array of folder names (strings)");
      const fs::path path = suite_path(sh, &e, "include", *d, dir, options);
      std::error_code ec;
      if (!fs::is_directory(path, ec)) sh.fail(&e, "include", path.string() + " is not a folder");
      spec.include_dirs.push_back(path);
    }
  }
  if (const toml::table* a = sh.table("attributes")) {
    Reader at(*a, r.file(), sh.where() + ": attributes");
    if (auto v = at.string("position")) spec.position_attribute = *v;
    if (auto v = at.string("normal")) spec.normal_attribute = *v;
    if (const toml::node* tc = at.node("texcoord")) {
      at.fail(tc, "texcoord",
              "the models have no texture coordinates (procedural shapes and imported meshes carry positions and "
              "normals only), so no attribute can receive them");
    }
    at.finish();
  }
  if (auto v = sh.string("output")) spec.output = *v;
  if (const toml::table* u = sh.table("uniforms")) {
    for (const auto& [key, node] : *u) {
      // Plain names, not the structured bindings: lambdas capture them (C++20; clang 15 refuses bindings).
      const std::string name(key.str());
      const toml::node& v = node;
      const std::string where = position(r.file(), v.source()) + ": " + r.where();
      const auto fail = [&](const std::string& what) {
        throw Error(ExitCode::input, position(r.file(), v.source()) + ": " + sh.where() + ": uniforms: '" + name +
                                         "': " + what);
      };
      scene::UniformValue value;
      if (auto str = v.value_exact<std::string>()) {
        if (str->rfind("lighting.", 0) == 0) {
          value.kind = scene::UniformValue::Kind::lighting_field;
          value.field = str->substr(9);
        } else if (const scene::BuiltinInfo* b = scene::find_builtin(*str)) {
          value.kind = scene::UniformValue::Kind::builtin;
          value.builtin = b->quantity;
        } else {
          std::string names;
          for (const scene::BuiltinInfo& q : scene::builtin_quantities()) {
            names += (names.empty() ? "" : ", ") + std::string(q.name);
          }
          fail("\"" + *str + "\" is neither a built-in quantity (" + names +
               ") nor \"lighting.<field>\"; a constant is a number, a boolean or an array");
        }
      } else if (auto b = v.value_exact<bool>()) {
        value.kind = scene::UniformValue::Kind::boolean;
        value.boolean = *b;
      } else if (auto i = v.value_exact<int64_t>()) {
        value.kind = scene::UniformValue::Kind::integer;
        value.numbers = {double(*i)};
      } else if (auto f = v.value_exact<double>()) {
        if (!std::isfinite(*f)) fail("expected a finite number");
        value.kind = scene::UniformValue::Kind::number;
        value.numbers = {*f};
      } else if (const toml::array* a = v.as_array()) {
        const bool matrix = !a->empty() && (*a)[0].is_array();
        if (matrix) {
          if (a->size() != 3 && a->size() != 4) fail("a matrix is an array of 3 or 4 columns");
          for (const toml::node& col : *a) {
            const auto values = sh.numbers_of(&col, "uniforms." + name, a->size(), -1e30, 1e30);
            value.numbers.insert(value.numbers.end(), values.begin(), values.end());
          }
          value.kind = scene::UniformValue::Kind::matrix;
        } else {
          if (a->size() < 2 || a->size() > 4) fail("a vector has 2, 3 or 4 numbers");
          value.numbers = sh.numbers_of(&v, "uniforms." + name, a->size(), -1e30, 1e30);
          value.kind = scene::UniformValue::Kind::vector;
        }
      } else {
        fail(std::string("expected a number, a boolean, an array, a built-in quantity or \"lighting.<field>\", got ") +
             Reader::type_name(v));
      }
      auto it = std::find_if(spec.uniforms.begin(), spec.uniforms.end(),
                             [&](const scene::UniformBinding& b) { return b.uniform == name; });
      scene::UniformBinding binding{name, value, where};
      if (it != spec.uniforms.end()) {
        *it = binding;
      } else {
        spec.uniforms.push_back(binding);
      }
    }
  }
  read_shader_defines(sh, spec);
  sh.finish();
}

// Every field through compare::tolerance_fields(), the list `gooch compare`'s
// options come from too, so the two cannot drift.
void read_tolerance(Reader& r, const char* key, compare::Tolerance& tol) {
  const toml::table* t = r.table(key);
  if (!t) return;
  Reader e(*t, r.file(), r.where() + ": " + key);
  using Kind = compare::ToleranceField::Kind;
  for (const compare::ToleranceField& f : compare::tolerance_fields()) {
    switch (f.kind) {
      case Kind::number:
        if (auto v = e.number(f.name, f.lo, f.hi)) f.set(tol, *v, 0);
        break;
      case Kind::integer:
        if (auto v = e.integer(f.name, int(f.lo), int(f.hi))) f.set(tol, *v, 0);
        break;
      case Kind::percentile:
        if (auto v = e.numbers(f.name, 2, 0.0, 100.0)) {
          const std::string why = f.check((*v)[0], (*v)[1]);
          if (!why.empty()) e.fail(t->get(f.name), f.name, why);
          f.set(tol, (*v)[0], (*v)[1]);
        }
        break;
    }
  }
  e.finish();
}

void apply_case_table(const toml::table& t, const fs::path& file, const fs::path& dir, const std::string& where,
                      const LoadOptions& options, CaseSpec& c) {
  Reader r(t, file, where);
  r.allow("name");
  if (auto s = r.drawn_text("caption")) c.caption = *s;
  read_model(r, c, dir, options);
  if (const toml::table* tr = r.table("transform")) {
    Reader x(*tr, file, r.where() + ": transform");
    if (auto v = x.numbers("rotate", 3, -3600.0, 3600.0)) c.transform.rotate_degrees = vec3_of(*v);
    if (auto v = x.number("scale", kMinScale, kMaxScale)) c.transform.scale = *v;
    if (auto v = x.numbers("translate", 3, -kMaxTranslate, kMaxTranslate)) c.transform.translate = vec3_of(*v);
    x.finish();
  }
  if (const toml::table* cam = r.table("camera")) {
    Reader x(*cam, file, r.where() + ": camera");
    if (auto v = x.numbers("view_direction", 3, -1e6, 1e6)) {
      c.camera.view_direction = vec3_of(*v);
      if (glm::length(c.camera.view_direction) < 1e-9) x.fail(cam->get("view_direction"), "view_direction", "must not be zero");
    }
    if (auto v = x.numbers("up", 3, -1e6, 1e6)) {
      c.camera.up = vec3_of(*v);
      if (glm::length(c.camera.up) < 1e-9) x.fail(cam->get("up"), "up", "must not be zero");
    }
    if (auto s = x.string("projection", {"perspective", "orthographic"})) c.camera.orthographic = *s == "orthographic";
    if (auto v = x.number("fov", 1.0, 170.0)) c.camera.fov_y_degrees = *v;
    if (auto v = x.number("margin", 0.5, 100.0)) c.camera.margin = *v;
    x.finish();
  }
  if (const toml::node* n = r.node("light")) {
    if (auto s = n->value_exact<std::string>(); s && *s == "paper") {
      c.light.reset();
    } else {
      const auto v = r.numbers_of(n, "light", 3, -1e6, 1e6);
      if (glm::length(vec3_of(v)) < 1e-9) r.fail(n, "light", "must not be zero (or say \"paper\")");
      c.light = glm::normalize(vec3_of(v));
    }
  }
  read_lighting(r, c);
  read_shader(r, c, dir, options);
  read_edges(r, c);
  if (const toml::node* n = r.node("resolution")) {
    if (auto i = n->value_exact<int64_t>()) {
      if (*i < 1 || *i > scene::kMaxTargetSize) {
        r.fail(n, "resolution", "expected an integer in [1, " + std::to_string(scene::kMaxTargetSize) + "], got " +
                                    std::to_string(*i));
      }
      c.width = c.height = int(*i);
    } else {
      const auto v = r.numbers_of(n, "resolution", 2, 1.0, double(scene::kMaxTargetSize));
      if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1])) r.fail(n, "resolution", "expected integers");
      c.width = int(v[0]);
      c.height = int(v[1]);
    }
  }
  if (const toml::node* n = r.node("samples")) {
    auto i = n->value_exact<int64_t>();
    if (!i || (*i != 1 && *i != 2 && *i != 4)) {
      r.fail(n, "samples", "expected 1, 2 or 4, got " + (i ? std::to_string(*i) : std::string(Reader::type_name(*n))));
    }
    c.samples = int(*i);
  }
  if (auto s = r.string("color_format", {"rgba8", "rgba16f", "rgba32f"})) c.color_format = scene::parse_color_format(*s);
  if (auto v = r.numbers("background", 3, 0.0, 1.0, 4)) {
    c.background = glm::dvec4((*v)[0], (*v)[1], (*v)[2], v->size() == 4 ? (*v)[3] : 1.0);
  }
  read_tolerance(r, "tolerance", c.tolerance);
  read_tolerance(r, "truth_tolerance", c.truth_tolerance);
  if (const toml::table* keyed = r.table("tolerance_for")) {
    // Each key's table starts from the tolerance resolved so far (the
    // defaults', then the case's) or from the same key's table of the defaults.
    Reader k(*keyed, r.file(), r.where() + ": tolerance_for");
    for (const auto& [name, node] : *keyed) {
      const std::string key(name.str());
      if (const std::string why = key_problem(key); !why.empty()) k.fail(&node, key, why);
      if (!node.is_table()) k.fail(&node, key, std::string("expected a tolerance table, got ") + Reader::type_name(node));
      compare::Tolerance tol = c.tolerance_for.count(key) ? c.tolerance_for.at(key) : c.tolerance;
      read_tolerance(k, key.c_str(), tol);
      c.tolerance_for[key] = tol;
    }
    k.finish();
  }
  if (auto s = r.string("unsupported", {"error", "skip", "reduce_samples"})) {
    c.unsupported = *s == "skip" ? UnsupportedPolicy::skip
                    : *s == "reduce_samples" ? UnsupportedPolicy::reduce_samples
                                             : UnsupportedPolicy::error;
  }
  if (const toml::table* req = r.table("requires")) {
    Reader q(*req, r.file(), r.where() + ": requires");
    if (const toml::node* n = q.node("gl")) {
      const auto v = n->value_exact<std::string>();
      int major = 0, minor = 0;
      char tail = 0;
      if (!v || std::sscanf(v->c_str(), "%d.%d%c", &major, &minor, &tail) != 2 || major < 1 || major > 9 ||
          minor < 0 || minor > 9) {
        q.fail(n, "gl", "expected a GL version as \"MAJOR.MINOR\" (e.g. \"4.5\")");
      }
      c.requires_gl.gl_major = major;
      c.requires_gl.gl_minor = minor;
    }
    if (const toml::node* n = q.node("extensions")) {
      const toml::array* a = n->as_array();
      if (!a) q.fail(n, "extensions", std::string("expected an array of extension names, got ") + Reader::type_name(*n));
      c.requires_gl.extensions.clear();
      for (const toml::node& e : *a) {
        const auto name = e.value_exact<std::string>();
        if (!name || name->rfind("GL_", 0) != 0 || name->size() > 128 ||
            name->find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") !=
                std::string::npos) {
          q.fail(&e, "extensions", "expected extension names such as \"GL_ARB_sample_shading\"");
        }
        c.requires_gl.extensions.push_back(*name);
      }
    }
    q.finish();
  }
  if (auto s = r.string("reference")) {
    if (fs::path(*s).filename().string().find('@') != std::string::npos) {
      r.fail(t.get("reference"), "reference",
             "a reference's file name may not hold '@': it separates a renderer key in keyed baselines "
             "(<stem>@<key>.png)");
    }
    c.reference = suite_path(r, t.get("reference"), "reference", *s, dir, options);
    check_named_input(r, t.get("reference"), "reference", c.reference, kMaxImageFileBytes, "reference image", false);
  }
  r.finish();
}

// A case's shader once defaults and case are merged: both stages named,
// their sources composed with their includes (errors name the user's
// file:line), every lighting.<field> binding a field of the case's model.
void complete_shader(const fs::path& file, const toml::table& t, const toml::table* defaults, const fs::path& dir,
                     const LoadOptions& options, CaseSpec& c) {
  scene::UserShaderSpec& spec = *c.shader;
  const toml::node* at = t.get("shader") ? t.get("shader") : defaults ? defaults->get("shader") : nullptr;
  const std::string here = position(file, at ? at->source() : t.source()) + ": case '" + c.name + "': shader: ";
  if (spec.vertex.empty() || spec.fragment.empty()) {
    throw Error(ExitCode::input, here + "give both 'vertex' and 'fragment' (files relative to the suite)");
  }
  scene::IncludeOptions include;
  include.include_dirs = spec.include_dirs;
  include.display_root = dir;
  if (!options.read_outside_suite) include.confine_to = dir;
  try {
    spec.vertex_source = scene::compose_user_shader(spec.vertex, include, spec.defines);
    spec.fragment_source = scene::compose_user_shader(spec.fragment, include, spec.defines);
  } catch (const Error& e) {
    throw Error(e.code(), here + e.what());
  }
  for (scene::UniformBinding& b : spec.uniforms) {
    if (b.value.kind != scene::UniformValue::Kind::lighting_field) continue;
    const std::vector<std::string> fields = lighting::field_names(c.lighting);
    if (std::find(fields.begin(), fields.end(), b.value.field) == fields.end()) {
      throw Error(ExitCode::input, b.where + ": shader.uniforms: '" + b.uniform + "': lighting." + b.value.field +
                                       " is not a field of model '" + std::string(lighting::model_name(c.lighting)) +
                                       "' (its fields: " + Reader::join(fields) + ")");
    }
  }
}

CaseSpec read_case(const toml::table* defaults, const toml::table& t, const fs::path& file, const fs::path& dir,
                   size_t index, const LoadOptions& options) {
  CaseSpec c;
  const toml::node* n = t.get("name");
  const auto name = n ? n->value_exact<std::string>() : std::nullopt;
  if (!name || name->empty()) {
    throw Error(ExitCode::input, position(file, n ? n->source() : t.source()) + ": case " +
                                     std::to_string(index + 1) + ": name: expected a non-empty string");
  }
  // The name names the case's files (harness/core/paths.h); the message
  // does not repeat a name holding control characters.
  if (const std::string problem = name_problem(*name); !problem.empty()) {
    throw Error(ExitCode::input, position(file, n->source()) + ": case " + std::to_string(index + 1) +
                                     ": name: " + problem);
  }
  c.name = *name;
  if (defaults) apply_case_table(*defaults, file, dir, "defaults (for case '" + c.name + "')", options, c);
  apply_case_table(t, file, dir, "case '" + c.name + "'", options, c);
  if (c.model.procedural.empty() && c.model.file.empty()) {
    throw Error(ExitCode::input, position(file, t.source()) + ": case '" + c.name +
                                     "': model: missing (e.g. model = \"sphere\" or model = { file = \"part.obj\" })");
  }
  if (!c.has_lighting) {
    throw Error(ExitCode::input, position(file, t.source()) + ": case '" + c.name +
                                     "': lighting: missing (e.g. lighting = { model = \"gooch\" })");
  }
  // The resource cap (scene::kMaxImageSamples) follows from the ranges above
  // (resolution at most kMaxTargetSize, samples at most 4): held at compile
  // time, so raising either range must raise the cap or check it here.
  static_assert(static_cast<long long>(scene::kMaxTargetSize) * scene::kMaxTargetSize * 4 <= scene::kMaxImageSamples,
                "resolution x samples can pass scene::kMaxImageSamples: check it when the case is read (exit 9)");
  // The transform's offset relative to its scale (see kMaxTranslateOverScale).
  const double offset = std::max({std::abs(c.transform.translate.x), std::abs(c.transform.translate.y),
                                  std::abs(c.transform.translate.z)});
  if (offset > kMaxTranslateOverScale * c.transform.scale) {
    const toml::node* at = t.get("transform") ? t.get("transform") : defaults ? defaults->get("transform") : nullptr;
    throw Error(ExitCode::input, position(file, at ? at->source() : t.source()) + ": case '" + c.name +
                                     "': transform: translate " + Reader::fmt(offset) + " is more than " +
                                     Reader::fmt(kMaxTranslateOverScale) + " times scale " +
                                     Reader::fmt(c.transform.scale) +
                                     ": the ground truth traces in single precision and would lose the model "
                                     "(move the model less, or scale it up)");
  }
  // Rules across fields hold for the merged parameters: the defaults may set
  // one field and the case another. The case's own table is named if it has one.
  if (const std::string why = lighting::cross_field_error(c.lighting); !why.empty()) {
    const toml::node* at = t.get("lighting") ? t.get("lighting") : defaults ? defaults->get("lighting") : nullptr;
    throw Error(ExitCode::input, position(file, at ? at->source() : t.source()) + ": case '" + c.name +
                                     "': lighting: " + why);
  }
  if (c.shader) complete_shader(file, t, defaults, dir, options, c);
  if (c.reference.empty()) {
    // Named after the case, so inside the folder by construction, unless a
    // symbolic link of that name leads out of it.
    // Float targets keep their values: EXR, which bless writes bit for bit.
    c.reference = output_file(dir, c.name, c.color_format == scene::ColorFormat::rgba8 ? ".png" : ".exr");
    Reader r(t, file, "case '" + c.name + "'");
    r.allow("name");
    (void)suite_path(r, n, "name", c.reference.filename().string(), dir, options);
    check_named_input(r, n, "name", c.reference, kMaxImageFileBytes, "reference image", false);
  }
  return c;
}

}  // namespace

models::ProceduralParams procedural_params(const ModelSpec& model) {
  models::ProceduralParams params;
  if (model.tessellation > 0) params.level = model.tessellation;
  const models::ProceduralShape* shape = models::find_procedural(model.procedural);
  for (const auto& [key, value] : model.options) {
    const models::ProceduralOption* option = shape ? models::find_option(*shape, key) : nullptr;
    if (!option) {
      throw Error(ExitCode::input, "model " + model.describe() + ": '" + key + "' is not an option of this shape");
    }
    params.*option->field = value;
  }
  return params;
}

const char* to_string(UnsupportedPolicy p) {
  switch (p) {
    case UnsupportedPolicy::error: return "error";
    case UnsupportedPolicy::skip: return "skip";
    case UnsupportedPolicy::reduce_samples: return "reduce_samples";
  }
  return "?";
}

std::string ModelSpec::describe() const {
  if (!file.empty()) {
    return file.string() + (fix_winding ? " (fix_winding)" : "") +
           (normals == models::NormalsPolicy::file       ? " (normals = file)"
            : normals == models::NormalsPolicy::generate ? " (normals = generate)"
                                                         : "");
  }
  std::string s = "procedural:" + procedural;
  if (tessellation) s += "(tessellation=" + std::to_string(tessellation) + ")";
  for (const auto& [k, v] : options) s += " " + k + "=" + Reader::fmt(v);
  return s;
}

glm::dmat4 TransformSpec::matrix() const {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
  m = glm::rotate(m, glm::radians(rotate_degrees.z), glm::dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotate_degrees.y), glm::dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotate_degrees.x), glm::dvec3(1, 0, 0));
  return glm::scale(m, glm::dvec3(scale));
}

std::map<std::string, std::string> CaseSpec::describe() const {
  std::map<std::string, std::string> d;
  const auto v3 = [](const glm::dvec3& v) {
    return "[" + Reader::fmt(v.x) + ", " + Reader::fmt(v.y) + ", " + Reader::fmt(v.z) + "]";
  };
  d["model"] = model.describe();
  d["transform"] = "rotate " + v3(transform.rotate_degrees) + " scale " + Reader::fmt(transform.scale) +
                   " translate " + v3(transform.translate);
  d["camera"] = std::string(camera.orthographic ? "orthographic" : "perspective") + " view " +
                v3(camera.view_direction) + " up " + v3(camera.up) + " fov " + Reader::fmt(camera.fov_y_degrees) +
                " margin " + Reader::fmt(camera.margin);
  d["light"] = light ? v3(*light) : "paper (up-right, perpendicular to the gaze)";
  d["lighting.model"] = std::string(lighting::model_name(lighting));
  std::visit(
      [&](auto params) {
        params.visit([&](const char* field, const auto& value, const lighting::FieldRange& range) {
          using T = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<T, double> || std::is_integral_v<T>) {
            const std::string_view value_name = range.name_of(double(value));
            d[std::string("lighting.") + field] =
                value_name.empty() ? Reader::fmt(double(value)) : std::string(value_name);
          } else if constexpr (std::is_same_v<T, glm::dvec3>) {
            d[std::string("lighting.") + field] = v3(value);
          } else if constexpr (std::is_same_v<T, glm::dvec2>) {
            d[std::string("lighting.") + field] = "[" + Reader::fmt(value.x) + ", " + Reader::fmt(value.y) + "]";
          }
        });
      },
      lighting);
  d["lighting.per_vertex"] = per_vertex ? "true" : "false";
  if (unsupported != UnsupportedPolicy::error) d["unsupported"] = to_string(unsupported);
  if (requires_gl.any()) {
    std::string req = requires_gl.gl_major ? "GL " + std::to_string(requires_gl.gl_major) + "." +
                                                 std::to_string(requires_gl.gl_minor)
                                           : "";
    for (const std::string& e : requires_gl.extensions) req += (req.empty() ? "" : ", ") + e;
    d["requires"] = req;
  }
  d["lighting.srgb_output"] = srgb_output ? "true" : "false";
  d["edges"] = std::string(edges.silhouettes ? "silhouettes " : "") + (edges.boundaries ? "boundaries " : "") +
               (edges.creases ? "creases " : "") + "widths " + Reader::fmt(edges.silhouette_width) + "/" +
               Reader::fmt(edges.boundary_width) + "/" + Reader::fmt(edges.crease_width) + " crease angle " +
               Reader::fmt(edges.crease_angle_degrees) + " colour " + v3(edges.color) +
               // Only when not the default, so that the cases of before keep their hashes.
               (edges.silhouette_method == scene::SilhouetteMethod::exact
                    ? ""
                    : std::string(" silhouettes by ") + scene::to_string(edges.silhouette_method));
  d["resolution"] = std::to_string(width) + "x" + std::to_string(height);
  d["samples"] = std::to_string(samples);
  d["color_format"] = scene::to_string(color_format);
  d["background"] = v3(glm::dvec3(background)) + " alpha " + Reader::fmt(background.w);
  d["tolerance"] = "threshold " + Reader::fmt(tolerance.threshold) + " max_fraction " +
                   Reader::fmt(tolerance.max_fraction) + " hard_max " + Reader::fmt(tolerance.hard_max) +
                   " shift_radius " + std::to_string(tolerance.shift_radius) +
                   (tolerance.flip_mean ? " flip_mean " + Reader::fmt(*tolerance.flip_mean) : "");
  d["reference"] = reference.filename().string();
  if (shader) {
    const auto files = [](const scene::UserShaderSource& source, const fs::path& path) {
      if (source.files.empty()) return path.string();
      std::string s;
      for (const std::string& f : source.files) s += (s.empty() ? "" : ", ") + f;
      return s;
    };
    d["shader.vertex"] = files(shader->vertex_source, shader->vertex);
    d["shader.fragment"] = files(shader->fragment_source, shader->fragment);
    d["shader.attributes"] = "position = " + shader->position_attribute + ", normal = " + shader->normal_attribute;
    d["shader.output"] = shader->output.empty() ? "(the only output)" : shader->output;
    for (const scene::UniformBinding& b : shader->uniforms) d["shader.uniforms." + b.uniform] = b.value.describe();
    // Quoted as the suite writes them, so that an empty value shows.
    for (const auto& [macro, value] : shader->defines) d["shader.defines." + macro] = "\"" + value + "\"";
  }
  return d;
}

namespace {

// Names whose file stems differ only in letter case would share files on
// file systems that ignore case: the key under which two such names meet.
std::string folded_stem(const std::string& name) {
  std::string s = file_stem(name);
  for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

Suite parse_suite(const std::string& text, const fs::path& file, const LoadOptions& options) {
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw Error(ExitCode::input, position(file, e.source()) + ": TOML syntax error: " + std::string(e.description()));
  }
  Suite suite;
  suite.file = fs::absolute(file).lexically_normal();
  suite.dir = suite.file.parent_path();
  Reader top(root, file, "suite");
  suite.name = top.string("name").value_or(suite.dir.filename().string());
  // The suite's name names the default output folders (out/check/<name>).
  if (const std::string problem = name_problem(suite.name); !problem.empty()) {
    top.fail(root.get("name"), "name", problem);
  }
  suite.description = top.text("description").value_or("");
  const toml::node* figures = top.node("figure");
  const toml::table* defaults = top.table("defaults");
  if (defaults && defaults->get("name")) {
    throw Error(ExitCode::input, position(file, defaults->get("name")->source()) +
                                     ": defaults: name: a case name cannot be a default");
  }
  const toml::node* cases = top.node("case");
  top.finish();
  if (!cases) throw Error(ExitCode::input, file.string() + ": suite: no [[case]] tables");
  const toml::array* list = cases->as_array();
  if (!list) top.fail(cases, "case", "expected [[case]] tables");
  std::set<std::string> names;
  std::map<std::string, std::string> folded;      // folded_stem -> name
  std::map<fs::path, std::string> references;     // reference -> case
  for (size_t i = 0; i < list->size(); ++i) {
    const toml::table* t = (*list)[i].as_table();
    if (!t) top.fail(&(*list)[i], "case", "expected [[case]] tables");
    CaseSpec c = read_case(defaults, *t, file, suite.dir, i, options);
    c.line = int(t->source().begin.line);
    const std::string at = position(file, t->get("name")->source()) + ": case '" + c.name + "': ";
    if (!names.insert(c.name).second) throw Error(ExitCode::input, at + "duplicate case name");
    if (const auto [it, fresh] = folded.emplace(folded_stem(c.name), c.name); !fresh) {
      throw Error(ExitCode::input, at + "name: differs from case '" + it->second +
                                       "' only in letter case; their files would be one on file systems that "
                                       "ignore case (macOS, Windows)");
    }
    if (const auto [it, fresh] = references.emplace(c.reference, c.name); !fresh) {
      throw Error(ExitCode::input, at + "reference: " + c.reference.string() + " is case '" + it->second +
                                       "''s reference too; bless would write one over the other");
    }
    suite.cases.push_back(std::move(c));
  }
  if (figures) {
    std::map<std::string, std::string> figure_stems;  // folded_stem -> name
    const toml::array* fl = figures->as_array();
    if (!fl) top.fail(figures, "figure", "expected [[figure]] tables");
    for (const toml::node& fnode : *fl) {
      const toml::table* ft = fnode.as_table();
      if (!ft) top.fail(&fnode, "figure", "expected [[figure]] tables");
      FigureSpec f;
      Reader r(*ft, file, "figure");
      f.name = r.string("name").value_or("");
      if (f.name.empty()) r.fail(ft, "name", "expected a non-empty string");
      // The name names the sheet's file (harness/core/paths.h).
      if (const std::string problem = name_problem(f.name); !problem.empty()) r.fail(ft->get("name"), "name", problem);
      if (const auto [it, fresh] = figure_stems.emplace(folded_stem(f.name), f.name); !fresh) {
        r.fail(ft->get("name"), "name",
               it->second == f.name ? "duplicate figure name '" + f.name + "'"
                                    : "'" + f.name + "' differs from figure '" + it->second +
                                          "' only in letter case; their sheets would be one file on file systems "
                                          "that ignore case");
      }
      Reader named(*ft, file, "figure '" + f.name + "'");
      named.allow("name");
      f.title = named.drawn_text("title").value_or(f.name);
      f.caption = named.drawn_text("caption").value_or("");
      f.measure = named.string("measure", {"lightness"}).value_or("");
      const toml::node* rows = named.node("rows");
      const toml::array* ra = rows ? rows->as_array() : nullptr;
      if (!ra || ra->empty()) named.fail(rows ? rows : ft, "rows", "expected an array of arrays of case names");
      for (const toml::node& row : *ra) {
        const toml::array* cells = row.as_array();
        if (!cells || cells->empty()) named.fail(&row, "rows", "expected an array of case names per row");
        std::vector<std::string> names_in_row;
        for (const toml::node& cell : *cells) {
          auto cname = cell.value_exact<std::string>();
          if (!cname) named.fail(&cell, "rows", "expected a case name (string)");
          if (!names.count(*cname)) named.fail(&cell, "rows", "no case named '" + *cname + "' in this suite");
          names_in_row.push_back(*cname);
        }
        f.rows.push_back(std::move(names_in_row));
      }
      named.finish();
      suite.figures.push_back(std::move(f));
    }
  }
  return suite;
}

const CaseSpec* Suite::find(const std::string& case_name) const {
  for (const CaseSpec& c : cases) {
    if (c.name == case_name) return &c;
  }
  return nullptr;
}

Suite load_suite(const fs::path& path, const LoadOptions& options) {
  fs::path file = path;
  std::error_code ec;
  if (fs::is_directory(file, ec)) file /= "suite.toml";
  // read_input_file: a FIFO or a device named as the suite is refused at
  // once, a symbolic link loop is an input error naming the path.
  return parse_suite(read_input_file(file, kMaxSuiteFileBytes, "suite file"), file, options);
}

bool glob_match(const std::string& pattern, const std::string& name) {
  // Iterative wildcard match with backtracking on the last '*'.
  size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p, ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++, mark = n;
    } else if (star != std::string::npos) {
      p = star + 1, n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<const CaseSpec*> select_cases(const Suite& suite, const std::string& pattern) {
  std::vector<std::string> patterns;
  std::stringstream s(pattern);
  for (std::string p; std::getline(s, p, ',');) {
    if (!p.empty()) patterns.push_back(p);
  }
  std::vector<const CaseSpec*> out;
  for (const CaseSpec& c : suite.cases) {
    bool keep = patterns.empty();
    for (const auto& p : patterns) keep = keep || glob_match(p, c.name);
    if (keep) out.push_back(&c);
  }
  return out;
}

std::vector<const CaseSpec*> require_cases(const Suite& suite, const std::string& pattern) {
  std::vector<const CaseSpec*> cases = select_cases(suite, pattern);
  if (cases.empty()) {
    throw Error(ExitCode::usage, "--case '" + pattern + "' matches no case of suite '" + suite.name + "'");
  }
  return cases;
}

std::vector<const CaseSpec*> shard_cases(const std::vector<const CaseSpec*>& cases, int index, int count) {
  if (count < 1 || index < 1 || index > count) {
    throw Error(ExitCode::usage, "--shard " + std::to_string(index) + "/" + std::to_string(count) +
                                     ": expected I/N with 1 <= I <= N");
  }
  std::vector<const CaseSpec*> sorted = cases;
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->name < b->name; });
  std::vector<const CaseSpec*> out;
  for (size_t i = size_t(index - 1); i < sorted.size(); i += size_t(count)) out.push_back(sorted[i]);
  return out;
}

}  // namespace gooch::suite
