#include "heap_counter.hpp"

#include <errno.h>
#include <link.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>

// glibc's own allocator, which the replacements below forward to.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void* __libc_pvalloc(std::size_t size);
void __libc_free(void* pointer);
}

namespace {

std::atomic<long> g_allocations{0};
std::atomic<long long> g_bytes{0};
std::atomic<std::size_t> g_recent_sizes[etank::testing_support::kRecentSizes];
std::atomic<std::size_t> g_recent_next{0};
// Executable segments of the library counted apart: [begin, end) pairs, set before a measurement.
constexpr int kMaxSegments = 8;
std::atomic<std::uintptr_t> g_apart_begin[kMaxSegments], g_apart_end[kMaxSegments];
std::atomic<long> g_apart_allocations{0};
std::atomic<long long> g_apart_bytes{0};

bool called_from_apart_library(const void* caller) {
  const auto address = reinterpret_cast<std::uintptr_t>(caller);
  for (int i = 0; i < kMaxSegments; ++i)
    if (address >= g_apart_begin[i].load(std::memory_order_relaxed) &&
        address < g_apart_end[i].load(std::memory_order_relaxed))
      return true;
  return false;
}

void count(std::size_t size, const void* caller) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  g_bytes.fetch_add(static_cast<long long>(size), std::memory_order_relaxed);
  if (called_from_apart_library(caller)) {
    g_apart_allocations.fetch_add(1, std::memory_order_relaxed);
    g_apart_bytes.fetch_add(static_cast<long long>(size), std::memory_order_relaxed);
  }
  const std::size_t slot = g_recent_next.fetch_add(1, std::memory_order_relaxed) % etank::testing_support::kRecentSizes;
  g_recent_sizes[slot].store(size, std::memory_order_relaxed);
}

bool valid_alignment(std::size_t alignment) {
  return alignment >= sizeof(void*) && (alignment & (alignment - 1)) == 0;
}

}  // namespace

extern "C" {

void* malloc(std::size_t size) noexcept {
  count(size, __builtin_return_address(0));
  return __libc_malloc(size);
}

void* calloc(std::size_t count_, std::size_t size) noexcept {
  count(count_ * size, __builtin_return_address(0));
  return __libc_calloc(count_, size);
}

void* realloc(void* pointer, std::size_t size) noexcept {
  count(size, __builtin_return_address(0));  // may move: an allocation as far as a hot path is concerned
  return __libc_realloc(pointer, size);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (!valid_alignment(alignment)) return EINVAL;
  count(size, __builtin_return_address(0));
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr && size != 0) return ENOMEM;
  *out = p;
  return 0;
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count(size, __builtin_return_address(0));
  return __libc_memalign(alignment, size);
}

void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count(size, __builtin_return_address(0));
  return __libc_memalign(alignment, size);
}

void* valloc(std::size_t size) noexcept {
  count(size, __builtin_return_address(0));
  return __libc_valloc(size);
}

void* pvalloc(std::size_t size) noexcept {
  count(size, __builtin_return_address(0));
  return __libc_pvalloc(size);
}

void free(void* pointer) noexcept { __libc_free(pointer); }

}  // extern "C"

namespace etank::testing_support {

HeapCount heap_allocations_so_far() {
  return {g_allocations.load(std::memory_order_relaxed), g_bytes.load(std::memory_order_relaxed),
          g_apart_allocations.load(std::memory_order_relaxed), g_apart_bytes.load(std::memory_order_relaxed)};
}

bool count_apart_calls_from(const char* library) {
  struct Search {
    const char* library;
    int segments = 0;
  } search{library};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto& s = *static_cast<Search*>(data);
        if (info->dlpi_name == nullptr || std::strstr(info->dlpi_name, s.library) == nullptr) return 0;
        for (int i = 0; i < info->dlpi_phnum && s.segments < kMaxSegments; ++i) {
          const ElfW(Phdr)& header = info->dlpi_phdr[i];
          if (header.p_type != PT_LOAD || (header.p_flags & PF_X) == 0) continue;
          const std::uintptr_t begin = info->dlpi_addr + header.p_vaddr;
          g_apart_begin[s.segments].store(begin, std::memory_order_relaxed);
          g_apart_end[s.segments].store(begin + header.p_memsz, std::memory_order_relaxed);
          ++s.segments;
        }
        return 1;
      },
      &search);
  return search.segments > 0;
}

std::size_t recent_allocation_sizes(std::size_t (&sizes)[kRecentSizes]) {
  const std::size_t next = g_recent_next.load(std::memory_order_relaxed);
  const std::size_t n = next < kRecentSizes ? next : kRecentSizes;
  for (std::size_t i = 0; i < n; ++i)
    sizes[i] = g_recent_sizes[(next - n + i) % kRecentSizes].load(std::memory_order_relaxed);
  return n;
}

}  // namespace etank::testing_support
