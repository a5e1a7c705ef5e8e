// The omnigen program's operator new and delete for small blocks: a free list per size class, carved from one
// reserved region. GiNaC builds and drops a tree node for every step of a derivation (derive of zeidis2019 makes
// 46 000 allocations of at most a few hundred bytes); glibc's malloc and free spent about 100 instructions on each,
// a quarter of the whole run (callgrind), and most of it in _int_free's bins. Here a block costs a list pop or push.
//
// - Blocks of 1..512 bytes are rounded up to a multiple of 16 (the alignment new must give). Each class carves its
//   blocks from 64 KB pages of the region, and a page's class is in `page_class`, so unsized delete finds it.
// - A freed block goes back to its class's list and is reused for that size only; nothing is returned to the
//   system before exit. The program is short-lived, and its peak memory is measured in docs/check-performance.md.
// - Larger blocks, and every block once the region is used up or could not be reserved, come from malloc.
// - The lists are per thread, the region's bump pointer is atomic: safe should a thread ever appear.
// Only this program: the library (omnigen_core) leaves the allocator to whoever links it. Off under the
// sanitizers, whose own operator new finds the errors this one would hide.
#include "cli/small_heap.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define OMNIGEN_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define OMNIGEN_SANITIZED 1
#endif

#if defined(__linux__) && !defined(OMNIGEN_SANITIZED)
#include <sys/mman.h>

namespace {

constexpr std::size_t granule = 16;
constexpr std::size_t largest = 512;
constexpr int classes = largest / granule + 1;  // class c holds blocks of c * 16 bytes; 0 is unused
constexpr std::size_t page = std::size_t{64} << 10;
constexpr std::size_t region_size = std::size_t{4} << 30;  // virtual; memory is used only where touched
constexpr std::size_t huge_page = std::size_t{2} << 20;

struct FreeBlock {
  FreeBlock* next;
};

// Set once, before main and before any thread.
std::uintptr_t region_begin = 0;
std::uintptr_t region_end = 0;
std::atomic<std::uintptr_t> region_next{0};
unsigned char page_class[region_size / page];

thread_local FreeBlock* free_list[classes];
thread_local std::uintptr_t carve_next[classes];
thread_local std::uintptr_t carve_end[classes];

__attribute__((constructor(101))) void reserve_region() {
  void* p = mmap(nullptr, region_size + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE,
                 -1, 0);
  if (p == MAP_FAILED) return;  // then every block comes from malloc
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + huge_page - 1) & ~(huge_page - 1);
  // The pages are touched in order, so huge pages keep the page faults few (~13 us each on the VMs measured).
  madvise(reinterpret_cast<void*>(begin), region_size, MADV_HUGEPAGE);
  region_begin = begin;
  region_end = begin + region_size;
  region_next.store(begin, std::memory_order_relaxed);
}

// A new block of class c from the class's page, or a new page; nullptr when the region is used up.
void* carve(int c) {
  const std::size_t size = static_cast<std::size_t>(c) * granule;
  if (carve_end[c] - carve_next[c] < size) {
    if (region_end == 0) return nullptr;
    const std::uintptr_t at = region_next.fetch_add(page, std::memory_order_relaxed);
    if (at >= region_end) return nullptr;
    page_class[(at - region_begin) / page] = static_cast<unsigned char>(c);
    carve_next[c] = at;
    carve_end[c] = at + page;
  }
  void* block = reinterpret_cast<void*>(carve_next[c]);
  carve_next[c] += size;
  return block;
}

void* from_malloc(std::size_t n) {
  for (;;) {
    if (void* p = std::malloc(n)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) return nullptr;
    handler();
  }
}

void* allocate(std::size_t n) noexcept {
  if (n == 0) n = 1;
  if (n <= largest) {
    const int c = static_cast<int>((n + granule - 1) / granule);
    if (FreeBlock* b = free_list[c]) {
      free_list[c] = b->next;
      return b;
    }
    if (void* p = carve(c)) return p;
  }
  return from_malloc(n);
}

void release(void* p) noexcept {
  const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p);
  if (a - region_begin < region_end - region_begin) {  // in the region (unsigned: below it wraps around)
    const int c = page_class[(a - region_begin) / page];
    FreeBlock* b = static_cast<FreeBlock*>(p);
    b->next = free_list[c];
    free_list[c] = b;
    return;
  }
  std::free(p);
}

void* allocate_or_throw(std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t n) { return allocate_or_throw(n); }
void* operator new[](std::size_t n) { return allocate_or_throw(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }

bool omnigen::small_heap_active() { return region_end != 0; }
#else
bool omnigen::small_heap_active() { return false; }
#endif
