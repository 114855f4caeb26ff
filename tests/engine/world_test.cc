#include "reach/engine/world.h"

#include <map>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace reach {
namespace {

struct Position {
  double x = 0;
};
struct Velocity {
  double v = 0;
};
struct Tag {};

TEST(World, CreatesDistinctLiveEntities) {
  World world;
  const Entity a = world.Create();
  const Entity b = world.Create();
  EXPECT_FALSE(a == b);
  EXPECT_TRUE(world.Alive(a));
  EXPECT_TRUE(world.Alive(b));
  EXPECT_FALSE(world.Alive(Entity{}));
  EXPECT_TRUE(Entity{}.is_null());
  EXPECT_EQ(world.size(), 2);
}

TEST(World, RejectsStaleIdsAfterTheIndexIsReused) {
  World world;
  const Entity old = world.Create();
  world.Add<Position>(old, Position{1});
  ASSERT_TRUE(world.Destroy(old));
  EXPECT_FALSE(world.Alive(old));
  EXPECT_FALSE(world.Destroy(old));  // twice: rejected, nothing happens

  const Entity reused = world.Create();
  EXPECT_EQ(reused.index, old.index);  // the index comes back...
  EXPECT_NE(reused.generation, old.generation);  // ...with a new generation
  world.Add<Position>(reused, Position{2});

  EXPECT_EQ(world.Get<Position>(old), nullptr);  // the stale handle sees nothing
  EXPECT_FALSE(world.Has<Position>(old));
  EXPECT_FALSE(world.Remove<Position>(old));
  EXPECT_FALSE(world.Destroy(old));
  ASSERT_NE(world.Get<Position>(reused), nullptr);
  EXPECT_EQ(world.Get<Position>(reused)->x, 2);
  EXPECT_TRUE(world.Alive(reused));
}

TEST(World, AddGetRemoveKeepOtherComponentsIntact) {
  World world;
  std::vector<Entity> e;
  for (int i = 0; i < 5; ++i) {
    e.push_back(world.Create());
    world.Add<Position>(e.back(), Position{double(i)});
  }
  world.Add<Velocity>(e[2], Velocity{7});
  EXPECT_EQ(world.Count<Position>(), 5);
  EXPECT_EQ(world.Count<Velocity>(), 1);
  EXPECT_EQ(world.Count<Tag>(), 0);
  EXPECT_EQ(world.Get<Tag>(e[0]), nullptr);  // a type never added: no pool, no crash

  ASSERT_TRUE(world.Remove<Position>(e[1]));  // the last one moves into its slot
  EXPECT_FALSE(world.Remove<Position>(e[1]));
  EXPECT_EQ(world.Count<Position>(), 4);
  for (int i : {0, 2, 3, 4}) {
    ASSERT_NE(world.Get<Position>(e[i]), nullptr) << i;
    EXPECT_EQ(world.Get<Position>(e[i])->x, i);
  }
  EXPECT_EQ(world.Get<Velocity>(e[2])->v, 7);

  // Add on an entity that has the component replaces it.
  world.Add<Position>(e[3], Position{30});
  EXPECT_EQ(world.Count<Position>(), 4);
  EXPECT_EQ(world.Get<Position>(e[3])->x, 30);

  // Destroy removes every component of the entity.
  ASSERT_TRUE(world.Destroy(e[2]));
  EXPECT_EQ(world.Count<Position>(), 3);
  EXPECT_EQ(world.Count<Velocity>(), 0);
}

TEST(World, EachVisitsEntitiesWithEveryListedComponent) {
  World world;
  std::vector<Entity> e;
  for (int i = 0; i < 6; ++i) {
    e.push_back(world.Create());
    world.Add<Position>(e.back(), Position{double(i)});
    if (i % 2 == 0) world.Add<Velocity>(e.back(), Velocity{double(10 * i)});
  }
  std::vector<uint32_t> seen;
  world.Each<Position, Velocity>([&](Entity entity, Position& p, Velocity& v) {
    seen.push_back(entity.index);
    p.x += v.v;  // writing the iterated components in place is fine
  });
  EXPECT_EQ(seen, (std::vector<uint32_t>{e[0].index, e[2].index, e[4].index}));
  EXPECT_EQ(world.Get<Position>(e[2])->x, 22);
  EXPECT_EQ(world.Get<Position>(e[1])->x, 1);

  int count = 0;
  world.Each<Position>([&](Entity, Position&) { ++count; });
  EXPECT_EQ(count, 6);
  world.Each<Tag>([&](Entity, Tag&) { ADD_FAILURE() << "no Tag pool"; });
}

TEST(World, EachAllowsChangesToOtherComponentTypes) {
  World world;
  for (int i = 0; i < 4; ++i) world.Add<Position>(world.Create(), Position{double(i)});
  int visited = 0;
  world.Each<Position>([&](Entity entity, Position&) {
    ++visited;
    world.Add<Velocity>(entity, Velocity{1});  // another type: safe
    world.Add<Tag>(world.Create());            // new entities and new pools: safe
  });
  EXPECT_EQ(visited, 4);
  EXPECT_EQ(world.Count<Velocity>(), 4);
  EXPECT_EQ(world.Count<Tag>(), 4);
  // After the iteration the pools are unlocked again.
  world.Add<Position>(world.Create(), Position{9});
  EXPECT_EQ(world.Count<Position>(), 5);
}

using WorldDeathTest = ::testing::Test;

TEST(WorldDeathTest, AddingTheIteratedTypeDuringEachIsAsserted) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  World world;
  world.Add<Position>(world.Create(), Position{1});
  EXPECT_DEATH(world.Each<Position>([&](Entity, Position&) {
    world.Add<Position>(world.Create(), Position{2});
  }),
               "while iterating");
}

TEST(WorldDeathTest, RemovingTheIteratedTypeDuringEachIsAsserted) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  World world;
  world.Add<Position>(world.Create(), Position{1});
  world.Add<Position>(world.Create(), Position{2});
  EXPECT_DEATH(world.Each<Position>([&](Entity e, Position&) { world.Remove<Position>(e); }),
               "while iterating");
}

TEST(WorldDeathTest, DestroyingAnIteratedEntityIsAsserted) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  World world;
  const Entity a = world.Create();
  world.Add<Position>(a, Position{1});
  world.Add<Velocity>(a, Velocity{1});
  auto destroy = [&](Entity e, Position&, Velocity&) { world.Destroy(e); };
  auto iterate = [&] { world.Each<Position, Velocity>(destroy); };
  EXPECT_DEATH(iterate(), "being iterated");
}

TEST(WorldDeathTest, AddOnAStaleEntityIsAsserted) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  World world;
  const Entity a = world.Create();
  world.Destroy(a);
  EXPECT_DEATH(world.Add<Position>(a, Position{1}), "stale");
}

TEST(World, SeveralWorldsAreIndependent) {
  World a, b;
  const Entity ea = a.Create();
  a.Add<Position>(ea, Position{1});
  const Entity eb = b.Create();  // same index and generation as ea, another world
  EXPECT_EQ(ea, eb);
  EXPECT_EQ(b.Get<Position>(eb), nullptr);
  b.Add<Position>(eb, Position{2});
  EXPECT_EQ(a.Get<Position>(ea)->x, 1);
  EXPECT_EQ(b.Get<Position>(eb)->x, 2);
}

// Random creates, destroys, adds and removes against a plain map model.
TEST(World, MatchesAReferenceModelUnderRandomOperations) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    World world;
    std::vector<Entity> live, dead;
    std::map<std::pair<uint32_t, uint32_t>, double> model;  // (index, generation) -> x
    for (int step = 0; step < 2000; ++step) {
      const int op = std::uniform_int_distribution<int>(0, 9)(rng);
      if (op < 3 || live.empty()) {
        live.push_back(world.Create());
      } else {
        const size_t k = std::uniform_int_distribution<size_t>(0, live.size() - 1)(rng);
        const Entity e = live[k];
        if (op == 3) {
          ASSERT_TRUE(world.Destroy(e));
          model.erase({e.index, e.generation});
          dead.push_back(e);
          live.erase(live.begin() + static_cast<long>(k));
        } else if (op < 7) {
          const double x = double(step);
          world.Add<Position>(e, Position{x});
          model[{e.index, e.generation}] = x;
        } else {
          const bool had = model.erase({e.index, e.generation}) > 0;
          ASSERT_EQ(world.Remove<Position>(e), had);
        }
      }
    }
    ASSERT_EQ(world.size(), static_cast<int>(live.size()));
    ASSERT_EQ(world.Count<Position>(), static_cast<int>(model.size()));
    for (const Entity& e : live) {
      auto it = model.find({e.index, e.generation});
      const Position* p = world.Get<Position>(e);
      ASSERT_EQ(p != nullptr, it != model.end());
      if (p != nullptr) {
        ASSERT_EQ(p->x, it->second);
      }
    }
    for (const Entity& e : dead) {
      ASSERT_FALSE(world.Alive(e));
      ASSERT_EQ(world.Get<Position>(e), nullptr);
    }
    // Each visits exactly the model's entries.
    size_t visited = 0;
    world.Each<Position>([&](Entity e, Position& p) {
      ++visited;
      auto it = model.find({e.index, e.generation});
      ASSERT_NE(it, model.end());
      EXPECT_EQ(p.x, it->second);
    });
    EXPECT_EQ(visited, model.size());
  }
}

}  // namespace
}  // namespace reach
