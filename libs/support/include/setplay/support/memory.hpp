// Process-level memory policy for one-shot commands (`setplay check` of a 50 MB file).
// On this project's machines a page fault costs ~15 us, so a model built node by node
// spends most of its time in the kernel unless the heap is backed by huge pages.
#pragma once

#include <cstddef>
#include <memory>

namespace setplay::support {

// Makes the next `bytes` of heap growth come in one piece backed by transparent huge
// pages (madvise; one fault per 2 MiB instead of per 4 KiB). Freed memory stays in the
// process. For short-lived commands only: a server keeps glibc's defaults. A no-op where
// the heap is not glibc's sbrk heap (sanitizer builds) or the kernel refuses.
void reserve_heap(std::size_t bytes);

namespace detail {
void keep_until_exit(void* object);
}

// Hands `object` to the end of the process: it is never destroyed, its memory goes back
// with the process. A command that built a 300 MB model need not free it node by node
// just before exiting. The object stays reachable (leak checkers stay quiet).
template <class T>
T& keep_until_exit(std::unique_ptr<T> object) {
  T& kept = *object;
  detail::keep_until_exit(object.release());
  return kept;
}

}  // namespace setplay::support
