// The compiler and flags that built reach_bench, added to Google Benchmark's
// context so that the JSON (and docs/perf.md's header) says what was timed.
#include <benchmark/benchmark.h>

namespace {

#if defined(__clang__)
constexpr const char* kCompiler = "Clang " __clang_version__;
#elif defined(__GNUC__)
constexpr const char* kCompiler = "GCC " __VERSION__;
#else
constexpr const char* kCompiler = "unknown";
#endif

// Runs before benchmark_main's Initialize: AddCustomContext only fills a map.
const bool kContextAdded = [] {
  benchmark::AddCustomContext("compiler", kCompiler);
  benchmark::AddCustomContext("build_flags", REACH_BENCH_BUILD_FLAGS);
  return true;
}();

}  // namespace
