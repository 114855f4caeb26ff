// Shared by the libFuzzer targets: a reader that turns the fuzzer's bytes
// into doubles (any bit pattern, edge values, or values in a range), and a
// check that reports what broke before aborting (libFuzzer then saves the
// input as crash-*).
//
// Encoding, so that tests/fuzz/make_seeds.py can write meaningful seeds:
//   Byte():   one byte, 0 once the input is used up.
//   Any(lo, hi): a tag byte t, then
//     t <  32: 8 bytes, a little-endian double taken bit for bit (NaN, Inf,
//              subnormals, exact decimals);
//     t <  64: 1 byte, an index into kSpecial (mod its size);
//     else:    4 bytes, a little-endian u32 f; lo + (hi - lo) f / (2^32 - 1).
//   Finite(lo, hi): Any(lo, hi) folded into [lo, hi] when it is outside.
//   Vector(lo, hi): three Any(lo, hi), x, y, z.
//   Rotation(): a kind byte k (mod 4), then
//     k == 0:  nothing, the identity;
//     k == 1:  four Any(-1, 1) (w, x, y, z) taken as they are: mostly not
//              unit, NaN, infinite or zero;
//     else:    four Finite(-1, 1), normalized (the identity when their
//              norm is below 1e-3).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reach::fuzz {

// Set by a fuzzer to print the decoded case when a check fails.
inline void (*g_print_case)() = nullptr;

[[noreturn]] inline void CheckFailed(const char* file, int line, const char* cond,
                                     const char* format, ...)
    __attribute__((format(printf, 4, 5)));
[[noreturn]] inline void CheckFailed(const char* file, int line, const char* cond,
                                     const char* format, ...) {
  std::fprintf(stderr, "%s:%d: FUZZ_CHECK(%s) failed: ", file, line, cond);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fputc('\n', stderr);
  if (g_print_case != nullptr) g_print_case();
  std::abort();
}

// Like assert, kept in every build, with a printf message of the values.
#define FUZZ_CHECK(cond, ...)                                                   \
  do {                                                                          \
    if (!(cond)) ::reach::fuzz::CheckFailed(__FILE__, __LINE__, #cond, __VA_ARGS__); \
  } while (false)

// REACH_FUZZ_TRACE=1 in the environment: the fuzzers print each operation
// (to replay a crash-* input and see what it did).
inline bool TraceOn() {
  static const bool on = std::getenv("REACH_FUZZ_TRACE") != nullptr;
  return on;
}
#define FUZZ_TRACE(...)                                               \
  do {                                                                \
    if (::reach::fuzz::TraceOn()) std::fprintf(stderr, __VA_ARGS__); \
  } while (false)

// REACH_FUZZ_SKIP_OPEN=1: the fuzzers skip the input classes of the findings
// still open in the code under test (tests/fuzz/open/, each fuzzer says which
// class it skips), so that a bounded run looks past them instead of stopping
// at the first. scripts/fuzz.sh sets it for the timed runs, never for the
// corpus replays; REACH_FUZZ_OPEN=1 there fuzzes without it.
inline bool SkipOpenFindings() {
  static const bool skip = std::getenv("REACH_FUZZ_SKIP_OPEN") != nullptr;
  return skip;
}

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Values where code tends to break: signed zeros, the angles a limb's maths
// special-cases, the ends of the double range, reach bounds of the default arm.
inline constexpr std::array<double, 32> kSpecial = {
    0.0,     -0.0,    1.0,     -1.0,    3.141592653589793, -3.141592653589793,
    1.5707963267948966, -1.5707963267948966, 6.283185307179586, 0.5,
    1e-300,  -1e-300, 1e300,   -1e300,
    std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
    std::numeric_limits<double>::epsilon(), 1.0 - std::numeric_limits<double>::epsilon() / 2,
    1.0 + std::numeric_limits<double>::epsilon(), kNaN, kInf, -kInf,
    1e-9,    1e-12,   0.56,    0.30,    0.26,    0.04, 1e-6, 3.1415916535897934};

class FuzzReader {
 public:
  FuzzReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }
  size_t remaining() const { return size_ - pos_; }

  uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  bool Bool() { return (Byte() & 1) != 0; }
  uint32_t U32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(Byte()) << (8 * i);
    return v;
  }
  uint64_t U64() {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(Byte()) << (8 * i);
    return v;
  }
  // An integer in [lo, hi] (hi - lo < 2^32).
  int Int(int lo, int hi) {
    const uint64_t span = static_cast<uint64_t>(static_cast<int64_t>(hi) - lo) + 1;
    const uint64_t raw = span <= 256 ? Byte() : U32();
    return static_cast<int>(lo + static_cast<int64_t>(raw % span));
  }
  double Raw() { return std::bit_cast<double>(U64()); }

  double Any(double lo, double hi) {
    const uint8_t tag = Byte();
    if (tag < 32) return Raw();
    if (tag < 64) return kSpecial[Byte() % kSpecial.size()];
    const double f = static_cast<double>(U32()) / 4294967295.0;
    return lo + (hi - lo) * f;
  }
  // Always finite, within [lo, hi].
  double Finite(double lo, double hi) {
    const double v = Any(lo, hi);
    if (v >= lo && v <= hi) return v;
    if (!std::isfinite(v)) return lo;
    const double r = std::fmod(std::abs(v), hi - lo);
    return std::isfinite(r) ? lo + r : lo;
  }
  // Three Any(lo, hi), x then y then z.
  Eigen::Vector3d Vector(double lo, double hi) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = Any(lo, hi);
    return v;
  }
  // Values are read into locals first: the order of a constructor's
  // arguments is unspecified, the order of an input's bytes is not.
  Eigen::Quaterniond Rotation() {
    const uint8_t kind = Byte() % 4;
    if (kind == 0) return Eigen::Quaterniond::Identity();
    double c[4];
    for (double& x : c) x = kind == 1 ? Any(-1, 1) : Finite(-1, 1);
    const Eigen::Quaterniond q(c[0], c[1], c[2], c[3]);
    if (kind == 1) return q;
    return q.norm() > 1e-3 ? q.normalized() : Eigen::Quaterniond::Identity();
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace reach::fuzz
