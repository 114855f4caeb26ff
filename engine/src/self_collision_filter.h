// The self-collision filter of a body (SelfCollisionFilter): which pairs of
// its parts the queries test, decided once in the rest pose, and for an
// attachment when it is attached.
#pragma once

#include "collision_internal.h"

namespace reach::collision_detail {

// Number of part-carrying bones strictly between bones i and j on the
// skeleton path, or -1 when they are in different trees. Allocates nothing.
int CarriersBetween(const Body& body, int i, int j);
// The skeleton's rules for two parts: kSameBone, kAdjacent (fewer than the
// body's adjacent_hops carriers between them) or kTested.
SelfPairState SkeletonPairState(const Body& body, const Part& a, const Part& b);

// Fills body->filter, body->state and body->tested from the body's parts at
// their rest poses (body->poses; depth and carries set) and counts the
// tested pairs. Returns false when an ignored pair names no part (AddBody's
// kInvalidInput).
bool DecideSelfPairs(const SelfCollisionFilter& filter, Body* body, int* tested_pairs);

}  // namespace reach::collision_detail
