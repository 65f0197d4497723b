#include "harness/render/shader_source.h"

#include <cstdlib>
#include <set>
#include <sstream>

#include "harness/core/error.h"
#include "harness/scene/user_shader.h"

namespace gooch::render {

std::string_view embedded_shader(std::string_view path) {
  return embedded_shader_table()[std::size_t(shader_file_number(path)) - 1].text;
}

int shader_file_number(std::string_view path) {
  const std::span<const EmbeddedShader> table = embedded_shader_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].path == path) return int(i) + 1;
  }
  throw Error(ExitCode::internal, "shader '" + std::string(path) + "' is not embedded in this binary");
}

std::string_view shader_file_path(int number) {
  const std::span<const EmbeddedShader> table = embedded_shader_table();
  if (number < 1 || std::size_t(number) > table.size()) return {};
  return table[std::size_t(number) - 1].path;
}

std::string name_shader_files(std::string_view log) {
  // One reader of driver logs for gooch's shaders and users' alike
  // (harness/scene/user_shader.h): the embedded table's paths are the
  // source strings, numbered from 1 in the same blocks of lines.
  static const std::vector<std::string> files = [] {
    std::vector<std::string> paths;
    for (const EmbeddedShader& s : embedded_shader_table()) paths.emplace_back(s.path);
    return paths;
  }();
  return scene::name_user_lines(log, files);
}

namespace {

// `#line` for line `line` of embedded file `file`: both in the source-string
// number and in the line's block.
std::string shader_line_directive(int file, int line) {
  return "#line " + std::to_string(long(file) * kShaderLineBlock + line) + " " + std::to_string(file) + "\n";
}

void expand(std::string_view path, const std::map<std::string, std::string>& aliases, std::set<std::string>& seen,
            std::string& out, int depth) {
  if (depth > 16) throw Error(ExitCode::internal, "shader include depth exceeds 16 at " + std::string(path));
  if (!seen.insert(std::string(path)).second) return;
  const int file = shader_file_number(path);
  std::istringstream in{std::string(embedded_shader(path))};
  std::string line;
  int number = 0;
  // GLSL 3.30 and later: after `#line L S` the next line is line L of
  // source string S. The stage file's own first line (#version) stays the
  // first line of the text, so its numbering starts after it (compose_shader).
  if (depth > 0) out += shader_line_directive(file, 1);
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
      const auto a = line.find('"', first);
      const auto b = a == std::string::npos ? a : line.find('"', a + 1);
      if (b == std::string::npos) {
        throw Error(ExitCode::internal, std::string(path) + ":" + std::to_string(number) + ": malformed #include");
      }
      std::string target = line.substr(a + 1, b - a - 1);
      if (auto alias = aliases.find(target); alias != aliases.end()) target = alias->second;
      if (find_embedded(embedded_shader_table(), target).empty()) {
        throw Error(ExitCode::internal, std::string(path) + ":" + std::to_string(number) + ": #include \"" + target +
                                            "\" is not an embedded shader");
      }
      expand(target, aliases, seen, out, depth + 1);
      out += shader_line_directive(file, number + 1);
      continue;
    }
    if (number >= kShaderLineBlock) {
      throw Error(ExitCode::internal, std::string(path) + " has more than " + std::to_string(kShaderLineBlock - 1) +
                                          " lines: the #line numbering of composed shaders has no room for it");
    }
    out += line;
    out += '\n';
  }
}

}  // namespace

std::string compose_shader(std::string_view path, const std::vector<std::string>& defines,
                           const std::map<std::string, std::string>& aliases) {
  std::set<std::string> seen;
  std::string body;
  expand(path, aliases, seen, body, 0);
  if (body.rfind("#version", 0) != 0) {
    throw Error(ExitCode::internal, std::string(path) + ": a stage file must start with #version");
  }
  const auto eol = body.find('\n');
  std::string out = body.substr(0, eol + 1);
  for (const std::string& d : defines) out += "#define " + d + "\n";
  out += shader_line_directive(shader_file_number(path), 2);
  out += body.substr(eol + 1);
  return out;
}

}  // namespace gooch::render
