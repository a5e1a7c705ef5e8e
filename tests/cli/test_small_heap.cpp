// The omnigen program's operator new and delete (generator/cli/small_heap.cpp), linked into this executable alone as
// it is into the program. Each check is a property any allocator must have (alignment, blocks that do not overlap,
// freed memory reused, bad_alloc, threads), plus one that shows the replacement is the one linked.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <thread>
#include <vector>

#include <sys/resource.h>

#include "cli/small_heap.hpp"

namespace {

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// A block of n bytes, each set from its index and a tag, so an overlap with another block shows as a changed byte.
struct Block {
  unsigned char* p;
  std::size_t n;
  unsigned char tag;
};
void fill(const Block& b) {
  for (std::size_t i = 0; i < b.n; ++i) b.p[i] = static_cast<unsigned char>(b.tag + i);
}
bool intact(const Block& b) {
  for (std::size_t i = 0; i < b.n; ++i)
    if (b.p[i] != static_cast<unsigned char>(b.tag + i)) return false;
  return true;
}

long max_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

}  // namespace

TEST_CASE("every size from 0 to 2000 bytes is aligned for any type, and the blocks do not overlap") {
  std::vector<Block> blocks;
  for (std::size_t n = 0; n <= 2000; ++n) {
    auto* p = static_cast<unsigned char*>(::operator new(n));
    CHECK(address(p) % alignof(std::max_align_t) == 0);
    blocks.push_back({p, n, static_cast<unsigned char>(n * 7)});
    fill(blocks.back());
  }
  // Free every other block and allocate the same sizes again: reused blocks must not overlap live ones.
  for (std::size_t i = 0; i < blocks.size(); i += 2) ::operator delete(blocks[i].p);
  for (std::size_t i = 0; i < blocks.size(); i += 2) {
    blocks[i].p = static_cast<unsigned char*>(::operator new(blocks[i].n));
    blocks[i].tag = static_cast<unsigned char>(blocks[i].tag + 1);
    fill(blocks[i]);
  }
  size_t broken = 0;
  for (const Block& b : blocks) broken += !intact(b);
  CHECK(broken == 0);
#if defined(__cpp_sized_deallocation)
  for (const Block& b : blocks) ::operator delete(b.p, b.n);  // sized delete, as GCC's containers call it
#else
  for (const Block& b : blocks) ::operator delete(b.p);  // clang 14 has sized delete only with -fsized-deallocation
#endif
}

TEST_CASE("freed blocks are reused: a million allocations of a few live blocks do not grow the process") {
  if (!omnigen::small_heap_active()) return;  // of this allocator (ASan's holds freed blocks in quarantine on purpose)
  const long before = max_rss_kb();
  std::vector<void*> live(64, nullptr);
  for (int round = 0; round < 1000000; ++round) {
    const size_t k = static_cast<size_t>(round) % live.size();
    ::operator delete(live[k]);  // delete of nullptr first time round: a no-op
    live[k] = ::operator new(static_cast<size_t>(16 + (round % 31) * 16));
  }
  for (void* p : live) ::operator delete(p);
  // 64 live blocks of at most 512 bytes are 32 KB; without reuse the loop would take ~250 MB. 16 MB covers a
  // huge page of each of a few size classes.
  CHECK(max_rss_kb() - before < 16 * 1024);
}

TEST_CASE("an impossible size throws bad_alloc, and the nothrow form returns null") {
  if (!omnigen::small_heap_active()) return;  // of this allocator (ASan reports such a size as an error of its own)
  const std::size_t huge = std::numeric_limits<std::size_t>::max() / 2;
  CHECK_THROWS_AS(static_cast<void>(::operator new(huge)), std::bad_alloc);
  CHECK(::operator new(huge, std::nothrow) == nullptr);
  CHECK(::operator new[](huge, std::nothrow) == nullptr);
}

TEST_CASE("blocks allocated on one thread and freed on another stay intact") {
  constexpr int count = 20000;
  std::vector<Block> made(count);
  std::thread producer([&] {
    for (int i = 0; i < count; ++i) {
      const std::size_t n = static_cast<std::size_t>(1 + (i * 37) % 700);
      made[static_cast<size_t>(i)] = {static_cast<unsigned char*>(::operator new(n)), n,
                                      static_cast<unsigned char>(i)};
      fill(made[static_cast<size_t>(i)]);
    }
  });
  producer.join();
  // Two threads allocate at once while the main thread checks and frees the producer's blocks.
  std::vector<std::vector<Block>> own(2);
  std::vector<std::thread> workers;
  for (int t = 0; t < 2; ++t)
    workers.emplace_back([&own, t] {
      for (int i = 0; i < count; ++i) {
        const std::size_t n = static_cast<std::size_t>(8 + (i * 13 + t) % 500);
        own[static_cast<size_t>(t)].push_back(
            {static_cast<unsigned char*>(::operator new(n)), n, static_cast<unsigned char>(i + t)});
        fill(own[static_cast<size_t>(t)].back());
      }
    });
  size_t broken = 0;
  for (const Block& b : made) {
    broken += !intact(b);
    ::operator delete(b.p);
  }
  for (auto& w : workers) w.join();
  for (const auto& v : own)
    for (const Block& b : v) {
      broken += !intact(b);
      ::operator delete(b.p);
    }
  CHECK(broken == 0);
}

TEST_CASE("the linked operator new is the small-block one: new blocks of a size class are carved back to back") {
  if (!omnigen::small_heap_active()) return;  // the sanitizers keep their own operator new
  // glibc's malloc puts an 8-byte header before each block (a 496-byte request takes 512). Here, once the class's
  // free list (blocks freed by the tests above) is used up, new blocks follow each other 496 bytes apart.
  std::vector<void*> p;
  for (int i = 0; i < 20000; ++i) p.push_back(::operator new(496));
  int adjacent = 0;
  for (size_t i = 1; i < p.size(); ++i) adjacent += address(p[i]) - address(p[i - 1]) == 496;
  CHECK(adjacent >= 15000);  // at most a few thousand came from the free list; a page boundary breaks one pair in 132
  for (void* q : p) ::operator delete(q);
}
