#include "harness/core/renderer_key.h"

namespace gooch {

namespace {

bool key_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_'; }

std::vector<std::string> split_fields(const std::string& key) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : key) {
    if (c == '-') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

}  // namespace

std::string key_problem(const std::string& key) {
  if (key.empty()) return "an empty renderer key";
  for (const std::string& f : split_fields(key)) {
    if (f.empty()) return "renderer key '" + key + "' has an empty field (fields are joined by single '-')";
    for (char c : f) {
      if (!key_char(c)) {
        return "renderer key '" + key + "' holds '" + std::string(1, c) +
               "' (fields hold only a-z, 0-9, '.' and '_', joined by '-'; see gooch info)";
      }
    }
  }
  return "";
}

std::optional<int> key_match(const std::string& stored, const std::string& running) {
  if (stored.empty()) return 0;
  const std::vector<std::string> s = split_fields(stored), r = split_fields(running);
  if (s.size() > r.size()) return std::nullopt;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != r[i]) return std::nullopt;
  }
  return int(s.size());
}

std::vector<std::string> key_prefixes(const std::string& running) {
  std::vector<std::string> out;
  const std::vector<std::string> fields = split_fields(running);
  for (std::size_t n = fields.size(); n >= 1; --n) {
    std::string k;
    for (std::size_t i = 0; i < n; ++i) k += (i ? "-" : "") + fields[i];
    out.push_back(k);
  }
  return out;
}

}  // namespace gooch
