// The runs reach_continuity measures (main.cc lists them).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "measure.h"

namespace reach::continuity {

struct Options {
  double dt = 1.0 / 60.0;
  int max_ticks = 0;        // > 0: each case stops after this many ticks (a smoke test)
  int sweep_ticks = 100000;  // the random sweep's ticks, over both rigs
  uint64_t seed = 1;
  bool paper = false;  // the paper's one-shot search (ReachSettings::continuity off)
  int trace_from = 1, trace_to = 0;  // --trace FROM:TO, ticks
};

struct Case {
  std::string name;
  bool scene = false;     // a shipped scene: its thresholds are CI's (--check)
  bool tracking = false;  // its lag counts
  std::function<void(const Options&, Result*)> run;
};

// Every case: the shipped scenes (when reach::scene is built), the built-in
// character's reaches at a table and a shelf, the seeded random sweep of
// continuous target paths on both rigs, and tracking a moving target.
std::vector<Case> AllCases();

}  // namespace reach::continuity
