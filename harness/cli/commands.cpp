#include "harness/cli/commands.h"

#include <charconv>
#include <limits>

#include "harness/core/error.h"
#include "harness/core/paths.h"

namespace gooch::cli {

namespace {

// Digits only (std::from_chars takes a leading '-' for signed types and
// nothing else; for unsigned ones not even that), all of the text, no overflow.
std::optional<std::uint64_t> decimal(const std::string& text) {
  std::uint64_t v = 0;
  if (text.empty() || text.front() < '0' || text.front() > '9') return std::nullopt;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string in_quotes(const std::string& text) { return "'" + text + "'"; }

constexpr std::uint64_t kIntMax = std::uint64_t(std::numeric_limits<int>::max());

}  // namespace

CLI::Validator whole_number(std::uint64_t lo, std::uint64_t hi) {
  const std::string want = "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, want](std::string& text) -> std::string {
        const auto v = decimal(text);
        if (!v || *v < lo || *v > hi) return "expected " + want + ", got " + in_quotes(text);
        return "";
      },
      want);
}

CLI::Validator power_of_two(std::uint64_t lo, std::uint64_t hi) {
  const std::string want = "a power of two in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, want](std::string& text) -> std::string {
        const auto v = decimal(text);
        if (!v || *v < lo || *v > hi || (*v & (*v - 1)) != 0) return "expected " + want + ", got " + in_quotes(text);
        return "";
      },
      want);
}

CLI::Validator perfect_square(const char* zero_meaning) {
  const std::string want = std::string("a perfect square n*n (1, 4, 9, 16, ...)") +
                           (zero_meaning ? std::string(" or 0 (") + zero_meaning + ")" : std::string());
  const bool zero = zero_meaning != nullptr;
  return CLI::Validator(
      [zero, want](std::string& text) -> std::string {
        const auto v = decimal(text);
        if (v && *v == 0 && zero) return "";
        bool square = false;
        if (v && *v >= 1 && *v <= kIntMax) {
          std::uint64_t n = 1;
          while (n * n < *v) ++n;
          square = n * n == *v;
        }
        if (!square) return "expected " + want + ", got " + in_quotes(text);
        return "";
      },
      want);
}

std::optional<Shard> parse_shard(const std::string& text, std::string* why) {
  const auto slash = text.find('/');
  const auto fail = [&]() -> std::optional<Shard> {
    if (why) *why = "expected I/N, whole numbers with 1 <= I <= N <= " + std::to_string(kIntMax) + " (e.g. 2/4), got " +
                    in_quotes(text);
    return std::nullopt;
  };
  if (slash == std::string::npos) return fail();
  const auto i = decimal(text.substr(0, slash)), n = decimal(text.substr(slash + 1));
  if (!i || !n || *i < 1 || *n < 1 || *i > *n || *n > kIntMax) return fail();
  return Shard{int(*i), int(*n)};
}

CLI::Validator shard_spec() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::string why;
        if (text == "auto") return "";
        return parse_shard(text, &why) ? "" : why + ", or auto (from the CI's parallelism)";
      },
      "I/N|auto");
}

void add_context_options(CLI::App& app, gl::ContextOptions& options) {
  app.add_option("--backend", options.backend, "GL context backend")
      ->check(CLI::IsMember({"auto", "egl", "egl-device", "egl-surfaceless", "osmesa"}))
      ->capture_default_str()
      ->group("GL context");
  app.add_option("--device", options.device,
                 "EGL device: auto (hardware first, else Mesa's software device), software, or an index")
      ->capture_default_str()
      ->group("GL context");
  app.add_flag("--gl-debug", options.debug, "debug context; print KHR_debug messages")->group("GL context");
}

void add_read_outside_suite_option(CLI::App& app, suite::LoadOptions& options) {
  app.add_flag("--read-outside-suite", options.read_outside_suite,
               "let the suite's reference and mesh paths lie outside its folder (reading only: bless still "
               "writes only inside it)");
}

std::filesystem::path output_folder(const suite::Suite& s, const std::string& out, const char* command) {
  const std::filesystem::path folder =
      out.empty() ? std::filesystem::path("out") / command / file_stem(s.name) : std::filesystem::path(out);
  refuse_output_inside_suite(folder, s.dir, command, out.empty() ? "the default output folder" : "--out");
  return folder;
}

std::filesystem::path truth_cache_folder(const suite::Suite& s, const char* command) {
  const std::filesystem::path folder = std::filesystem::path("out") / "truth-cache";
  refuse_output_inside_suite(folder, s.dir, command, "the ground-truth cache");
  return folder;
}

std::filesystem::path mesh_cache_folder(const suite::Suite& s, const char* command) {
  const std::filesystem::path folder = std::filesystem::path("out") / "mesh-cache";
  try {
    refuse_output_inside_suite(folder, s.dir, command, "the mesh cache");
  } catch (const Error&) {
    return {};  // run from inside the suite (bless there is fine): no cache rather than a refusal
  }
  return folder;
}

std::string exit_code_help() {
  std::string s = "Exit codes:\n";
  for (int c = 0; c <= int(ExitCode::internal); ++c) {
    s += "  " + std::to_string(c) + "  " + exit_code_name(ExitCode(c)) + "\n";
  }
  s += "Codes 0-4 are the worst case status of a suite run (skip counts as 0, flaky as 1); 5 and above mean the "
       "command could not run.";
  return s;
}

}  // namespace gooch::cli
