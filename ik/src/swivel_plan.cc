#include "reach/ik/swivel_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reach/ik/math.h"

namespace reach {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint8_t kUnknown = 0, kFree = 1, kBlocked = 2;

bool NonNegative(double x) { return std::isfinite(x) && x >= 0; }

struct Grid {
  double min, step;
  int bins;
  double At(int j) const { return min + step * j; }
};

// One layer-by-layer pass over the usable cells. Returns the last sample
// with a finite cost (0 when not even sample 1 can be reached).
int Relax(std::span<const double> times, double start, const SwivelPlanParams& p, const Grid& g,
          SwivelPlanScratch* s) {
  const int k_count = static_cast<int>(times.size());
  auto edge = [&](double a, double b, double dt, CellState state) {
    const double turn = std::abs(b - a);
    const double need = std::max(dt, turn / p.rate);
    double c = p.wait_cost * (need - dt) + p.deviation_cost * std::abs(b - p.preferred) * need +
               p.turn_cost * turn;
    if (state == CellState::kSoft) c += p.soft_cost * need;
    return c;
  };
  int last = 0;
  for (int k = 1; k < k_count; ++k) {
    const double dt = times[k] - times[k - 1];
    bool any = false;
    for (int j = 0; j < g.bins; ++j) {
      const int cell = k * kMaxPlanBins + j;
      s->cost[cell] = kInf;
      s->from[cell] = -1;
      if (s->limits[cell] == CellState::kInvalid || s->checked[cell] == kBlocked) continue;
      const double phi = g.At(j);
      if (k == 1) {
        s->cost[cell] = edge(start, phi, dt, s->limits[cell]);
      } else {
        for (int i = 0; i < g.bins; ++i) {
          const double before = s->cost[(k - 1) * kMaxPlanBins + i];
          if (before == kInf) continue;
          const double c = before + edge(g.At(i), phi, dt, s->limits[cell]);
          if (c < s->cost[cell]) {
            s->cost[cell] = c;
            s->from[cell] = static_cast<int16_t>(i);
          }
        }
      }
      any = any || s->cost[cell] < kInf;
    }
    if (!any) break;
    last = k;
  }
  return last;
}

// The cheapest path ending at sample `last`, as grid indices (path[0] unused: the start).
void Backtrack(int last, const Grid& g, const SwivelPlanScratch& s, std::array<int, kMaxPlanSamples>* path) {
  int best = -1;
  double best_cost = kInf;
  for (int j = 0; j < g.bins; ++j) {
    const double c = s.cost[last * kMaxPlanBins + j];
    if (c < best_cost) {
      best_cost = c;
      best = j;
    }
  }
  for (int k = last; k >= 1; --k) {
    (*path)[static_cast<size_t>(k)] = best;
    best = s.from[k * kMaxPlanBins + best];
  }
}

// A blocked cell found: collisions block arcs of the elbow's circle, so the
// blocked cells of a sample are taken to be an interval, whose ends are found
// by bisection toward the nearest cells known to be usable (or the grid's
// ends); every cell in between is marked blocked without its own check.
// Returns the checks spent.
int MarkBlockedInterval(int k, int j, const Grid& g, CellCheck check, int budget,
                        SwivelPlanScratch* s) {
  const int row = k * kMaxPlanBins;
  auto usable_known = [&](int i) {
    return s->limits[row + i] == CellState::kInvalid || s->checked[row + i] == kFree;
  };
  int spent = 0;
  int ends[2] = {j, j};
  for (int side = 0; side < 2; ++side) {
    const int dir = side == 0 ? -1 : 1;
    int blocked = j;          // known blocked
    int free = j + dir;       // first cell past it known (or assumed) not blocked
    while (free >= 0 && free < g.bins && !usable_known(free) && s->checked[row + free] != kBlocked) {
      free += dir;
    }
    // Bisect the cells strictly between `blocked` and `free`.
    while (std::abs(free - blocked) > 1 && spent < budget) {
      const int mid = (blocked + free) / 2;
      ++spent;
      if (check(k, g.At(mid))) {
        s->checked[row + mid] = kFree;
        free = mid;
      } else {
        s->checked[row + mid] = kBlocked;
        blocked = mid;
      }
    }
    ends[side] = blocked;
  }
  for (int i = std::min(ends[0], ends[1]); i <= std::max(ends[0], ends[1]); ++i) {
    if (s->checked[row + i] == kUnknown) s->checked[row + i] = kBlocked;
  }
  return spent;
}

}  // namespace

bool IsValid(const SwivelPlanParams& p) {
  return IsFinite(p.min) && IsFinite(p.max) && p.min < p.max && IsFinite(p.preferred) &&
         p.preferred >= p.min && p.preferred <= p.max && std::isfinite(p.rate) && p.rate > 0 &&
         p.bins >= 2 && p.bins <= kMaxPlanBins && p.max_checks >= 0 && NonNegative(p.wait_cost) &&
         NonNegative(p.deviation_cost) && NonNegative(p.turn_cost) && NonNegative(p.soft_cost);
}

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kComplete: return "complete";
    case PlanStatus::kPartial: return "partial";
    case PlanStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

PlanStatus PlanSwivels(std::span<const double> times, double start, const SwivelPlanParams& params,
                       CellOracle limits, CellCheck check, SwivelPlanScratch* scratch,
                       SwivelPlan* out) {
  *out = SwivelPlan{};
  const int k_count = static_cast<int>(times.size());
  if (k_count < 2 || k_count > kMaxPlanSamples || !IsFinite(start) || !IsValid(params) ||
      !limits || scratch == nullptr) {
    return PlanStatus::kInvalidInput;
  }
  for (int k = 0; k < k_count; ++k) {
    if (!IsFinite(times[k]) || (k > 0 && !(times[k] > times[k - 1]))) return PlanStatus::kInvalidInput;
  }
  const Grid g{params.min, (params.max - params.min) / (params.bins - 1), params.bins};
  for (int k = 1; k < k_count; ++k) {
    for (int j = 0; j < g.bins; ++j) {
      const int cell = k * kMaxPlanBins + j;
      scratch->limits[cell] = limits(k, g.At(j));
      scratch->checked[cell] = kUnknown;
    }
  }
  // Plan, check the path's unknown cells, replan around the blocked ones.
  std::array<int, kMaxPlanSamples> path{};
  int checks = 0, last = 0;
  for (;;) {
    last = Relax(times, start, params, g, scratch);
    if (last == 0) break;
    Backtrack(last, g, *scratch, &path);
    bool blocked = false;
    for (int k = 1; k <= last && check && checks < params.max_checks; ++k) {
      const int cell = k * kMaxPlanBins + path[static_cast<size_t>(k)];
      if (scratch->checked[cell] != kUnknown) continue;
      ++checks;
      const int j = path[static_cast<size_t>(k)];
      if (check(k, g.At(j))) {
        scratch->checked[cell] = kFree;
        continue;
      }
      scratch->checked[cell] = kBlocked;
      blocked = true;
      checks += MarkBlockedInterval(k, j, g, check, params.max_checks - checks, scratch);
    }
    if (!blocked) break;
  }

  out->time[0] = times[0];
  out->swivel[0] = start;
  out->state[0] = CellState::kValid;
  out->count = last + 1;
  for (int k = 1; k <= last; ++k) {
    const int j = path[static_cast<size_t>(k)];
    out->time[static_cast<size_t>(k)] = times[k];
    out->swivel[static_cast<size_t>(k)] = g.At(j);
    out->state[static_cast<size_t>(k)] = scratch->limits[k * kMaxPlanBins + j];
    const double dt = times[k] - times[k - 1];
    const double turn = std::abs(out->swivel[static_cast<size_t>(k)] - out->swivel[static_cast<size_t>(k - 1)]);
    out->speed[static_cast<size_t>(k - 1)] = std::min(1.0, dt * params.rate / std::max(turn, 1e-300));
  }
  out->speed[static_cast<size_t>(last)] = 1.0;
  return last == k_count - 1 ? PlanStatus::kComplete : PlanStatus::kPartial;
}

double SwivelPlan::SwivelAt(double t) const {
  if (count == 0) return 0;
  if (!(t > time[0])) return swivel[0];
  for (int k = 1; k < count; ++k) {
    const size_t i = static_cast<size_t>(k);
    if (t < time[i]) {
      const double f = (t - time[i - 1]) / (time[i] - time[i - 1]);
      return swivel[i - 1] + f * (swivel[i] - swivel[i - 1]);
    }
  }
  return swivel[static_cast<size_t>(count - 1)];
}

double SwivelPlan::SpeedAt(double t) const {
  for (int k = 1; k < count; ++k) {
    const size_t i = static_cast<size_t>(k);
    if (t >= time[i - 1] && t < time[i]) return speed[i - 1];
  }
  return 1.0;
}

double SwivelPlan::SpeedAllowed(double t, double change) const {
  double allowed = 1.0;
  for (int k = 1; k < count; ++k) {
    const size_t i = static_cast<size_t>(k);
    if (time[i] <= t) continue;
    const double ahead = std::max(0.0, time[i - 1] - t);
    allowed = std::min(allowed, std::sqrt(speed[i - 1] * speed[i - 1] + 2.0 * change * ahead));
  }
  return allowed;
}

}  // namespace reach
