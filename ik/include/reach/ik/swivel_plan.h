// Looking ahead along a goal path that is known in advance (a reach motion,
// paper "Animating Reaching Motions"): the swivel trajectory that stays on
// valid swivels all the way, turning at most `rate`, and as near the
// preferred swivel as the limits and obstacles let it (DESIGN.md "Over
// time": continuity before the best swivel of one tick). The paper's search
// takes the valid swivel nearest the preferred one at each frame, which can
// be a dead end that closes a few frames later, leaving a jump to the other
// side as the only way on; the plan sees the dead end coming. Where no
// trajectory exists at the motion's own speed, the plan slows the hand down
// (SwivelPlan::speed) for as long as the elbow needs to get across.
//
// The path is sampled at motion times t_0 < t_1 < ... (t_0: now, at
// `start`), swivels on a grid of `bins` over [min, max]. Two oracles say
// which cells are valid: `limits` (called for every cell, so it should be
// cheap, e.g. from ComputeSwivelIntervals) and `check` (collisions; called
// only for the cells of a candidate path, which is then replanned around
// those found blocked, up to `max_checks` calls). A blocked cell is taken to
// lie in an interval of blocked swivels (an obstacle blocks an arc of the
// elbow's circle), whose ends are found by bisection. Cells left unchecked
// when the budget runs out count as free: the tick checks what it takes.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "reach/ik/function_ref.h"

namespace reach {

inline constexpr int kMaxPlanSamples = 48;
inline constexpr int kMaxPlanBins = 64;

enum class CellState : uint8_t {
  kInvalid,  // the goal cannot be taken at this swivel
  kSoft,     // only with the hand's orientation given way toward the held one
  kValid,
};

struct SwivelPlanParams {
  double min = 0, max = 0;  // swivel range, rad, min < max
  double preferred = 0;     // rad, within [min, max]
  double rate = 0;          // rad/s, the fastest the swivel may turn, > 0
  int bins = 37;            // grid points over [min, max], 2..kMaxPlanBins
  int max_checks = 240;     // calls of `check` at most, >= 0
  // Cost weights: a second spent waiting (the hand slowed), a radian-second
  // off the preferred swivel, a radian turned, a second on soft cells.
  double wait_cost = 50, deviation_cost = 1, turn_cost = 0.05, soft_cost = 2;
};
bool IsValid(const SwivelPlanParams& params);

enum class [[nodiscard]] PlanStatus : uint8_t {
  kComplete,      // a path over every sample
  kPartial,       // a path up to a sample after which nothing is valid: SwivelPlan::count
  kInvalidInput,  // times not increasing or not finite, too many, bad params or start
};
const char* ToString(PlanStatus status);  // "complete", "partial", "invalid_input"

struct SwivelPlan {
  int count = 0;  // samples the path covers (the first is the start)
  std::array<double, kMaxPlanSamples> time{};    // motion time of each sample, s
  std::array<double, kMaxPlanSamples> swivel{};  // the swivel planned there, rad
  // The motion's speed on segment [k, k + 1] as a fraction of its own
  // (<= 1): below 1 the elbow needs more time than the motion gives.
  std::array<double, kMaxPlanSamples> speed{};
  std::array<CellState, kMaxPlanSamples> state{};  // the cell's state (kValid or kSoft)

  bool empty() const { return count == 0; }
  // The planned swivel at motion time t (linear between samples, held past the ends).
  double SwivelAt(double t) const;
  // The speed limit on the segment holding t (1 past the ends).
  double SpeedAt(double t) const;
  // The highest speed at motion time t from which the motion can still slow
  // down to every later segment's limit before it starts, changing its speed
  // by at most `change` per second (> 0): min over segments k from t on of
  // sqrt(speed_k^2 + 2 change (time_k - t)).
  double SpeedAllowed(double t, double change) const;
};

// Scratch a plan needs, sized for kMaxPlanSamples x kMaxPlanBins (a plan
// allocates nothing).
struct SwivelPlanScratch {
  std::array<CellState, kMaxPlanSamples * kMaxPlanBins> limits{};
  std::array<uint8_t, kMaxPlanSamples * kMaxPlanBins> checked{};  // 0 unknown, 1 free, 2 blocked
  std::array<double, kMaxPlanSamples * kMaxPlanBins> cost{};
  std::array<int16_t, kMaxPlanSamples * kMaxPlanBins> from{};
};

using CellOracle = FunctionRef<CellState(int sample, double swivel)>;
using CellCheck = FunctionRef<bool(int sample, double swivel)>;

// `times`: the motion times of the samples (times[0] now); `start`: the
// swivel now (need not be on the grid or within the range: it is the first
// sample's). `check` may be empty (no collisions to test).
PlanStatus PlanSwivels(std::span<const double> times, double start, const SwivelPlanParams& params,
                       CellOracle limits, CellCheck check, SwivelPlanScratch* scratch,
                       SwivelPlan* out);

}  // namespace reach
