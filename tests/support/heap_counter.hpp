#pragma once
// Counts every heap allocation of the binary that links heap_counter.cpp at the C level — malloc, calloc,
// realloc, posix_memalign, aligned_alloc, memalign, valloc, pvalloc — so that libtorch's tensors (its CPU
// allocator calls posix_memalign) and OpenBLAS's buffers are counted as well as operator new (libstdc++'s calls
// malloc). The replacements forward to glibc's allocator (__libc_*). Link it only into a test binary of its own:
// it replaces the allocation functions of the whole program.
#include <cstddef>

namespace etank::testing_support {

struct HeapCount {
  long allocations = 0;
  long long bytes = 0;  // requested sizes summed
  // Of these, the ones called directly from the code of the library named by count_apart_calls_from().
  long apart_allocations = 0;
  long long apart_bytes = 0;
};

HeapCount heap_allocations_so_far();

// From now on, allocations whose caller's return address lies in the executable code of the loaded shared
// library whose path contains `library` (e.g. "libopenblas") are also counted apart, so that a test can tell
// a third-party library's allocations from everyone else's. Returns false when no loaded library matches.
bool count_apart_calls_from(const char* library);

// The sizes of the most recent allocations (up to kRecentSizes, newest last), for messages that say what
// allocated; recorded without allocating.
inline constexpr std::size_t kRecentSizes = 16;
std::size_t recent_allocation_sizes(std::size_t (&sizes)[kRecentSizes]);  // returns how many were written

}  // namespace etank::testing_support
