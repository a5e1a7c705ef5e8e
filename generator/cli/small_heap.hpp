// The omnigen program's operator new and delete for small blocks (small_heap.cpp).
#pragma once

namespace omnigen {

// True when operator new serves small blocks from the reserved region; false under the sanitizers (small_heap.cpp
// is compiled out and their own allocator stays) and where the region could not be reserved (all from malloc).
bool small_heap_active();

}  // namespace omnigen
