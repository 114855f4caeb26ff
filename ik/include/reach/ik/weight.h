// The weight function of the overall method (paper "Overall Method"):
// p_bh = interp(p_init, p_B, u), u = f_weight(d), where d is the distance
// from the shoulder to the target. Far targets take more of the behavior.
#pragma once

#include <cstdint>
#include <functional>

#include "reach/ik/posture.h"

namespace reach {

enum class WeightKind : uint8_t {
  kQuadratic,   // the paper's: 0 for d < 0, k d^2 / a^2 on [0, a / sqrt(k)], 1 beyond
  kSmoothstep,  // 3x^2 - 2x^3 with x = d / a clamped to [0, 1]: also f(0) = f'(0) = 0
  kConstant,    // `constant` for every d (1: the behavior always fully applied)
  kCustom,      // `custom(d)`, clamped to [0, 1]
};
const char* ToString(WeightKind kind);  // "quadratic", "smoothstep", "constant", "custom"

struct WeightFunction {
  WeightKind kind = WeightKind::kQuadratic;
  double arm_length = 0.56;  // a: the arm in full extension, m, > 0
  double k = 0.8;            // kQuadratic: f(a) = k; the paper takes it near 1 and <= 1; > 0
  double constant = 1.0;     // kConstant: u, in [0, 1]
  // kCustom: u of the distance d (m). Called on the tick path: it must not
  // allocate or throw. Calling a std::function allocates nothing.
  std::function<double(double d)> custom;
};

enum class [[nodiscard]] WeightStatus : uint8_t {
  kOk,
  kInvalidInput,   // d is NaN/Inf, or the parameters are out of range, or custom is empty
  kInvalidOutput,  // custom returned NaN/Inf
};
const char* ToString(WeightStatus status);  // "ok", "invalid_input", "invalid_output"

// The paper's f_weight(d) with arm length a and k; no checks. Computed as
// k (d / a)^2, so every positive finite a works (a^2 may underflow).
double QuadraticWeight(double d, double a, double k);

// True when the parameters that `f.kind` uses are in range.
bool IsValid(const WeightFunction& f);

// u = f(d) in [0, 1], written into *u. On failure *u = 0 (the initial posture).
WeightStatus EvaluateWeight(const WeightFunction& f, double d, double* u);

// p_bh = interp(p_init, p_B, u) (paper "Overall Method"): Lerp(p_init, p_B, u).
// p_init should set every joint: then the joints p_B does not set stay at
// p_init for every u. May alias either input; allocates nothing.
PostureStatus InterpBehavior(const Posture& init, const Posture& behavior, double u, Posture* out);

}  // namespace reach
