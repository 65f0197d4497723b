#include "harness/runner/reference_prefetch.h"

#include <utility>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/profile.h"
#include "harness/image_io/png_codec.h"

namespace gooch::runner {

StoredReference read_stored_reference(const suite::CaseSpec& spec, bool png_only) {
  StoredReference r;
  if (!input_exists(spec.reference)) return r;
  r.exists = true;
  const profile::Scope timed(profile::Stage::reference_decode);
  r.bytes = read_input_file(spec.reference, kMaxImageFileBytes, "image");
  if (png_only && !png::is_png(r.bytes)) return r;
  complete(r, spec);
  return r;
}

void complete(StoredReference& r, const suite::CaseSpec& spec) {
  if (!r.exists || r.header_read) return;
  const profile::Scope timed(profile::Stage::reference_decode);
  const std::string path = spec.reference.string();
  // The header first: a size that differs from the case's is a failing
  // comparison found without decoding (a 261 KB PNG can declare
  // 16384x16384, 4 GiB once decoded as float).
  r.info = decode_image_info(path, r.bytes);
  r.header_read = true;
  if (r.size_matches(spec)) r.image = decode_image(path, r.bytes);
}

ReferencePrefetch::ReferencePrefetch(std::vector<const suite::CaseSpec*> cases, std::size_t budget_bytes)
    : cases_(std::move(cases)), budget_bytes_(budget_bytes), entries_(cases_.size()),
      thread_([this](std::stop_token stop) { read_all(stop); }) {}

ReferencePrefetch::~ReferencePrefetch() {
  thread_.request_stop();  // wakes the reader where it waits (condition_variable_any with the token)
  thread_.join();
}

void ReferencePrefetch::read_all(std::stop_token stop) {
  for (std::size_t i = 0; i < cases_.size(); ++i) {
    {
      std::unique_lock lock(mutex_);
      // Within the budget (one reference at least: nothing held is always
      // within it), or no longer wanted.
      if (!changed_.wait(lock, stop, [&] { return held_bytes_ < budget_bytes_ || i < next_take_; })) return;
      if (i < next_take_) continue;  // dropped before it was read
    }
    Entry done;
    {
      const profile::CaseScope this_case{int(i)};
      try {
        done.reference = read_stored_reference(*cases_[i], /*png_only=*/true);
        done.bytes = done.reference.bytes.size() + done.reference.image.pixels.size() * sizeof(float);
      } catch (...) {
        done.error = std::current_exception();
      }
    }
    done.ready = true;
    Entry dropped;  // destroyed outside the lock
    {
      const std::lock_guard lock(mutex_);
      if (i < next_take_) {
        dropped = std::move(done);  // the case was skipped while it was read
      } else {
        held_bytes_ += done.bytes;
        entries_[i] = std::move(done);
      }
    }
    changed_.notify_all();
    if (stop.stop_requested()) return;
  }
}

StoredReference ReferencePrefetch::take(std::size_t index, const suite::CaseSpec& spec) {
  std::vector<Entry> dropped;  // destroyed outside the lock
  std::unique_lock lock(mutex_);
  if (index >= entries_.size() || index < next_take_) {
    throw Error(ExitCode::internal, "reference prefetch: case " + std::to_string(index) + " taken out of order");
  }
  for (std::size_t j = next_take_; j < index; ++j) {
    if (entries_[j].ready) held_bytes_ -= entries_[j].bytes;
    dropped.push_back(std::move(entries_[j]));
    entries_[j] = Entry{};
  }
  next_take_ = index;      // the reader keeps this one and drops the ones before it
  changed_.notify_all();  // the reader may be waiting for the budget that was freed
  {
    const profile::Scope waiting(profile::Stage::wait);
    changed_.wait(lock, [&] { return entries_[index].ready; });
  }
  Entry e = std::move(entries_[index]);
  entries_[index] = Entry{};
  held_bytes_ -= e.bytes;
  next_take_ = index + 1;
  lock.unlock();
  changed_.notify_all();
  if (cases_[index]->reference != spec.reference) return read_stored_reference(spec);
  if (e.error) std::rethrow_exception(e.error);
  return std::move(e.reference);
}

}  // namespace gooch::runner
