#include "setplay/support/memory_budget.hpp"

#include <malloc.h>

#include <cstdlib>
#include <new>

namespace setplay::support {
namespace {

// One budget per thread at a time (the innermost); each counts the usable size of a
// block, on both allocation and release, so the two always agree.
struct ThreadBudget {
  bool active = false;
  std::size_t limit = 0;
  std::int64_t held = 0;
  std::int64_t peak = 0;
};
thread_local ThreadBudget budget;

void* allocate(std::size_t size) {
  if (size == 0) size = 1;
  void* block = std::malloc(size);
  if (block == nullptr) return nullptr;
  if (budget.active) {
    const auto usable = static_cast<std::int64_t>(malloc_usable_size(block));
    if (budget.held + usable > static_cast<std::int64_t>(budget.limit)) {
      std::free(block);
      return nullptr;
    }
    budget.held += usable;
    if (budget.held > budget.peak) budget.peak = budget.held;
  }
  return block;
}

void release(void* block) noexcept {
  if (block == nullptr) return;
  if (budget.active) budget.held -= static_cast<std::int64_t>(malloc_usable_size(block));
  std::free(block);
}

void* allocate_or_throw(std::size_t size) {
  for (;;) {
    if (void* block = allocate(size)) return block;
    // Over the budget is final; out of memory may yet be helped by a new handler.
    std::new_handler handler = std::get_new_handler();
    if (budget.active || handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

MemoryBudget::MemoryBudget(std::size_t bytes)
    : limit_(bytes),
      outer_held_(budget.held),
      outer_peak_(budget.peak),
      outer_limit_(budget.limit),
      outer_active_(budget.active) {
  budget = {true, bytes, 0, 0};
}

MemoryBudget::~MemoryBudget() {
  const std::int64_t inner = budget.held;
  budget = {outer_active_, outer_limit_, outer_held_ + inner, outer_peak_};
  if (budget.held > budget.peak) budget.peak = budget.held;
}

std::int64_t MemoryBudget::held() const { return budget.held; }
std::int64_t MemoryBudget::peak() const { return budget.peak; }

}  // namespace setplay::support

// The replaceable global allocation functions ([new.delete]); the aligned forms are
// left to the library (nothing here allocates over-aligned types in bulk).
void* operator new(std::size_t size) { return setplay::support::allocate_or_throw(size); }
void* operator new[](std::size_t size) { return setplay::support::allocate_or_throw(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return setplay::support::allocate_or_throw(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return setplay::support::allocate_or_throw(size);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* block) noexcept { setplay::support::release(block); }
void operator delete[](void* block) noexcept { setplay::support::release(block); }
void operator delete(void* block, std::size_t) noexcept { setplay::support::release(block); }
void operator delete[](void* block, std::size_t) noexcept { setplay::support::release(block); }
void operator delete(void* block, const std::nothrow_t&) noexcept { setplay::support::release(block); }
void operator delete[](void* block, const std::nothrow_t&) noexcept { setplay::support::release(block); }
