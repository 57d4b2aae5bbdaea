// A bound on what one thread allocates while a MemoryBudget lives: the server's bound
// per request and per listed file (issue 23). Past it, the allocation that crosses it
// throws std::bad_alloc, which the caller turns into a clear answer; the process and
// the other requests go on. Counted are the blocks of operator new and delete (this
// file's translation unit replaces them; a program that uses MemoryBudget links that).
#pragma once

#include <cstddef>
#include <cstdint>

namespace setplay::support {

class MemoryBudget {
 public:
  explicit MemoryBudget(std::size_t bytes);
  ~MemoryBudget();  // the enclosing budget, if any, counts again
  MemoryBudget(const MemoryBudget&) = delete;
  MemoryBudget& operator=(const MemoryBudget&) = delete;

  // Bytes held now by blocks allocated on this thread since the budget began (blocks
  // freed that were older count as negative), and the most ever held.
  std::int64_t held() const;
  std::int64_t peak() const;
  std::size_t limit() const { return limit_; }

 private:
  std::size_t limit_;
  std::int64_t outer_held_, outer_peak_;
  std::size_t outer_limit_;
  bool outer_active_;
};

}  // namespace setplay::support
