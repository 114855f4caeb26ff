// Seeded random values and rotation distances shared by the tests and the
// benchmarks: every test prints or fixes its seed, so a failure reruns.
//
// Header-only.
#pragma once

#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reach::testing {

// Uniform in [lo, hi).
inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A rotation uniform over SO(3): a normal 4-vector, normalized.
inline Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized();
}

// The angle of the rotation taking a to b, rad in [0, pi] (Eigen's
// angularDistance: an atan2, exact near 0 and pi).
inline double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

}  // namespace reach::testing
