// The id of a body of a PhysicsWorld (physics_world.h), on its own so that
// a HandTarget can name the body it rides on without the whole physics API.
#pragma once

#include <cstdint>

namespace reach {

// index + generation; a default id is invalid.
struct PhysicsBodyId {
  uint32_t index = 0;
  uint32_t generation = 0;  // 0 never names a body
  bool valid() const { return generation != 0; }
  friend bool operator==(PhysicsBodyId, PhysicsBodyId) = default;
};

}  // namespace reach
