// gooch compare REFERENCE TEST: any two images, judged by the pass rule of
// harness/compare/image_compare.h under a tolerance given as options (the
// fields of compare::tolerance_fields(), named as in a suite's tolerance
// table) or taken from a suite's case. One process, no GL; PNGs need no
// OpenImageIO (harness/image_io/png_codec.h), so the command starts in
// milliseconds.
//
// Exit codes: 0 pass, 1 warn, 2 fail; 6 when an image cannot be read or the
// sizes differ (both named); 5 for a bad option (an output over an input, or
// one whose extension gooch does not write); 7 when an output image cannot be
// written.
#include <cstdio>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "harness/cli/commands.h"
#include "harness/compare/flip.h"
#include "harness/compare/image_compare.h"
#include "harness/compare/summary.h"
#include "harness/compare/tolerance_fields.h"
#include "harness/core/error.h"
#include "harness/core/paths.h"
#include "harness/image_io/image_io.h"
#include "harness/report/json_results.h"
#include "harness/suite/suite_file.h"

namespace gooch::cli {

namespace {

struct CompareOptions {
  std::string reference, test;
  std::string tolerance_from, case_name, which = "tolerance";
  suite::LoadOptions load;
  // Tolerance fields given on the command line, applied over the base
  // (the defaults, or the suite case's): field index -> values.
  std::map<std::size_t, std::vector<double>> given;
  std::string channels = "auto";
  bool flip = false;
  bool json = false;
  std::string diff, mask, flip_map;
  double diff_scale = 10.0;
};

// A CLI11 check of one tolerance field's value(s) through the field's own range.
CLI::Validator field_validator(const compare::ToleranceField& f) {
  return CLI::Validator(
      [&f](std::string& text) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used != text.size()) return "expected a number, got '" + text + "'";
          // A percentile's two values are checked together when the run
          // starts; here each must at least be a number.
          if (f.kind == compare::ToleranceField::Kind::percentile) return "";
          return f.check(v);
        } catch (const std::exception&) {
          return "expected a number, got '" + text + "'";
        }
      },
      f.range_text());
}

std::string describe_file(const std::string& path, const ImageFileInfo& info) {
  const char* layout = info.channels == 1 ? "grey" : info.channels == 2 ? "grey+alpha" : info.channels == 3 ? "RGB"
                                                                                      : "RGBA";
  std::string s = path + ": " + std::to_string(info.width) + "x" + std::to_string(info.height) + ", " + info.format +
                  " " + info.sample_type + " " + layout;
  for (const std::string& n : info.notes) s += "; " + n;
  return s;
}

// The three colour channels of an RGBA image.
ImageF without_alpha(const ImageF& image) {
  ImageF out(image.width, image.height, 3);
  const std::size_t n = std::size_t(image.width) * std::size_t(image.height);
  for (std::size_t p = 0; p < n; ++p) {
    for (int k = 0; k < 3; ++k) out.pixels[p * 3 + std::size_t(k)] = image.pixels[p * 4 + std::size_t(k)];
  }
  return out;
}

bool opaque(const ImageF& image) {
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) {
    if (image.pixels[i] != 1.0f) return false;
  }
  return true;
}

compare::Tolerance resolve_tolerance(const CompareOptions& o) {
  compare::Tolerance t;
  if (!o.tolerance_from.empty()) {
    if (o.case_name.empty()) throw Error(ExitCode::usage, "--tolerance-from needs --case NAME");
    const suite::Suite s = suite::load_suite(o.tolerance_from, o.load);
    const suite::CaseSpec* c = s.find(o.case_name);
    if (!c) {
      throw Error(ExitCode::usage, "--case: suite " + s.file.string() + " has no case '" + o.case_name + "'");
    }
    t = o.which == "truth_tolerance" ? c->truth_tolerance : c->tolerance;
  } else if (!o.case_name.empty()) {
    throw Error(ExitCode::usage, "--case needs --tolerance-from SUITE");
  }
  const auto& fields = compare::tolerance_fields();
  for (const auto& [index, values] : o.given) {
    const compare::ToleranceField& f = fields[index];
    const double first = values.at(0), second = values.size() > 1 ? values[1] : 0.0;
    const std::string why = f.check(first, second);
    if (!why.empty()) throw Error(ExitCode::usage, f.option() + ": " + why);
    f.set(t, first, second);
  }
  return t;
}

int run_compare(const CompareOptions& o) {
  // An output gooch cannot write (--diff x.xyz) is refused before a suite or
  // an image is read, not found after the comparison (exit 5, not 7).
  for (const auto& [option, path] : {std::pair{"--diff", &o.diff}, {"--mask", &o.mask}, {"--flip-map", &o.flip_map}}) {
    if (!path->empty() && !writable_image_path(*path)) {
      throw Error(ExitCode::usage, std::string(option) + " " + *path + ": gooch writes images as " +
                                       writable_image_extensions_text() + " (the format follows the extension)");
    }
  }
  const compare::Tolerance tolerance = resolve_tolerance(o);
  // An output written over an input (--diff ref.png) would replace the image
  // being judged: refused before anything is read (exit 5).
  std::vector<std::pair<std::string, std::filesystem::path>> taken = {{"reference image", o.reference}, {"test image", o.test}};
  for (const auto& [option, path] : {std::pair{"--diff", &o.diff}, {"--mask", &o.mask}, {"--flip-map", &o.flip_map}}) {
    if (path->empty()) continue;
    refuse_output_over_inputs(*path, option, "compare", taken);
    taken.emplace_back(std::string("output of ") + option, *path);
  }
  // The headers first: sizes that differ are told without decoding a pixel
  // (a small PNG can declare 16384x16384, 4 GiB once decoded).
  const ImageFileInfo reference_header = read_image_info(o.reference), test_header = read_image_info(o.test);
  if (reference_header.width != test_header.width || reference_header.height != test_header.height) {
    throw Error(ExitCode::input, "the images differ in size: reference " + o.reference + " is " +
                                     std::to_string(reference_header.width) + "x" +
                                     std::to_string(reference_header.height) + ", test " + o.test + " is " +
                                     std::to_string(test_header.width) + "x" + std::to_string(test_header.height) +
                                     " (from their headers; not decoded)");
  }
  // The two files decode at the same time (zlib inflate is most of the cost).
  ImageFileInfo test_info;
  std::future<ImageF> test_future =
      std::async(std::launch::async, [&o, &test_info] { return read_image(o.test, &test_info); });
  ImageFileInfo reference_info;
  ImageF reference = read_image(o.reference, &reference_info);
  ImageF test = test_future.get();
  if (reference.width != test.width || reference.height != test.height) {
    throw Error(ExitCode::input, "the images differ in size: reference " + o.reference + " is " +
                                     std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                                     ", test " + o.test + " is " + std::to_string(test.width) + "x" +
                                     std::to_string(test.height));
  }
  bool rgba = false;
  std::string channel_note;
  if (o.channels == "auto") {
    // Alpha is compared when it says something: an image whose alpha is 1
    // everywhere (or that has none) is opaque, and comparing its alpha would
    // only add zeros to the mean and RMS.
    const bool ref_alpha = reference_info.has_alpha && !opaque(reference);
    const bool test_alpha = test_info.has_alpha && !opaque(test);
    rgba = ref_alpha || test_alpha;
    channel_note = rgba ? std::string(ref_alpha ? "the reference" : "the test") +
                              "'s alpha is not 1 everywhere (--channels rgb leaves it out)"
                        : std::string(reference_info.has_alpha || test_info.has_alpha
                                          ? "both images are opaque (alpha 1 everywhere or none)"
                                          : "neither image has alpha") +
                              " (--channels rgba compares alpha too)";
  } else {
    rgba = o.channels == "rgba";
    channel_note = "as asked (--channels " + o.channels + ")";
  }
  if (!rgba) {
    reference = without_alpha(reference);
    test = without_alpha(test);
  }
  const bool want_flip = o.flip || !o.flip_map.empty() || tolerance.wants_flip();
  ImageF flip_map;
  const compare::CompareResults r = compare::compare_images(test, reference, tolerance, want_flip ? &flip_map : nullptr);
  std::string why;
  const compare::Verdict verdict = compare::judge(r, tolerance, &why);
  // The output images are made and encoded on a second thread while this
  // one summarises FLIP (its weighted percentiles sort the map): on a
  // 1024x1024 pair the two take about as long.
  WriteOptions png;
  png.png_compression = 1;      // outputs for a person to look at: speed over size
  png.png_row_filters = false;  // 5-10x faster to encode; the magma map comes out smaller too
  std::future<void> outputs = std::async(std::launch::async, [&] {
    if (!o.diff.empty()) write_image(o.diff, compare::difference_image(test, reference, o.diff_scale), png);
    if (!o.mask.empty()) write_image(o.mask, compare::error_mask(test, reference, tolerance), png);
    // 8-bit RGB, as NVIDIA's tool writes its map (and as to_8bit(magma(map)) would round it).
    if (!o.flip_map.empty()) write_image(o.flip_map, compare::magma_8bit(flip_map), png);
  });
  // Should this throw, the future's destructor joins the worker (std::async)
  // before the images it reads go away.
  std::optional<compare::FlipSummary> flip;
  if (want_flip) flip = compare::summarize_flip(flip_map);
  outputs.get();  // a write that failed is the command's error (exit 7), before anything is printed

  const int channels = rgba ? 4 : 3;
  if (o.json) {
    nlohmann::json j = {{"reference", {{"path", o.reference}, {"width", reference_info.width},
                                       {"height", reference_info.height}, {"format", reference_info.format},
                                       {"sample_type", reference_info.sample_type},
                                       {"channels", reference_info.channels}, {"notes", reference_info.notes}}},
                        {"test", {{"path", o.test}, {"width", test_info.width}, {"height", test_info.height},
                                  {"format", test_info.format}, {"sample_type", test_info.sample_type},
                                  {"channels", test_info.channels}, {"notes", test_info.notes}}},
                        {"channels", rgba ? "RGBA" : "RGB"},
                        {"tolerance", report::to_json(tolerance)},
                        {"metrics", report::to_json(r)},
                        {"verdict", compare::to_string(verdict)},
                        {"why", why}};
    if (flip) {
      nlohmann::json f = {{"mean", flip->mean}, {"max", flip->max}};
      for (const auto& [p, v] : flip->weighted_percentiles) f["weighted_percentiles"].push_back({p, v});
      j["flip"] = f;
    }
    if (!o.diff.empty()) j["outputs"]["diff"] = o.diff;
    if (!o.mask.empty()) j["outputs"]["mask"] = o.mask;
    if (!o.flip_map.empty()) j["outputs"]["flip_map"] = o.flip_map;
    // File names that are not UTF-8 print with U+FFFD (JSON holds text only).
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    std::string text = "reference  " + describe_file(o.reference, reference_info) + "\n" + "test       " +
                       describe_file(o.test, test_info) + "\n" + "channels   " + (rgba ? "RGBA" : "RGB") + ": " +
                       channel_note + "\n";
    text += compare::describe(r, tolerance, channels, verdict, why, flip ? &*flip : nullptr);
    for (const auto& [what, path] : {std::pair{"diff", &o.diff}, {"mask", &o.mask}, {"flip map", &o.flip_map}}) {
      if (!path->empty()) text += std::string("wrote      ") + what + " " + *path + "\n";
    }
    std::fputs(text.c_str(), stdout);
  }
  switch (verdict) {
    case compare::Verdict::pass: return int(ExitCode::ok);
    case compare::Verdict::warn: return int(ExitCode::warn);
    case compare::Verdict::fail: return int(ExitCode::fail);
  }
  return int(ExitCode::internal);
}

}  // namespace

Run add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  app.add_option("reference", o->reference, "the expected image (PNG 8/16 bit, EXR, TIFF, JPEG, ...)")->required();
  app.add_option("test", o->test, "the image to judge")->required();
  const auto& fields = compare::tolerance_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const compare::ToleranceField& f = fields[i];
    const bool pair = f.kind == compare::ToleranceField::Kind::percentile;
    const std::string names = f.option() + (f.option() != std::string("--") + f.name ? std::string(",--") + f.name : "");
    auto* opt = app.add_option_function<std::vector<double>>(
                       names, [o, i](const std::vector<double>& v) { o->given[i] = v; },
                       std::string(f.meaning) + " (" + f.range_text() + "; suite default " + f.default_text + ")")
                    ->check(field_validator(f))
                    ->group("Tolerance (as in a suite's tolerance table)");
    opt->expected(pair ? 2 : 1);
    if (pair) opt->type_name("P MAX");
  }
  app.add_option("--tolerance-from", o->tolerance_from, "take the tolerance of --case NAME of this suite")
      ->group("Tolerance (as in a suite's tolerance table)");
  app.add_option("--case", o->case_name, "the case of --tolerance-from")->group("Tolerance (as in a suite's tolerance table)");
  app.add_option("--table", o->which, "which table of the case: tolerance, or truth_tolerance (against the ground truth)")
      ->check(CLI::IsMember({"tolerance", "truth_tolerance"}))
      ->capture_default_str()
      ->group("Tolerance (as in a suite's tolerance table)");
  add_read_outside_suite_option(app, o->load);
  app.add_option("--channels", o->channels,
                 "channels compared: rgba, rgb (alpha left out), or auto (rgba when either image's alpha is not 1 everywhere)")
      ->check(CLI::IsMember({"auto", "rgb", "rgba"}))
      ->capture_default_str();
  app.add_flag("--flip", o->flip, "compute LDR-FLIP (mean, weighted percentiles, max) even when no bound asks for it");
  app.add_flag("--json", o->json, "print the result as JSON");
  app.add_option("--diff", o->diff, "write |test - reference| x --diff-scale here (.png, .exr, .tif, .tiff)");
  app.add_option("--diff-scale", o->diff_scale, "amplification of --diff")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--mask", o->mask, "write where the pass rule bites: red fails, grey forgiven by the shift test");
  app.add_option("--flip-map", o->flip_map, "write the FLIP map in magma, as NVIDIA's FLIP tool draws it");
  return [o]() { return run_compare(*o); };
}

}  // namespace gooch::cli
