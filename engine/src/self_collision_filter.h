// The self-collision filter of a body (SelfCollisionFilter): which pairs of
// its parts the queries test, decided once in the rest pose.
#pragma once

#include <span>

#include "collision_internal.h"

namespace reach::collision_detail {

// Fills body->filter, body->state and body->tested from the body's parts at
// their rest poses (body->poses) and counts the tested pairs. Returns false
// when an ignored pair names no part (AddBody's kInvalidInput).
bool DecideSelfPairs(std::span<const int> parents, const SelfCollisionFilter& filter, Body* body,
                     int* tested_pairs);

}  // namespace reach::collision_detail
