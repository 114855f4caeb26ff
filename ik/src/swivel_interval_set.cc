// The swivel interval sets' operations (swivel_interval_set.h).
#include "swivel_interval_set.h"

#include <array>
#include <cstddef>
#include <initializer_list>

#include "reach/ik/math.h"

namespace reach {

bool SwivelIntervalSet::Contains(double phi) const {
  for (int i = 0; i < count; ++i) {
    if (phi < items[static_cast<size_t>(i)].lo) return false;  // sorted
    if (phi <= items[static_cast<size_t>(i)].hi) return true;
  }
  return false;
}

namespace ik_detail {

void Append(SwivelIntervalSet* set, double lo, double hi) {
  if (set->count > 0 && lo <= set->items[set->count - 1].hi) {
    set->items[set->count - 1].hi = std::max(set->items[set->count - 1].hi, hi);
  } else if (set->count == kMaxSwivelIntervals) {
    set->items[set->count - 1].hi = hi;  // full: bridge the gap (keeps every valid phi)
  } else {
    set->items[set->count++] = SwivelInterval{lo, hi};
  }
}

void Whole(double lo, double hi, SwivelIntervalSet* set) {
  set->count = 0;
  Append(set, lo, hi);
}

void Pad(double lo, double hi, SwivelIntervalSet* set) {
  const double pad = PadOf(lo, hi);
  int kept = 0;
  for (int i = 0; i < set->count; ++i) {
    const SwivelInterval& it = set->items[static_cast<size_t>(i)];
    const double a = std::max(lo, it.lo - pad), b = std::min(hi, it.hi + pad);
    if (!(a <= b)) continue;
    if (kept > 0 && a <= set->items[static_cast<size_t>(kept - 1)].hi) {
      set->items[static_cast<size_t>(kept - 1)].hi = b;
    } else {
      set->items[static_cast<size_t>(kept++)] = SwivelInterval{a, b};
    }
  }
  set->count = kept;
}

// A swivel and its turn by 2 pi are the same pose: over a range of a full
// turn or more, whatever the set holds it also holds one turn over, within
// [lo, hi]. The analysis alone can disagree at the two ends of the range
// where a limit is met tangentially (a valid set of one point at lo).
void WrapTurns(double lo, double hi, SwivelIntervalSet* set) {
  if (!(hi - lo >= 2 * kPi) || set->count == 0) return;
  std::array<SwivelInterval, 3 * kMaxSwivelIntervals> all;
  size_t n = 0;
  for (int i = 0; i < set->count; ++i) {
    const SwivelInterval& it = set->items[static_cast<size_t>(i)];
    for (const double shift : {-2 * kPi, 0.0, 2 * kPi}) {
      const double a = std::max(lo, it.lo + shift), b = std::min(hi, it.hi + shift);
      if (a <= b) all[n++] = SwivelInterval{a, b};
    }
  }
  std::sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n),
            [](const SwivelInterval& x, const SwivelInterval& y) { return x.lo < y.lo; });
  set->count = 0;
  for (size_t i = 0; i < n; ++i) Append(set, all[i].lo, all[i].hi);
}

void Intersect(const SwivelIntervalSet& a, const SwivelIntervalSet& b, SwivelIntervalSet* out) {
  SwivelIntervalSet r;
  int i = 0, j = 0;
  while (i < a.count && j < b.count) {
    const double lo = std::max(a.items[i].lo, b.items[j].lo);
    const double hi = std::min(a.items[i].hi, b.items[j].hi);
    if (lo <= hi) Append(&r, lo, hi);
    if (a.items[i].hi < b.items[j].hi) {
      ++i;
    } else {
      ++j;
    }
  }
  *out = r;
}

// The union of two sorted sets (past kMaxSwivelIntervals pieces Append
// bridges a gap, which only adds).
void Unite(const SwivelIntervalSet& a, const SwivelIntervalSet& b, SwivelIntervalSet* out) {
  if (b.count == 0) {
    if (out != &a) *out = a;
    return;
  }
  SwivelIntervalSet r;
  int i = 0, j = 0;
  while (i < a.count || j < b.count) {
    const bool from_a = j == b.count || (i < a.count && a.items[i].lo <= b.items[j].lo);
    const SwivelInterval& it = from_a ? a.items[i++] : b.items[j++];
    Append(&r, it.lo, it.hi);
  }
  *out = r;
}

}  // namespace ik_detail
}  // namespace reach
