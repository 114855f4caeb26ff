#include "reach/ik/weight.h"

#include <algorithm>
#include <cmath>

namespace reach {

const char* ToString(WeightKind kind) {
  switch (kind) {
    case WeightKind::kQuadratic: return "quadratic";
    case WeightKind::kSmoothstep: return "smoothstep";
    case WeightKind::kConstant: return "constant";
    case WeightKind::kCustom: return "custom";
  }
  return "unknown";
}

const char* ToString(WeightStatus status) {
  switch (status) {
    case WeightStatus::kOk: return "ok";
    case WeightStatus::kInvalidInput: return "invalid_input";
    case WeightStatus::kInvalidOutput: return "invalid_output";
  }
  return "unknown";
}

double QuadraticWeight(double d, double a, double k) {
  if (d < 0) return 0;
  if (d > a / std::sqrt(k)) return 1;
  // k (d / a)^2, the paper's k d^2 / a^2 without its squares: for an arm
  // length below ~1e-154 d^2 and a^2 underflow and the quotient was 0 / 0.
  // On [0, a / sqrt(k)] d / a is at most 1 / sqrt(k), so nothing overflows.
  const double x = d / a;
  return k * (x * x);
}

bool IsValid(const WeightFunction& f) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  switch (f.kind) {
    case WeightKind::kQuadratic: return positive(f.arm_length) && positive(f.k);
    case WeightKind::kSmoothstep: return positive(f.arm_length);
    case WeightKind::kConstant:
      return std::isfinite(f.constant) && f.constant >= 0 && f.constant <= 1;
    case WeightKind::kCustom: return static_cast<bool>(f.custom);
  }
  return false;
}

WeightStatus EvaluateWeight(const WeightFunction& f, double d, double* u) {
  *u = 0;
  if (!std::isfinite(d) || !IsValid(f)) return WeightStatus::kInvalidInput;
  double value = 0;
  switch (f.kind) {
    case WeightKind::kQuadratic:
      value = QuadraticWeight(d, f.arm_length, f.k);
      break;
    case WeightKind::kSmoothstep: {
      const double x = std::clamp(d / f.arm_length, 0.0, 1.0);
      value = x * x * (3.0 - 2.0 * x);
      break;
    }
    case WeightKind::kConstant:
      value = f.constant;
      break;
    case WeightKind::kCustom:
      value = f.custom(d);
      if (!std::isfinite(value)) return WeightStatus::kInvalidOutput;
      break;
  }
  *u = std::clamp(value, 0.0, 1.0);
  return WeightStatus::kOk;
}

PostureStatus InterpBehavior(const Posture& init, const Posture& behavior, double u,
                             Posture* out) {
  return Lerp(init, behavior, u, out);
}

}  // namespace reach
