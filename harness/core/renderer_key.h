#pragma once
// Renderer keys as text, without GL: their syntax and the matching rule
// (harness/runner/renderer_key.h makes them from a context; the suite reader
// checks the keys of tolerance_for here).

#include <optional>
#include <string>
#include <vector>

namespace gooch {

// What makes `key` unusable as a stored key (a suite's tolerance_for, bless
// --for-renderer KEY), or "": empty fields, or characters outside [a-z0-9._].
std::string key_problem(const std::string& key);

// Whether the stored key `stored` matches the running key `running` ("" always
// matches); the number of fields it matched when it does.
std::optional<int> key_match(const std::string& stored, const std::string& running);

// The keys a running key can select, most specific first: "a-b-c", "a-b", "a".
std::vector<std::string> key_prefixes(const std::string& running);

}  // namespace gooch
