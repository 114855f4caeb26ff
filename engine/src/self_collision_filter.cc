#include "self_collision_filter.h"

#include <algorithm>
#include <vector>

#include "collision_narrow_phase.h"

namespace reach::collision_detail {

int CarriersBetween(const Body& body, int i, int j) {
  // The lowest common ancestor, walking the deeper bone up.
  int a = i, b = j;
  while (a != b && a >= 0 && b >= 0) {
    const int da = body.depth[static_cast<size_t>(a)], db = body.depth[static_cast<size_t>(b)];
    if (da >= db) a = body.parents[static_cast<size_t>(a)];
    if (db >= da) b = body.parents[static_cast<size_t>(b)];
  }
  if (a != b || a < 0) return -1;
  const int lca = a;
  int count = 0;
  for (const int from : {i, j}) {
    for (int k = from; k != lca; k = body.parents[static_cast<size_t>(k)]) {
      if (k != from && body.carries[static_cast<size_t>(k)] != 0) ++count;
    }
  }
  if (lca != i && lca != j && body.carries[static_cast<size_t>(lca)] != 0) ++count;
  return count;
}

SelfPairState SkeletonPairState(const Body& body, const Part& a, const Part& b) {
  if (a.bone == b.bone) return SelfPairState::kSameBone;
  const int between = CarriersBetween(body, a.bone, b.bone);
  if (between >= 0 && between + 1 <= body.adjacent_hops) return SelfPairState::kAdjacent;
  return SelfPairState::kTested;
}

namespace {

// The skeleton rules (same bone, adjacency by part-carrying hops) and
// overlap in the rest pose.
void ApplySkeletonRules(const SelfCollisionFilter& filter, Body* body) {
  const int n = body->PartCount();
  body->filter.assign(PairIndex(kMaxBodyParts, 0), SelfPairState::kTested);
  const double threshold = filter.rest_clearance + kContactTolerance;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Part& pi = body->parts[static_cast<size_t>(i)];
      const Part& pj = body->parts[static_cast<size_t>(j)];
      SelfPairState s = SelfPairState::kTested;
      if (i == j) {
        s = SelfPairState::kSameBone;
      } else if (j < i) {
        s = body->filter[PairIndex(j, i)];  // symmetric
      } else {
        s = SkeletonPairState(*body, pi, pj);
        Hit hit;
        if (s == SelfPairState::kTested && filter.exclude_rest_overlaps &&
            TestPartPart(pi, body->poses[static_cast<size_t>(i)], pj,
                         body->poses[static_cast<size_t>(j)], threshold, &hit)) {
          s = SelfPairState::kRestOverlap;
        }
      }
      body->filter[PairIndex(i, j)] = s;
    }
  }
}

// The user's pairs by name. False when a name matches no part.
bool ApplyIgnoredPairs(const SelfCollisionFilter& filter, Body* body) {
  const int n = body->PartCount();
  for (const auto& [name_a, name_b] : filter.ignored_pairs) {
    bool found_a = false, found_b = false;
    for (int i = 0; i < n; ++i) found_a |= body->parts[static_cast<size_t>(i)].name == name_a;
    for (int j = 0; j < n; ++j) found_b |= body->parts[static_cast<size_t>(j)].name == name_b;
    if (!found_a || !found_b) return false;
    for (int i = 0; i < n; ++i) {
      if (body->parts[static_cast<size_t>(i)].name != name_a) continue;
      for (int j = 0; j < n; ++j) {
        if (body->parts[static_cast<size_t>(j)].name != name_b) continue;
        const size_t ij = PairIndex(i, j), ji = PairIndex(j, i);
        if (body->filter[ij] == SelfPairState::kSameBone) continue;
        body->filter[ij] = body->filter[ji] = SelfPairState::kDisabledByUser;
      }
    }
  }
  return true;
}

}  // namespace

bool DecideSelfPairs(const SelfCollisionFilter& filter, Body* body, int* tested_pairs) {
  ApplySkeletonRules(filter, body);
  if (!ApplyIgnoredPairs(filter, body)) return false;
  const int n = body->PartCount();
  body->state = body->filter;
  body->tested.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (body->state[PairIndex(i, j)] == SelfPairState::kTested) {
        body->tested[static_cast<size_t>(i)] |= uint64_t{1} << j;
        if (i < j) ++*tested_pairs;
      }
    }
  }
  return true;
}

}  // namespace reach::collision_detail
