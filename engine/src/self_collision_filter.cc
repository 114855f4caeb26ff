#include "self_collision_filter.h"

#include <algorithm>
#include <vector>

#include "collision_narrow_phase.h"

namespace reach::collision_detail {
namespace {

// Number of part-carrying bones strictly between bones i and j on the
// skeleton path, or -1 when they are in different trees.
int CarriersBetween(std::span<const int> parents, const std::vector<bool>& carries, int i, int j) {
  std::vector<int> up_i;
  for (int b = i; b >= 0; b = parents[static_cast<size_t>(b)]) up_i.push_back(b);
  int count = 0;
  int lca = -1;
  for (int b = j; b >= 0; b = parents[static_cast<size_t>(b)]) {
    if (std::find(up_i.begin(), up_i.end(), b) != up_i.end()) {
      lca = b;
      break;
    }
    if (b != j && carries[static_cast<size_t>(b)]) ++count;
  }
  if (lca < 0) return -1;
  for (const int b : up_i) {
    if (b == lca) break;
    if (b != i && carries[static_cast<size_t>(b)]) ++count;
  }
  if (lca != i && lca != j && carries[static_cast<size_t>(lca)]) ++count;
  return count;
}

// The skeleton rules: same bone, adjacency by part-carrying hops, overlap in
// the rest pose.
void ApplySkeletonRules(std::span<const int> parents, const SelfCollisionFilter& filter,
                        Body* body) {
  const int n = body->PartCount();
  std::vector<bool> carries(parents.size(), false);
  for (const Part& part : body->parts) carries[static_cast<size_t>(part.bone)] = true;
  body->filter.assign(static_cast<size_t>(n * n), SelfPairState::kTested);
  const double threshold = filter.rest_clearance + kContactTolerance;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Part& pi = body->parts[static_cast<size_t>(i)];
      const Part& pj = body->parts[static_cast<size_t>(j)];
      SelfPairState s = SelfPairState::kTested;
      if (i == j || pi.bone == pj.bone) {
        s = SelfPairState::kSameBone;
      } else if (j < i) {
        s = body->filter[static_cast<size_t>(j * n + i)];  // symmetric
      } else {
        const int between = CarriersBetween(parents, carries, pi.bone, pj.bone);
        Hit hit;
        if (between >= 0 && between + 1 <= filter.adjacent_hops) {
          s = SelfPairState::kAdjacent;
        } else if (filter.exclude_rest_overlaps &&
                   TestPartPart(pi, body->poses[static_cast<size_t>(i)], pj,
                                body->poses[static_cast<size_t>(j)], threshold, &hit)) {
          s = SelfPairState::kRestOverlap;
        }
      }
      body->filter[static_cast<size_t>(i * n + j)] = s;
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
        const auto ij = static_cast<size_t>(i * n + j), ji = static_cast<size_t>(j * n + i);
        if (body->filter[ij] == SelfPairState::kSameBone) continue;
        body->filter[ij] = body->filter[ji] = SelfPairState::kDisabledByUser;
      }
    }
  }
  return true;
}

}  // namespace

bool DecideSelfPairs(std::span<const int> parents, const SelfCollisionFilter& filter, Body* body,
                     int* tested_pairs) {
  ApplySkeletonRules(parents, filter, body);
  if (!ApplyIgnoredPairs(filter, body)) return false;
  const int n = body->PartCount();
  body->state = body->filter;
  body->tested.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (body->state[static_cast<size_t>(i * n + j)] == SelfPairState::kTested) {
        body->tested[static_cast<size_t>(i)] |= uint64_t{1} << j;
        if (i < j) ++*tested_pairs;
      }
    }
  }
  return true;
}

}  // namespace reach::collision_detail
