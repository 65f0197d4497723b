#pragma once
// Suite files: TOML (toml++). A suite is `name`, optional `[defaults]`, and a
// list of `[[case]]` tables; a case's keys override the defaults key by key
// (tables merge recursively). The format is documented in docs/suite-format.md.
//
// Errors are gooch::Error(ExitCode::input) of the form
//   references/paper/suite.toml:12:3: case 'sphere-gooch': samples: expected 1, 2 or 4, got 3

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "harness/suite/case_spec.h"

namespace gooch::suite {

// The longest text a suite may give a title, caption or description, in
// bytes: they are drawn on contact sheets and wrapped word by word, and a
// megabyte of title would take minutes to measure and a sheet wider than
// memory. The paper's longest is under 600.
inline constexpr std::size_t kMaxTextBytes = 4096;

struct LoadOptions {
  // `reference` and mesh `file` paths may resolve outside the suite's folder
  // (the --read-outside-suite option of the suite commands). Reading only:
  // bless never writes outside the folder.
  bool read_outside_suite = false;
};

// `path` is a suite.toml or a folder holding one; the file is read by
// read_input_file (a regular file of at most kMaxSuiteFileBytes).
Suite load_suite(const std::filesystem::path& path, const LoadOptions& options = {});
// Parses suite text; `file` names it in messages and anchors relative paths.
// Names (cases, figures, the suite) become file names through
// harness/core/paths.h: control characters, names too long for a file name,
// names that differ only in letter case and cases that share a reference are
// errors here, with file:line:column.
Suite parse_suite(const std::string& text, const std::filesystem::path& file, const LoadOptions& options = {});

// Glob selection of cases by name (`*` and `?`); an empty pattern keeps all.
// Several patterns may be given comma-separated.
std::vector<const CaseSpec*> select_cases(const Suite& suite, const std::string& pattern);
// select_cases for a command's --case option, where selecting nothing is a
// mistake: throws gooch::Error(ExitCode::usage) naming the option, the
// pattern and the suite when no case matches.
std::vector<const CaseSpec*> require_cases(const Suite& suite, const std::string& pattern);
bool glob_match(const std::string& pattern, const std::string& name);

// Deterministic share `index` (1-based) of `count` for --shard I/N: cases
// sorted by name, every count-th one.
std::vector<const CaseSpec*> shard_cases(const std::vector<const CaseSpec*>& cases, int index, int count);

}  // namespace gooch::suite
