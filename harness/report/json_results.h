#pragma once
// RunResults as JSON (nlohmann_json), the file every run writes
// (results.json) and `gooch report` reads. Round trips are exact: doubles are
// written in shortest round-trip form, and the non-finite values a
// comparison can produce (psnr of identical images is +infinity) are written
// as the strings "inf", "-inf" and "nan", which JSON numbers cannot hold.
//
// Layout: {"format": "gooch-results", "version": 2, "suite", "tool_version",
// "renderer", "renderer_key", "started_at", "shard", "suite_hash", "sharding":
// {"by", "plan", "cases"} (a shard of a run cut in several only),
// "summary": {...} (written for readers, ignored when read), "cases":
// [{"suite", "name", "status", "message", "tolerance": {...}, "metrics":
// {...} (absent when none), "location": {"file", "line"} (its suite file
// and the line of its [[case]]), "parameters", "images", "render_ms",
// "compare_ms", "prepare_ms" (absent when 0), "renderer_key" (a merge of
// mixed renderers only), "manifest": {...} (cases a reviewer may accept,
// results.h: CaseManifest), ...}]}. Field names are those of the structs in
// results.h and image_compare.h.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "harness/report/results.h"

namespace gooch::report {

// One comparison's parts, as they appear in results.json (`gooch compare
// --json` prints the same objects).
nlohmann::json to_json(const CompareResults& metrics);
nlohmann::json to_json(const Tolerance& tolerance);

std::string results_to_json(const RunResults& results);  // pretty-printed, 2-space indent
// `source` names the input in errors (a file path). Malformed input throws
// gooch::Error(ExitCode::input) naming the source and the field, e.g.
// "results.json: cases[3].metrics.rms: expected a number, got string".
RunResults results_from_json(const std::string& text, const std::string& source);

// Written through a temporary file and a rename, like images.
void write_results(const std::string& path, const RunResults& results);  // ExitCode::output on failure
RunResults read_results(const std::string& path);                         // ExitCode::input on failure


}  // namespace gooch::report
