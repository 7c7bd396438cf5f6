#include "cli/huge_page_heap.hpp"

#include <cstdlib>  // defines __GLIBC__ with glibc

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define MOTBENCH_SANITIZED_HEAP 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define MOTBENCH_SANITIZED_HEAP 1
#endif

// Only glibc's allocator on Linux is tuned here; a sanitizer's allocator is left alone.
#if defined(__linux__) && defined(__GLIBC__) && !defined(MOTBENCH_SANITIZED_HEAP)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <oneapi/tbb/task_scheduler_observer.h>

#include <cstdint>

namespace motbench::cli {

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
// How much glibc grows a heap beyond each request: whole 2 MiB pages then fit in the growth.
constexpr int kTopPad = 32 << 20;
// Blocks up to this size come from the heaps too (by default those over 128 KiB are mappings
// of their own, faulted page by page each time).
constexpr int kMmapThreshold = 16 << 20;
// glibc's heaps of non-main arenas (threads other than the first) are mappings of this size,
// aligned to it (HEAP_MAX_SIZE on 64-bit systems).
constexpr std::uintptr_t kArenaHeap = std::uintptr_t{64} << 20;

void advise(std::uintptr_t begin, std::uintptr_t end) {
  begin = (begin + kHugePage - 1) & ~(kHugePage - 1);
  end &= ~(kHugePage - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// The calling thread's heap: the main heap (below the program break) or its arena's heap. A
// 100 KiB request (below the mmap threshold) first makes the heap grow by the top pad.
void advise_this_threads_heap() {
  void* probe = std::malloc(100 << 10);
  if (!probe) return;
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  const auto brk = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  if (at < brk) {
    advise(at, brk);
  } else if (sizeof(void*) == 8) {
    const std::uintptr_t heap = at & ~(kArenaHeap - 1);
    advise(heap, heap + kArenaHeap);
  }
  std::free(probe);
}

// Advises a oneTBB worker thread's heap the first time the thread joins the main thread's
// arena (the one `motbench eval` runs in).
class HeapAdvisor : public tbb::task_scheduler_observer {
 public:
  HeapAdvisor() { observe(true); }
  void on_scheduler_entry(bool is_worker) override {
    thread_local bool advised = false;
    if (is_worker && !advised) {
      advise_this_threads_heap();
      advised = true;
    }
  }
};

}  // namespace

void use_huge_pages_for_heap() {
  ::mallopt(M_TOP_PAD, kTopPad);
  ::mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  advise_this_threads_heap();
  // Never destroyed: it must outlive every worker thread, up to the process's end.
  static HeapAdvisor* const advisor = new HeapAdvisor;
  (void)advisor;
}

}  // namespace motbench::cli

#else

namespace motbench::cli {
void use_huge_pages_for_heap() {}
}  // namespace motbench::cli

#endif
