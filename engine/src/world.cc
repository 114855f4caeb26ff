#include "reach/engine/world.h"

namespace reach {

Entity World::Create() {
  uint32_t index;
  if (!free_.empty()) {
    index = free_.back();
    free_.pop_back();
  } else {
    index = static_cast<uint32_t>(generations_.size());
    generations_.push_back(0);
  }
  // Even generation = dead, odd = live (Destroy makes it even again): a reused
  // index gets a fresh odd value, so handles to its previous owner are stale.
  ++generations_[index];
  ++live_;
  return Entity{index, generations_[index]};
}

bool World::Alive(Entity e) const {
  return !e.is_null() && e.index < generations_.size() && generations_[e.index] == e.generation &&
         e.generation % 2 == 1;
}

bool World::Destroy(Entity e) {
  if (!Alive(e)) return false;
  for (PoolEntry& entry : pools_) {
    if (!entry.pool->Contains(e.index)) continue;
    REACH_ASSERT(entry.pool->locks == 0,
                 "World::Destroy of an entity whose components are being iterated");
  }
  for (PoolEntry& entry : pools_) entry.pool->Erase(e.index);
  ++generations_[e.index];
  free_.push_back(e.index);
  --live_;
  return true;
}

}  // namespace reach
