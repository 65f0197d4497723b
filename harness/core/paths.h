#pragma once
// The path policy, in one place: how a name from a suite becomes a file
// name, and where gooch may write.
//
// - Names (case names, [[figure]] names, the suite's name) become file names
//   through file_stem only. It is injective: distinct names never share a
//   file, so no render or report image can silently replace another's.
// - Outputs stay inside the command's output folder (--out), references and
//   their provenance inside the suite's folder: every output path is
//   output_file(folder, name, suffix), whose result cannot leave `folder`.
// - A suite's `reference` and mesh `file` paths must resolve inside the
//   suite's folder (symbolic links followed); `--read-outside-suite` lets a
//   suite read outside it, never write: bless refuses a reference outside
//   (require_inside).
// - No command writes into the suite's folder except bless, so render,
//   check, truth, figures and bench refuse an output folder that is the
//   suite's folder or lies inside it (refuse_output_inside_suite).

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gooch {

// The longest file stem a name may have, in bytes. File names are at most
// 255 bytes (NAME_MAX); the longest suffix gooch adds is
// ".provenance.json" (16), and the atomic writer's temporary adds
// "." + ".tmp-<pid>-<n>" (up to 28): 200 leaves room for both.
inline constexpr std::size_t kMaxFileStemBytes = 200;

// The file stem of a name: bytes in [A-Za-z0-9._-] are kept, every other
// byte (the escape character '~' itself included) becomes "~XX" (two
// upper-case hex digits), and so does a leading '.' ("~2E"). Why this one:
// - injective, and reversible (name_of_file_stem), because '~' always begins
//   an escape: "a b" -> "a~20b", "a_b" -> "a_b", "café" -> "caf~C3~A9",
//   "cafè" -> "caf~C3~A8", "../x" -> "~2E.~2Fx", "." -> "~2E", ".." -> "~2E.";
// - no stem is empty, hidden, ".", "..", or holds a '/' or a NUL;
// - stems are plain ASCII, so no file system's Unicode normalisation can
//   merge two of them, and '~' is unreserved in URLs (RFC 3986), so a stem
//   needs no further escaping in the HTML report's links;
// - the names people use ("sphere-gooch", "part_tone.v2") stay as they are.
// File systems that ignore letter case (macOS, Windows) would still merge
// "A" and "a": the suite parser rejects names that differ only in case.
std::string file_stem(std::string_view name);

// The inverse of file_stem; empty when `stem` is not one it makes.
std::string name_of_file_stem(std::string_view stem);

// The first control character of `s` (U+0000-U+001F, U+007F, and
// U+0080-U+009F as UTF-8) as "U+0000 at byte 3", or "" when it has none.
std::string first_control_character(std::string_view s);

// What makes `name` unusable as a name of files, or "" when nothing does:
// a control character (U+0000-U+001F, U+007F, U+0080-U+009F: a NUL once
// truncated a path so that bless overwrote the suite's mesh), or a file stem
// longer than kMaxFileStemBytes. Suite parsing reports it with file:line:column.
std::string name_problem(std::string_view name);

// What makes a path from a suite unusable, or "": a control character.
std::string path_problem(std::string_view path);

// `folder` / (file_stem(name) + suffix): the only way an output file is
// named after something in a suite. `suffix` is gooch's own (".png",
// ".reference.png", ...).
std::filesystem::path output_file(const std::filesystem::path& folder, std::string_view name, std::string_view suffix);

// A baseline kept for one renderer key (harness/runner/renderer_key.h):
// "<stem>@<file_stem(key)><extension>" beside `reference`
// ("sphere.png", "llvmpipe-128" -> "sphere@llvmpipe-128.png"). Injective
// over (reference, key): file_stem never writes '@' (it escapes it), so the
// first '@' of a default reference made by output_file ends its stem, and
// the suite reader refuses an explicit `reference` whose file name holds one.
std::filesystem::path keyed_reference(const std::filesystem::path& reference, std::string_view key);

// Whether `path` is `folder` or lies inside it once both are resolved:
// absolute, symbolic links followed as far as the path exists
// (std::filesystem::weakly_canonical). Throws gooch::Error(ExitCode::input)
// naming the path when it cannot be resolved (a symbolic link loop, a
// component that is not a folder, permission denied).
bool resolves_inside(const std::filesystem::path& path, const std::filesystem::path& folder);

// Throws gooch::Error(ExitCode::usage) when `out` is the suite's folder or
// lies inside it: "--out X lies inside the suite folder Y; render never
// writes there". `option` names where `out` came from ("--out", or "the
// default output folder").
void refuse_output_inside_suite(const std::filesystem::path& out, const std::filesystem::path& suite_dir,
                                std::string_view command, std::string_view option = "--out");

// Throws gooch::Error(ExitCode::usage) when the output file `out` (given as
// `option`) is one of `inputs` (what each is, and its path) or an earlier
// output, once resolved (symbolic links followed; hard links too, where both
// exist): "--diff X is the reference image Y; compare never writes over its
// inputs". For commands that write files the user names (compare's --diff),
// so that a slip of the shell never replaces the image being judged.
void refuse_output_over_inputs(const std::filesystem::path& out, std::string_view option, std::string_view command,
                               const std::vector<std::pair<std::string, std::filesystem::path>>& inputs);

// Throws gooch::Error(ExitCode::output) unless `path` lies inside `folder`:
// "bless writes only inside the suite folder Y, and X resolves outside it".
// Called right before a write, so that a symbolic link swapped in during the
// run is caught too (what remains is the moment between this check and the
// rename).
void require_inside(const std::filesystem::path& path, const std::filesystem::path& folder, std::string_view who);

}  // namespace gooch
