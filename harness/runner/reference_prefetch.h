#pragma once
// A check's stored references, read once and decoded ahead of the cases that
// need them, on a thread of their own.
//
// Each reference file is read once: its header's size, its pixels and the
// copy the report shows all come from the same bytes (a check read every
// reference three times before). ReferencePrefetch reads them in case order
// on one thread started before GL is (the CLI starts it before the context,
// whose creation leaves the second core idle for a long while), so that a
// case's comparison finds its reference decoded. It holds at most
// `budget_bytes` of bytes and pixels not yet taken (at least one reference),
// so a suite of large images costs a few of them in memory, not all.
//
// The default budget is small, a few 384x384 references ahead: enough to
// keep decoding off the critical path (it runs while the context is made,
// then a case or two ahead), and no more, because on the virtual machines
// this project runs on the first touch of fresh memory is what costs
// (process_memory.h). With 64 MiB ahead, `gooch check references/paper`
// held 280 MB resident against 150 MB with 8 MiB, and after a few seconds
// idle (the host had taken the freed pages back) took 0.52-0.58 s with
// 0.32-0.43 s of it in the kernel, against 0.39-0.47 s with 0.03-0.11 s;
// back to back, 21 interleaved rounds: 425 ms median against 468.
//
// Only PNG references are decoded ahead: another format needs OpenImageIO's
// module, which is loaded (dlopen) on first use and would contend with the
// GL driver's loading for the dynamic loader's lock; complete() decodes those
// when the case is compared, as before.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "harness/image/image.h"
#include "harness/image_io/image_io.h"
#include "harness/suite/case_spec.h"

namespace gooch::runner {

// A case's reference file as the check compares with it.
struct StoredReference {
  bool exists = false;     // the file exists (input_exists): else the case's reference is missing
  std::string bytes;       // the file as read (read_input_file), copied into the report unchanged
  bool header_read = false;
  ImageFileInfo info;      // its header: the size tells a mismatch apart without decoding
  ImageF image;            // its pixels, when the header's size is the case's
  bool size_matches(const suite::CaseSpec& spec) const {
    return info.width == spec.width && info.height == spec.height;
  }
};

// Reads the reference of `spec`: the bytes, the header and, when its size is
// the case's, the pixels. With `png_only`, a file that is not a PNG is only
// read (complete() does the rest). Throws gooch::Error (ExitCode::input)
// naming the file, as read_image does.
StoredReference read_stored_reference(const suite::CaseSpec& spec, bool png_only = false);
// Header and pixels of a reference read with png_only (a no-op otherwise).
void complete(StoredReference& reference, const suite::CaseSpec& spec);

class ReferencePrefetch {
 public:
  static constexpr std::size_t kDefaultBudgetBytes = std::size_t(8) << 20;

  // Starts reading the references of `cases` (in this order; they must
  // outlive the prefetch).
  explicit ReferencePrefetch(std::vector<const suite::CaseSpec*> cases,
                             std::size_t budget_bytes = kDefaultBudgetBytes);
  // Stops reading and joins the thread (what was read and not taken is dropped).
  ~ReferencePrefetch();
  ReferencePrefetch(const ReferencePrefetch&) = delete;
  ReferencePrefetch& operator=(const ReferencePrefetch&) = delete;

  // The reference of cases[index], waiting for it if it is not read yet;
  // what reading it threw (gooch::Error) is thrown here. Indices are taken
  // in increasing order, each at most once: taking one drops the ones before
  // it that were not taken (cases skipped or failed before their comparison).
  // `spec` is the case as the run judges it: where its reference is another
  // file than the one read ahead (a keyed baseline, chosen once the renderer
  // is known: renderer_key.h), that file is read now instead.
  StoredReference take(std::size_t index, const suite::CaseSpec& spec);
  // Whether the cases given are the ones a run covers (the same specs, in order).
  bool covers(const std::vector<const suite::CaseSpec*>& cases) const { return cases == cases_; }

 private:
  struct Entry {
    bool ready = false, taken = false;
    StoredReference reference;
    std::exception_ptr error;
    std::size_t bytes = 0;  // counted against the budget until taken
  };
  void read_all(std::stop_token stop);

  const std::vector<const suite::CaseSpec*> cases_;
  const std::size_t budget_bytes_;
  std::mutex mutex_;
  std::condition_variable_any changed_;
  std::vector<Entry> entries_;
  std::size_t held_bytes_ = 0;  // bytes of entries read and not taken
  std::size_t next_take_ = 0;   // entries before it are taken or dropped (it is the one wanted, or next)
  std::jthread thread_;         // last: started when everything above is set
};

}  // namespace gooch::runner
