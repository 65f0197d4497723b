#include "harness/core/paths.h"

#include "harness/core/error.h"
#include "harness/core/printf_text.h"

namespace gooch {

namespace fs = std::filesystem;

namespace {

constexpr char kEscape = '~';
constexpr const char* kHex = "0123456789ABCDEF";

bool kept(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
         c == '.';
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;  // lower case is never written, so never read
}

}  // namespace

std::string first_control_character(std::string_view s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    unsigned code = 0x110000;
    if (c < 0x20 || c == 0x7F) {
      code = c;
    } else if (c == 0xC2 && i + 1 < s.size()) {
      const unsigned char next = static_cast<unsigned char>(s[i + 1]);
      if (next >= 0x80 && next <= 0x9F) code = next;  // U+0080-U+009F in UTF-8
    }
    if (code != 0x110000) {
      return printf_text("U+%04X at byte %zu", code, i + 1);
    }
  }
  return "";
}

namespace {

fs::path resolved(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (!ec) absolute = fs::weakly_canonical(absolute, ec);
  if (ec) throw Error(ExitCode::input, path.string() + ": cannot resolve the path: " + ec.message());
  return absolute;
}

}  // namespace

std::string file_stem(std::string_view name) {
  std::string stem;
  stem.reserve(name.size());
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (kept(c) && !(i == 0 && c == '.')) {
      stem += c;
    } else {
      const unsigned char b = static_cast<unsigned char>(c);
      stem += kEscape;
      stem += kHex[b >> 4];
      stem += kHex[b & 15];
    }
  }
  return stem;
}

std::string name_of_file_stem(std::string_view stem) {
  std::string name;
  for (std::size_t i = 0; i < stem.size(); ++i) {
    if (stem[i] == kEscape) {
      if (i + 2 >= stem.size()) return "";
      const int hi = hex_value(stem[i + 1]), lo = hex_value(stem[i + 2]);
      if (hi < 0 || lo < 0) return "";
      const char c = char(hi * 16 + lo);
      if (kept(c) && !(name.empty() && c == '.')) return "";  // file_stem keeps those as they are
      name += c;
      i += 2;
    } else if (kept(stem[i]) && !(i == 0 && stem[i] == '.')) {
      name += stem[i];
    } else {
      return "";
    }
  }
  return name;
}

std::string name_problem(std::string_view name) {
  if (name.empty()) return "expected a non-empty name";
  if (const std::string c = first_control_character(name); !c.empty()) {
    return "a name must not contain control characters (" + c + ")";
  }
  const std::size_t bytes = file_stem(name).size();
  if (bytes > kMaxFileStemBytes) {
    return "too long: its file names would start with a " + std::to_string(bytes) + "-byte stem, at most " +
           std::to_string(kMaxFileStemBytes) + " (every byte outside A-Z a-z 0-9 . _ - takes 3)";
  }
  return "";
}

std::string path_problem(std::string_view path) {
  if (const std::string c = first_control_character(path); !c.empty()) {
    return "a path must not contain control characters (" + c + ")";
  }
  return "";
}

fs::path output_file(const fs::path& folder, std::string_view name, std::string_view suffix) {
  return folder / (file_stem(name) + std::string(suffix));
}

fs::path keyed_reference(const fs::path& reference, std::string_view key) {
  return reference.parent_path() /
         (reference.stem().string() + "@" + file_stem(key) + reference.extension().string());
}

bool resolves_inside(const fs::path& path, const fs::path& folder) {
  const fs::path rel = resolved(path).lexically_relative(resolved(folder));
  return !rel.empty() && *rel.begin() != "..";
}

void refuse_output_inside_suite(const fs::path& out, const fs::path& suite_dir, std::string_view command,
                                std::string_view option) {
  if (resolves_inside(out, suite_dir)) {
    throw Error(ExitCode::usage, std::string(option) + " " + out.string() + " lies inside the suite folder " +
                                     suite_dir.string() + "; " + std::string(command) +
                                     " never writes there (only bless writes references and provenance)");
  }
}

void refuse_output_over_inputs(const fs::path& out, std::string_view option, std::string_view command,
                               const std::vector<std::pair<std::string, fs::path>>& inputs) {
  const fs::path target = resolved(out);
  for (const auto& [what, input] : inputs) {
    std::error_code ec;
    if (target == resolved(input) || fs::equivalent(out, input, ec)) {
      throw Error(ExitCode::usage, std::string(option) + " " + out.string() + " is the " + what + " " +
                                       input.string() + "; " + std::string(command) +
                                       " never writes over its inputs");
    }
  }
}

void require_inside(const fs::path& path, const fs::path& folder, std::string_view who) {
  if (!resolves_inside(path, folder)) {
    throw Error(ExitCode::output, path.string() + ": " + std::string(who) + " writes only inside the suite folder " +
                                      folder.string() + ", and this path resolves outside it");
  }
}

}  // namespace gooch
