#pragma once
// Hot memory: the bytes a player's time-critical step reads or writes every frame (its own
// object, its systems, their per-player state blocks), listed once at set-up so the scheduler
// can prefetch the next player's while the current one runs. At thousands of players a frame's
// data no longer fits the last-level cache and every player starts with a chain of misses
// (player -> systems -> flight-model state), each a round trip to memory; fetched one player
// ahead, that latency overlaps the current player's work. A prefetch changes no value: results
// do not depend on the list, and a region that moved or vanished costs a wasted fetch only.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aerie::core {

struct MemoryRegion {
  const std::byte* begin = nullptr;
  std::size_t bytes = 0;
};

class HotMemory {
 public:
  // Adds [p, p + bytes); empty or null regions are ignored.
  void add(const void* p, std::size_t bytes) {
    if (p != nullptr && bytes > 0) regions_.push_back({static_cast<const std::byte*>(p), bytes});
  }
  // The object itself: its whole size, cold members included (they share its cache lines).
  template <class T>
  void add_object(const T& object) {
    add(&object, sizeof(T));
  }
  const std::vector<MemoryRegion>& regions() const { return regions_; }
  void clear() { regions_.clear(); }

 private:
  std::vector<MemoryRegion> regions_;
};

// Asks the memory system for every cache line of `r` (read, kept in all cache levels); returns
// at once. x86 and ARM prefetches never fault, so a stale region is harmless.
inline void prefetch_region(const MemoryRegion& r) {
  constexpr std::uintptr_t kLine = 64;
  const auto first = reinterpret_cast<std::uintptr_t>(r.begin) & ~(kLine - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(r.begin) + r.bytes;
  for (std::uintptr_t a = first; a < end; a += kLine) {
    __builtin_prefetch(reinterpret_cast<const void*>(a), 0, 3);
  }
}

}  // namespace aerie::core
