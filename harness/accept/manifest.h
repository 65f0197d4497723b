#pragma once
// A check's run as a manifest of what it produced (report::CaseManifest in
// results.json): for each case a reviewer may accept, the actual image as
// its baseline would hold it, that file's SHA-256, the baseline it would
// become, and the hashes that tell whether the case and the suite are still
// what the run rendered. `gooch bless --from` (bless_from.h) accepts from it.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "harness/core/files.h"
#include "harness/core/status.h"
#include "harness/image/image.h"
#include "harness/image_io/image_io.h"
#include "harness/report/results.h"
#include "harness/suite/case_spec.h"
#include "harness/suite/suite_file.h"

namespace gooch::accept {

// SHA-256 of `bytes` as 64 lower-case hex digits (OpenSSL's EVP digest).
std::string sha256_hex(std::string_view bytes);

// What a case's image depends on, as the suite says it, independent of the
// machine: the case with its name, caption, reference and tolerances left
// out (they change how it is judged and where it is kept, not what it
// renders), its file paths relative to the suite's folder, and the bytes of
// its mesh file. The shader sources are part of the spec already. A change
// here means the run's image may not be what the case renders now.
std::string spec_hash(const suite::CaseSpec& spec, const std::filesystem::path& suite_dir);

// Which suite the run covered: its name and its cases' names, in order. Not
// the suite file's bytes: editing one case must stop only that case's
// acceptance (spec_hash, which --force may override), while a run of another
// suite, or of the suite before cases were added, removed or renamed, is
// never accepted.
std::string suite_hash(const suite::Suite& suite);

// Whether a check keeps a case's image for acceptance: warn, flaky, fail,
// missing-reference (the statuses whose actual image it writes).
bool acceptable_status(Status s);

// The manifest of `original` (the case as the suite writes it) for a run
// under renderer `key` ("" when none is known: check --images without
// --renderer-key), all but the image and spec_hash (both made only for the
// cases whose image is kept, by write_candidate and spec_hash: a mesh file's
// bytes are not read for a case that passes): the baseline it would become
// (keyed for `key`, the default reference without one). `suite_hash` is
// suite_hash(suite), made once a run.
report::CaseManifest case_manifest(const suite::Suite& suite, const suite::CaseSpec& original, const std::string& key,
                                   bool reduced_samples, const std::string& suite_hash);

// The depth that holds a case's render as GL read it back, in a file of
// `extension`: EXR in half for rgba16f targets and in float otherwise (an
// 8-bit value k/255 is exact in float, not in half), bit for bit; PNG in 8
// bits for rgba8 targets (exact) and 16 bits for float ones (the closest a
// PNG holds). Other formats: as for EXR where OpenImageIO can. What bless,
// render and a check's candidate write.
WriteOptions exact_write_options(const suite::CaseSpec& spec, const std::string& extension);

// The file name, inside the run's images/ folder, of a case's candidate
// baseline: "<stem>.actual<ext of the reference>".
std::string candidate_name(const suite::CaseSpec& spec);

// Encodes `actual` as bless would write the baseline (the reference's
// format at the depth that holds the render exactly, with `metadata`),
// writes it as out_dir/images/candidate_name(spec) (durable with `batch`)
// and fills result.manifest's actual and actual_sha256. Returns the path
// relative to out_dir.
std::string write_candidate(const suite::CaseSpec& spec, const ImageF& actual, const std::filesystem::path& out_dir,
                            const std::map<std::string, std::string>& metadata, DurableBatch* batch,
                            report::CaseManifest& manifest);

// check --images: the renderer key in the provenance file beside a case's
// image (DIR/<case>.provenance.json, as `gooch render` writes it); "" when
// there is none or it names no key. A file that is not JSON, or a key that
// is not one, is an input error naming the file (exit 6).
std::string image_renderer_key(const std::filesystem::path& images_dir, const std::string& case_name);

}  // namespace gooch::accept
