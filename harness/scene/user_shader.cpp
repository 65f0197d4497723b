#include "harness/scene/user_shader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"

namespace gooch::scene {

namespace fs = std::filesystem;

namespace {

std::string trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

// A preprocessor directive's name and the rest of its line: "#  include <a>"
// gives ("include", "<a>"); ("", "") for a line that is not a directive.
std::pair<std::string, std::string> directive(const std::string& line) {
  std::string t = trim(line);
  if (t.empty() || t[0] != '#') return {};
  std::size_t i = 1;
  while (i < t.size() && (t[i] == ' ' || t[i] == '\t')) ++i;
  std::size_t j = i;
  while (j < t.size() && (std::isalnum(static_cast<unsigned char>(t[j])) || t[j] == '_')) ++j;
  return {t.substr(i, j - i), trim(std::string_view(t).substr(j))};
}

// The text of `rest` without a trailing // comment.
std::string strip_line_comment(const std::string& rest) {
  const auto c = rest.find("//");
  return trim(c == std::string::npos ? rest : rest.substr(0, c));
}

struct IncludeTarget {
  std::string name;
  bool angled = false;
};

// The include a directive names, or nullopt when the line is no include.
// Throws (through `fail`) for a malformed one.
template <typename Fail>
std::optional<IncludeTarget> include_target(const std::string& line, Fail&& fail) {
  auto [name, rest] = directive(line);
  if (name == "pragma") {
    std::istringstream words(rest);
    std::string first;
    words >> first;
    if (first != "include") return std::nullopt;
    rest = trim(rest.substr(rest.find("include") + 7));
    rest = strip_line_comment(rest);
    if (rest.empty()) fail("#pragma include names no file");
    if (rest[0] != '"' && rest[0] != '<') {
      // The unquoted form: one word.
      if (rest.find_first_of(" \t") != std::string::npos) fail("#pragma include " + rest + ": expected one file name");
      return IncludeTarget{rest, false};
    }
  } else if (name == "include") {
    rest = strip_line_comment(rest);
  } else {
    return std::nullopt;
  }
  if (rest.size() < 2 || (rest[0] != '"' && rest[0] != '<')) fail("malformed include: expected \"file\" or <file>");
  const char close = rest[0] == '"' ? '"' : '>';
  const auto end = rest.find(close, 1);
  if (end == std::string::npos || end == 1 || trim(rest.substr(end + 1)) != "") {
    fail("malformed include: expected \"file\" or <file>, got " + rest);
  }
  return IncludeTarget{rest.substr(1, end - 1), close == '>'};
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(begin, end - begin);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(std::move(l));
    begin = end + 1;
  }
  return lines;
}

// Whether a line starts inside a block comment, per line, given the text's
// /* */ pairs (GLSL has no string literals to hide them in).
std::vector<bool> lines_in_comment(const std::vector<std::string>& lines) {
  std::vector<bool> inside(lines.size(), false);
  bool in = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    inside[i] = in;
    const std::string& l = lines[i];
    for (std::size_t k = 0; k + 1 < l.size(); ++k) {
      if (!in && l[k] == '/' && l[k + 1] == '/') break;
      if (!in && l[k] == '/' && l[k + 1] == '*') in = true, ++k;
      else if (in && l[k] == '*' && l[k + 1] == '/') in = false, ++k;
    }
  }
  return inside;
}

bool is_blank_or_comment(const std::string& line, bool in_comment) {
  if (in_comment) return true;
  const std::string t = trim(line);
  return t.empty() || t.rfind("//", 0) == 0 || t.rfind("/*", 0) == 0;
}

// Whether a file includes itself only once: `#pragma once`, or its first two
// directives are `#ifndef X` and `#define X`.
bool included_once(const std::vector<std::string>& lines, const std::vector<bool>& in_comment) {
  std::vector<std::pair<std::string, std::string>> first;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (in_comment[i]) continue;
    auto d = directive(lines[i]);
    if (d.first == "pragma" && strip_line_comment(d.second) == "once") return true;
    if (!d.first.empty() && first.size() < 2) first.push_back(d);
  }
  const auto word = [](const std::string& rest) {
    const std::string s = strip_line_comment(rest);
    return s.substr(0, s.find_first_of(" \t"));
  };
  return first.size() == 2 && first[0].first == "ifndef" && first[1].first == "define" &&
         !word(first[0].second).empty() && word(first[0].second) == word(first[1].second);
}

class Composer {
 public:
  Composer(const IncludeOptions& options, const ShaderDefines& defines) : options_(options), defines_(defines) {}

  UserShaderSource compose(const fs::path& stage) {
    const fs::path path = fs::absolute(stage).lexically_normal();
    const std::string& text = read(path, "", 0);
    expand(path, text, 0, true);
    source_.paths = paths_;
    source_.files = names_;
    return std::move(source_);
  }

 private:
  std::string display(const fs::path& path) const {
    if (!options_.display_root.empty()) {
      const fs::path rel = path.lexically_relative(options_.display_root);
      if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
    }
    return path.string();
  }

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw Error(ExitCode::input, where + ": " + what);
  }

  // The file's bytes; `where` is the file:line that named it ("" for the stage file).
  // Each file is read once, however often it is included.
  const std::string& read(const fs::path& path, const std::string& where, int) {
    if (auto it = texts_.find(path); it != texts_.end()) return it->second;
    const std::string named = where.empty() ? display(path) : where;
    if (!options_.confine_to.empty()) {
      bool inside = false;
      try {
        inside = resolves_inside(path, options_.confine_to);
      } catch (const Error& e) {
        fail(named, e.what());
      }
      if (!inside) {
        fail(named, path.string() + " resolves outside the suite folder " + options_.confine_to.string() +
                        " (symbolic links followed); a suite reads only inside its folder unless the command is "
                        "given --read-outside-suite");
      }
    }
    try {
      return texts_.emplace(path, read_input_file(path, kMaxShaderFileBytes, "shader file")).first->second;
    } catch (const Error& e) {
      if (where.empty()) throw;
      fail(where, e.what());
    }
  }

  int number_of(const fs::path& path) {
    for (std::size_t i = 0; i < paths_.size(); ++i) {
      if (paths_[i] == path) return int(i) + 1;
    }
    paths_.push_back(path);
    names_.push_back(display(path));
    return int(paths_.size());
  }

  void line_directive(int file, long line) {
    // GLSL 3.30 and later: after `#line L S` the next line is line L. GLSL
    // 1.50 numbers it L + 1 (its spec: "after processing this directive ...
    // as if it is compiling at line number line+1"), so one less is written.
    const long value = long(file) * kUserLineBlock + line - (source_.version < 330 ? 1 : 0);
    append("#line " + std::to_string(value) + " " + std::to_string(file) + "\n");
  }

  void append(const std::string& s) {
    if (source_.text.size() + s.size() > kMaxComposedShaderBytes) {
      throw Error(ExitCode::input, names_.front() + ": composed with its includes, the shader exceeds " +
                                       describe_size(kMaxComposedShaderBytes) +
                                       " (a file included again and again without a guard?)");
    }
    source_.text += s;
  }

  fs::path resolve(const IncludeTarget& target, const fs::path& from, const std::string& where) {
    std::vector<fs::path> candidates;
    if (!target.angled) candidates.push_back(from.parent_path());
    for (const fs::path& d : options_.include_dirs) candidates.push_back(d);
    if (const std::string problem = path_problem(target.name); !problem.empty()) fail(where, problem);
    std::string looked;
    for (const fs::path& dir : candidates) {
      const fs::path p = (dir / target.name).lexically_normal();
      bool exists = false;
      try {
        exists = input_exists(p);
      } catch (const Error& e) {
        fail(where, e.what());
      }
      if (exists) return p;
      looked += (looked.empty() ? "" : ", ") + display(dir.empty() ? fs::path(".") : dir);
    }
    const std::string form = target.angled ? "<" + target.name + ">" : "\"" + target.name + "\"";
    fail(where, "include " + form + " not found (looked in: " + (looked.empty() ? "no folder" : looked) +
                    (target.angled ? "; <file> searches the include folders only" : "") + ")");
  }

  void expand(const fs::path& path, const std::string& text, int depth, bool stage) {
    const int file = number_of(path);
    const std::vector<std::string> lines = split_lines(text);
    const std::vector<bool> in_comment = lines_in_comment(lines);
    if (lines.size() >= std::size_t(kUserLineBlock)) {
      fail(names_[std::size_t(file - 1)], "more than " + std::to_string(kUserLineBlock - 1) +
                                              " lines: the #line numbering of composed shaders has no room for it");
    }
    if (!stage && included_once(lines, in_comment)) once_.push_back(path);
    std::size_t i = 0;
    if (stage) {
      // Comments and blank lines may come before #version, nothing else.
      while (i < lines.size() && is_blank_or_comment(lines[i], in_comment[i]) && directive(lines[i]).first.empty()) {
        append(lines[i] + "\n");
        ++i;
      }
      const std::string at = names_[0] + ":" + std::to_string(i + 1);
      if (i == lines.size() || directive(lines[i]).first != "version") {
        fail(at, "no #version before the first statement: GLSL 1.10 is assumed, and gooch runs #version 150 "
                 "(core) and later");
      }
      check_version(directive(lines[i]).second, at);
      source_.version_line = int(i) + 1;
      append(lines[i] + "\n");
      append(define_lines(defines_));
      ++i;
      line_directive(file, long(i) + 1);
    } else {
      line_directive(file, 1);
    }
    stack_.push_back(path);
    for (; i < lines.size(); ++i) {
      const std::string& line = lines[i];
      const std::string at = names_[std::size_t(file - 1)] + ":" + std::to_string(i + 1);
      if (in_comment[i]) {
        append(line + "\n");
        continue;
      }
      const auto d = directive(line);
      if (d.first == "version") fail(at, "#version in an included file (only the stage file has one)");
      if (d.first == "pragma" && strip_line_comment(d.second) == "once") {
        append("\n");  // gooch's directive, not GLSL's
        continue;
      }
      const std::optional<IncludeTarget> target =
          include_target(line, [&](const std::string& what) { fail(at, what); });
      if (!target) {
        append(line + "\n");
        continue;
      }
      const fs::path found = resolve(*target, path, at);
      const bool once = std::find(once_.begin(), once_.end(), found) != once_.end();
      const bool seen = std::find(paths_.begin(), paths_.end(), found) != paths_.end();
      if (once && seen) {
        append("\n");
        continue;
      }
      if (std::find(stack_.begin(), stack_.end(), found) != stack_.end()) {
        std::string chain;
        for (const fs::path& p : stack_) chain += display(p) + " -> ";
        fail(at, "include cycle: " + chain + display(found) + " (guard the file with #pragma once or #ifndef)");
      }
      if (depth + 1 > kMaxIncludeDepth) {
        fail(at, "includes nested deeper than " + std::to_string(kMaxIncludeDepth));
      }
      const std::string& included = read(found, at, depth + 1);
      expand(found, included, depth + 1, false);
      line_directive(file, long(i) + 2);
    }
    stack_.pop_back();
  }

  void check_version(const std::string& rest, const std::string& at) {
    std::istringstream words(strip_line_comment(rest));
    int number = 0;
    std::string profile, extra;
    if (!(words >> number)) fail(at, "#version " + rest + ": expected a number");
    words >> profile >> extra;
    if (profile == "es") {
      fail(at, "#version " + std::to_string(number) +
                   " es: OpenGL ES shaders are not run (a desktop core context ignores ES precision, so a pass here "
                   "would not say the shader works where it runs); gooch runs #version 150 (core) and later");
    }
    if (number < 150) {
      fail(at, "#version " + std::to_string(number) +
                   ": gooch runs #version 150 (core) and later in a core profile context; older versions are not "
                   "translated, so the file would not run unmodified");
    }
    if (profile == "compatibility") {
      fail(at, "#version " + std::to_string(number) +
                   " compatibility: gooch's context is a core profile; write core (the default)");
    }
    if (!profile.empty() && profile != "core") fail(at, "#version " + rest + ": unknown profile '" + profile + "'");
    source_.version = number;
  }

  const IncludeOptions& options_;
  const ShaderDefines& defines_;
  UserShaderSource source_;
  std::vector<fs::path> paths_;
  std::vector<std::string> names_;
  std::vector<fs::path> once_;
  std::vector<fs::path> stack_;
  std::map<fs::path, std::string> texts_;
};

}  // namespace

std::string define_name_problem(std::string_view name) {
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (name.empty()) return "a define needs a name";
  if (std::isdigit(static_cast<unsigned char>(name[0])) || !std::all_of(name.begin(), name.end(), word)) {
    return "'" + std::string(name) + "' is not a macro name: letters, digits and '_', not starting with a digit";
  }
  if (name.rfind("GL_", 0) == 0) return "'" + std::string(name) + "': names starting with GL_ are reserved to GLSL";
  if (name.find("__") != std::string_view::npos) {
    return "'" + std::string(name) + "': names holding \"__\" are reserved to GLSL and the driver";
  }
  if (name == "defined") return "'defined' is the preprocessor's operator, not a macro name";
  return "";
}

std::string define_value_problem(std::string_view value) {
  if (const auto nl = value.find_first_of("\n\r"); nl != std::string_view::npos) {
    return std::string("a value is the rest of one #define line: it may not hold a ") +
           (value[nl] == '\n' ? "newline" : "carriage return") + " (byte " + std::to_string(nl + 1) + ")";
  }
  std::string printable(value);
  std::replace(printable.begin(), printable.end(), '\t', ' ');
  if (const std::string c = first_control_character(printable); !c.empty()) {
    return "a value may not hold control characters (" + c + ")";
  }
  if (!value.empty() && value.back() == '\\') {
    return "a value may not end in '\\': it would join the next line to the #define";
  }
  // An open /* would comment out the lines after the #define, the user's
  // first lines among them.
  bool in_comment = false;
  for (std::size_t k = 0; k + 1 < value.size(); ++k) {
    if (!in_comment && value[k] == '/' && value[k + 1] == '/') break;
    if (!in_comment && value[k] == '/' && value[k + 1] == '*') in_comment = true, ++k;
    else if (in_comment && value[k] == '*' && value[k + 1] == '/') in_comment = false, ++k;
  }
  if (in_comment) return "a value may not open a /* comment it does not close";
  return "";
}

std::string define_lines(const ShaderDefines& defines) {
  std::string out;
  for (const auto& [name, value] : defines) out += "#define " + name + (value.empty() ? "" : " " + value) + "\n";
  return out;
}

UserShaderSource compose_user_shader(const fs::path& stage, const IncludeOptions& options,
                                     const ShaderDefines& defines) {
  // The suite reader checks each define where it is written; these checks
  // stand for the callers that do not (gooch shader-info -D).
  for (const auto& [name, value] : defines) {
    std::string problem = define_name_problem(name);
    if (problem.empty()) problem = define_value_problem(value);
    if (!problem.empty()) throw Error(ExitCode::input, "define " + name + ": " + problem);
  }
  return Composer(options, defines).compose(stage);
}

std::string name_user_lines(std::string_view log, const std::vector<std::string>& files) {
  // Mesa "2:20012(3): error", NVIDIA "2(20012) : error", AMD and others
  // "ERROR: 2:20012: ...": a source-string number, then the line, whose
  // block names the file too (kUserLineBlock).
  static const std::regex reference(R"(^(\s*(?:ERROR: |WARNING: )?)(\d+)([:(])(\d+))");
  std::string out;
  std::size_t begin = 0;
  while (begin <= log.size()) {
    std::size_t end = log.find('\n', begin);
    if (end == std::string_view::npos) end = log.size();
    const std::string line(log.substr(begin, end - begin));
    std::smatch m;
    bool named = false;
    if (std::regex_search(line, m, reference)) {
      const long number = std::atol(m[4].str().c_str());
      long file = number / kUserLineBlock;
      if (file < 1 || std::size_t(file) > files.size()) file = std::atol(m[2].str().c_str());
      if (file >= 1 && std::size_t(file) <= files.size()) {
        out += m[1].str() + files[std::size_t(file - 1)] + m[3].str() + std::to_string(number % kUserLineBlock) +
               m.suffix().str();
        named = true;
      }
    }
    if (!named) out += line;
    if (end < log.size()) out += '\n';
    begin = end + 1;
  }
  return out;
}

const std::vector<BuiltinInfo>& builtin_quantities() {
  using Q = BuiltinQuantity;
  static const std::vector<BuiltinInfo> table{
      {Q::model, "model", "mat4", "object to world: the case's transform"},
      {Q::view, "view", "mat4", "world to eye (the camera looks down -z)"},
      {Q::projection, "projection", "mat4", "eye to clip"},
      {Q::model_view, "model_view", "mat4", "view * model"},
      {Q::model_view_projection, "model_view_projection", "mat4", "projection * view * model"},
      {Q::normal_matrix_world, "normal_matrix_world", "mat3", "inverse transpose of model's 3x3"},
      {Q::normal_matrix_eye, "normal_matrix_eye", "mat3", "inverse transpose of model_view's 3x3"},
      {Q::eye_position_world, "eye_position_world", "vec3, vec4 (w = 1)", "the camera's position"},
      {Q::eye_position_eye, "eye_position_eye", "vec3, vec4 (w = 1)", "(0, 0, 0)"},
      {Q::light_direction_world, "light_direction_world", "vec3, vec4 (w = 0)", "unit, towards the light"},
      {Q::light_direction_eye, "light_direction_eye", "vec3, vec4 (w = 0)", "unit, towards the light, eye space"},
      {Q::light_position_world, "light_position_world", "vec3, vec4 (w = 1)",
       "the directional light placed 1e5 model radii out along its direction"},
      {Q::light_position_eye, "light_position_eye", "vec3, vec4 (w = 1)", "light_position_world in eye space"},
      {Q::viewport_size, "viewport_size", "vec2, ivec2", "width, height in pixels"},
      {Q::time, "time", "float", "0: renders are stills"},
  };
  return table;
}

const BuiltinInfo* find_builtin(std::string_view name) {
  for (const BuiltinInfo& b : builtin_quantities()) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

std::string UniformValue::describe() const {
  const auto num = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  switch (kind) {
    case Kind::number: return num(numbers.at(0));
    case Kind::integer: return num(numbers.at(0)) + " (int)";
    case Kind::boolean: return boolean ? "true" : "false";
    case Kind::builtin:
      for (const BuiltinInfo& b : builtin_quantities()) {
        if (b.quantity == builtin) return std::string(b.name);
      }
      return "?";
    case Kind::lighting_field: return "lighting." + field;
    case Kind::vector:
    case Kind::matrix: {
      std::string s = "[";
      for (std::size_t i = 0; i < numbers.size(); ++i) s += (i ? ", " : "") + num(numbers[i]);
      return s + "]";
    }
  }
  return "?";
}

std::string UserShaderSpec::describe() const {
  return vertex_source.files.empty() || fragment_source.files.empty()
             ? vertex.filename().string() + " + " + fragment.filename().string()
             : vertex_source.files.front() + " + " + fragment_source.files.front();
}

}  // namespace gooch::scene
