#pragma once
// How gooch's process takes memory from the kernel. On the virtual machines
// this project runs on, the first touch of a fresh 4 KiB page costs about
// 30 us (measured: 64 MiB first touched in 470-580 ms, the same memory
// rewritten in under 10 ms; 2 MiB transparent huge pages bring the first
// touch down to 4-8 ms when the kernel has them). A 5-million-triangle mesh
// and its edges pass through about 1 GB of buffers, Mesa's copies included,
// so page faults, not arithmetic, were most of the time it took.
//
// keep_and_reuse_memory() therefore, once at start-up:
// - keeps freed memory in the process for the next allocation instead of
//   returning it (glibc: M_MMAP_MAX 0, so large blocks come from the heap
//   too, and M_TRIM_THRESHOLD 2 GiB), and uses one arena for every thread
//   (M_ARENA_MAX 1), so a buffer freed by one stage or thread is reused by
//   the next, Mesa's buffer copies included;
// - reserves 1.5 GiB of address space for that heap (no memory: pages are
//   only backed when first touched) and marks it MADV_HUGEPAGE, which this
//   kernel honours in its `madvise` mode: the buffers get 2 MiB pages where
//   the kernel has them.
// Setting GOOCH_MALLOC_DEFAULTS (to anything) leaves glibc's defaults alone.
// Under AddressSanitizer it does nothing: ASan's allocator replaces glibc's
// (mallopt and the heap reserve would not reach it), and the reserve's free
// would write its shadow (an eighth of it: 192 MiB) as resident memory.
// Measured effect on `gooch render` of a 1.3M-triangle case with edges and
// on the paper suite: README, "Speed, measured".

namespace gooch {

void keep_and_reuse_memory();

}  // namespace gooch
