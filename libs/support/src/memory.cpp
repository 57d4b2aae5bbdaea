#include "setplay/support/memory.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace setplay::support {

namespace {
constexpr std::uintptr_t kHugePage = 2u << 20;
}

namespace detail {
void keep_until_exit(void* object);
}

void reserve_heap(std::size_t bytes) {
  // Everything from the one sbrk heap (no mmap per large block, no trimming at free),
  // which grows by `bytes` at once: one range to advise.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(std::min<std::size_t>(bytes, 1u << 30)) + (64 << 20));
  mallopt(M_TOP_PAD, static_cast<int>(std::min<std::size_t>(bytes, 1u << 30)));
  const auto before = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  // More than the top chunk holds after start-up, so it is carved from the top chunk's
  // start, where the next large block will be too; volatile, or the compiler drops the pair.
  void* volatile probe = std::malloc(256u << 10);
  const auto top = reinterpret_cast<std::uintptr_t>(probe);
  const auto after = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  std::free(probe);
  mallopt(M_TOP_PAD, 128 << 10);  // glibc's default again for growth past the reserve
  if (before == static_cast<std::uintptr_t>(-1) || after <= before) return;  // not an sbrk heap
  const std::uintptr_t begin = (before + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = after & ~(kHugePage - 1);
  if (end <= begin) return;
  ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  // Below `begin` the heap has small pages, each a fault of ~10 us here: the first few
  // MB the command allocates (the file's text) would land there. A block that is never
  // touched (virtual memory only) fills the gap, so they start on a huge page.
  constexpr std::uintptr_t kHeaders = 64;
  if (top != 0 && begin > top + kHeaders) detail::keep_until_exit(std::malloc(begin - top - kHeaders));
}

namespace detail {

void keep_until_exit(void* object) {
  // A global root that is never destroyed: what it points at stays reachable.
  static auto* kept = new std::vector<void*>;
  kept->push_back(object);
}

}  // namespace detail
}  // namespace setplay::support
