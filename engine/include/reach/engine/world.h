// A small entity-component world (EnTT's shape, our own code): entities are
// index + generation, components are plain structs in dense pools (one sparse
// set per type), systems are free functions that iterate sets of components.
// No globals: every World owns its pools, and several can live in a process.
//
// Iteration safety: while Each<A, B...> (or an IterationLock) runs, the pools
// of A, B... are locked. Adding or removing a component of a locked type, or
// destroying an entity that has one, is a programmer error caught by
// REACH_ASSERT (it would move components under the iterator). Changing other
// component types, creating entities and writing the iterated components in
// place are safe.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "reach/ik/assert.h"

namespace reach {

// A handle to an entity. A destroyed entity's index is reused with a higher
// generation, so an old handle is recognised as stale instead of aliasing.
struct Entity {
  uint32_t index = 0;
  uint32_t generation = 0;  // 0 never names a live entity: Entity{} is the null handle
  bool is_null() const { return generation == 0; }
  friend bool operator==(Entity, Entity) = default;
};

namespace detail {

// One key per component type with no registry: the address of a per-type
// constant (an inline variable, merged by the linker).
template <typename T>
struct TypeKey {
  static constexpr char key = 0;
};
using TypeId = const void*;
template <typename T>
TypeId TypeIdOf() {
  return &TypeKey<std::remove_cvref_t<T>>::key;
}

class PoolBase {
 public:
  virtual ~PoolBase() = default;
  virtual bool Contains(uint32_t index) const = 0;
  virtual void Erase(uint32_t index) = 0;  // no-op when absent
  int locks = 0;                           // > 0 while an iteration runs over this pool
};

// Sparse set: sparse_[entity index] = dense position + 1 (0 = absent).
// Components are contiguous and iterated in dense order, which only depends on
// the sequence of adds and removes (so iteration is deterministic).
template <typename C>
class Pool final : public PoolBase {
 public:
  bool Contains(uint32_t index) const override {
    return index < sparse_.size() && sparse_[index] != 0;
  }
  C* Find(uint32_t index) {
    return Contains(index) ? &components_[sparse_[index] - 1] : nullptr;
  }
  const C* Find(uint32_t index) const {
    return Contains(index) ? &components_[sparse_[index] - 1] : nullptr;
  }
  template <typename... Args>
  C& Emplace(Entity e, Args&&... args) {
    if (sparse_.size() <= e.index) sparse_.resize(e.index + 1, 0);
    if (sparse_[e.index] != 0) {
      C& existing = components_[sparse_[e.index] - 1];
      existing = C(std::forward<Args>(args)...);
      entities_[sparse_[e.index] - 1] = e;
      return existing;
    }
    components_.emplace_back(std::forward<Args>(args)...);
    entities_.push_back(e);
    sparse_[e.index] = static_cast<uint32_t>(entities_.size());
    return components_.back();
  }
  void Erase(uint32_t index) override {
    if (!Contains(index)) return;
    const uint32_t pos = sparse_[index] - 1;
    const uint32_t last = static_cast<uint32_t>(entities_.size() - 1);
    if (pos != last) {
      components_[pos] = std::move(components_[last]);
      entities_[pos] = entities_[last];
      sparse_[entities_[pos].index] = pos + 1;
    }
    components_.pop_back();
    entities_.pop_back();
    sparse_[index] = 0;
  }
  std::span<C> components() { return components_; }
  std::span<const Entity> entities() const { return entities_; }

 private:
  std::vector<uint32_t> sparse_;
  std::vector<Entity> entities_;
  std::vector<C> components_;
};

}  // namespace detail

class World {
 public:
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) = default;
  World& operator=(World&&) = default;

  // A new live entity (reusing a destroyed index with a new generation).
  Entity Create();
  // Removes the entity and all its components. Returns false for a stale or
  // null handle (nothing happens).
  bool Destroy(Entity e);
  // True when `e` names a live entity (same index and generation).
  bool Alive(Entity e) const;
  // Number of live entities.
  int size() const { return live_; }

  // Adds (or replaces) e's component C. REACH_ASSERT: e is alive and C's pool
  // is not being iterated.
  template <typename C, typename... Args>
  C& Add(Entity e, Args&&... args) {
    REACH_ASSERT(Alive(e), "World::Add on a stale or null entity");
    detail::Pool<C>& pool = PoolFor<C>();
    REACH_ASSERT(pool.locks == 0, "World::Add of a component type while iterating over it");
    return pool.Emplace(e, std::forward<Args>(args)...);
  }

  // Removes e's component C. Returns false when e is stale or has no C.
  // REACH_ASSERT: C's pool is not being iterated.
  template <typename C>
  bool Remove(Entity e) {
    detail::Pool<C>* pool = FindPool<C>();
    if (pool == nullptr || !Alive(e) || !pool->Contains(e.index)) return false;
    REACH_ASSERT(pool->locks == 0, "World::Remove of a component type while iterating over it");
    pool->Erase(e.index);
    return true;
  }

  // e's component C, or nullptr when e is stale or has none. Never allocates.
  template <typename C>
  C* Get(Entity e) {
    detail::Pool<C>* pool = FindPool<C>();
    return pool != nullptr && Alive(e) ? pool->Find(e.index) : nullptr;
  }
  template <typename C>
  const C* Get(Entity e) const {
    const detail::Pool<C>* pool = FindPool<C>();
    return pool != nullptr && Alive(e) ? pool->Find(e.index) : nullptr;
  }
  template <typename C>
  bool Has(Entity e) const {
    return Get<C>(e) != nullptr;
  }

  // Number of components of type C.
  template <typename C>
  int Count() const {
    const detail::Pool<C>* pool = FindPool<C>();
    return pool == nullptr ? 0 : static_cast<int>(pool->entities().size());
  }

  // The entities that have a C, in the pool's dense (deterministic) order,
  // and their components at the same positions. Invalidated by adds and
  // removes of C; hold an IterationLock<C> to keep them valid.
  template <typename C>
  std::span<const Entity> EntitiesWith() const {
    const detail::Pool<C>* pool = FindPool<C>();
    return pool == nullptr ? std::span<const Entity>{} : pool->entities();
  }
  template <typename C>
  std::span<C> Components() {
    detail::Pool<C>* pool = FindPool<C>();
    return pool == nullptr ? std::span<C>{} : pool->components();
  }

  // Calls f(Entity, First&, Rest&...) for every entity that has all the
  // listed components, in the dense order of First's pool. The pools are
  // locked meanwhile (see the file comment).
  template <typename First, typename... Rest, typename F>
  void Each(F&& f);

  // Locks the pools of Cs for its lifetime, as Each does: for systems that
  // walk Components<C>() themselves (the parallel reach tick).
  template <typename... Cs>
  class IterationLock {
   public:
    explicit IterationLock(World& world) : world_(world) { (Lock<Cs>(+1), ...); }
    ~IterationLock() { (Lock<Cs>(-1), ...); }
    IterationLock(const IterationLock&) = delete;
    IterationLock& operator=(const IterationLock&) = delete;

   private:
    template <typename C>
    void Lock(int delta) {
      if (detail::Pool<C>* pool = world_.FindPool<C>()) pool->locks += delta;
    }
    World& world_;
  };

 private:
  struct PoolEntry {
    detail::TypeId type;
    std::unique_ptr<detail::PoolBase> pool;
  };

  template <typename C>
  detail::Pool<C>* FindPool() {
    const detail::TypeId id = detail::TypeIdOf<C>();
    for (PoolEntry& entry : pools_)
      if (entry.type == id) return static_cast<detail::Pool<C>*>(entry.pool.get());
    return nullptr;
  }
  template <typename C>
  const detail::Pool<C>* FindPool() const {
    return const_cast<World*>(this)->FindPool<C>();
  }
  template <typename C>
  detail::Pool<C>& PoolFor() {
    static_assert(std::is_move_constructible_v<C> && std::is_move_assignable_v<C>,
                  "components are moved when others are removed");
    if (detail::Pool<C>* pool = FindPool<C>()) return *pool;
    pools_.push_back({detail::TypeIdOf<C>(), std::make_unique<detail::Pool<C>>()});
    return static_cast<detail::Pool<C>&>(*pools_.back().pool);
  }

  std::vector<uint32_t> generations_;  // per index; odd = live (so 0 is never live)
  std::vector<uint32_t> free_;         // destroyed indices, reused LIFO
  std::vector<PoolEntry> pools_;
  int live_ = 0;
};

template <typename First, typename... Rest, typename F>
void World::Each(F&& f) {
  detail::Pool<First>* first = FindPool<First>();
  if (first == nullptr) return;
  if constexpr (sizeof...(Rest) > 0) {
    if (((FindPool<Rest>() == nullptr) || ...)) return;
  }
  IterationLock<First, Rest...> lock(*this);
  std::span<const Entity> entities = first->entities();
  std::span<First> components = first->components();
  // Sizes cannot change while locked, so indexing stays valid even when f
  // creates entities or edits other component types.
  for (size_t i = 0; i < entities.size(); ++i) {
    const Entity e = entities[i];
    if constexpr (sizeof...(Rest) == 0) {
      f(e, components[i]);
    } else {
      if (!((FindPool<Rest>()->Contains(e.index)) && ...)) continue;
      f(e, components[i], *FindPool<Rest>()->Find(e.index)...);
    }
  }
}

}  // namespace reach
