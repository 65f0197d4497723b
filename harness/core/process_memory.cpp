#include "harness/core/process_memory.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace gooch {

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

}  // namespace

void keep_and_reuse_memory() {
  if (kAddressSanitizer || std::getenv("GOOCH_MALLOC_DEFAULTS")) return;
  constexpr std::size_t kReserve = std::size_t(3) << 29;  // 1.5 GiB of address space, not memory
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 0x7fffffff);
  const auto start = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Grows the heap by kReserve (only the block's header page is touched);
  // freed, it stays in the heap as free space under the trim threshold.
  void* block = std::malloc(kReserve);
  if (!block) return;
  std::free(block);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  const std::uintptr_t from = (start + kHuge - 1) & ~(kHuge - 1), to = end & ~(kHuge - 1);
  // Best effort: a kernel without transparent huge pages refuses, and the
  // heap keeps 4 KiB pages.
  if (to > from) (void)madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);
}

}  // namespace gooch
