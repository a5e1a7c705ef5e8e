// The omnigen program's heap on transparent huge pages (Linux, glibc). On the VMs this is measured on a page fault
// costs ~13 us: derive of zeidis2019 touched ~150 heap pages (2 ms of its 16), random8's pseudo-inverse model
// ~40 000. Before any C++ static initialiser, the heap is grown once by a large reserve (virtual; memory is used
// only where touched), advised MADV_HUGEPAGE from its first 2 MB boundary, and the part below that boundary is
// held by one block that is never touched. Large blocks come from this heap too (not one mmap each), and free()
// never trims it. Where THP is off or the reserve cannot be had, malloc behaves as before.
#include <cstdint>
#include <cstdlib>  // defines __GLIBC__

#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

namespace {

constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
void* volatile held_below = nullptr;  // volatile: an unused malloc may be optimised away
constexpr std::size_t reserve = std::size_t{512} << 20;  // heap growth covered by huge pages; past it, small pages

__attribute__((constructor(101))) void heap_on_huge_pages() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);    // glibc's largest: blocks up to 32 MB from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);     // never give the top of the heap back (it would fault again)
  mallopt(M_TOP_PAD, static_cast<int>(reserve));
  void* probe = std::malloc(2 * huge_page);  // larger than the heap's free top: grows the heap by the reserve
  mallopt(M_TOP_PAD, 1 << 20);               // later growth in 1 MB steps, as small pages
  if (!probe) return;
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
  std::free(probe);  // back into the top of the heap
  const std::uintptr_t first = (at + huge_page - 1) & ~(huge_page - 1);
  const std::uintptr_t last = top & ~(huge_page - 1);
  if (top < at || last <= first || top - at > reserve + 4 * huge_page) return;  // not the brk heap (mmap fallback)
  if (madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) != 0) return;
  // The small-page part below the first boundary: one block over it, never freed and never written.
  if (first - at > 4096) held_below = std::malloc(first - at - 256);
}

}  // namespace
#endif
