// reach_continuity: how smooth the motion is, tick by tick, as an animator
// would judge it (DESIGN.md "Over time"). For every case it measures, at the
// engine's tick (--dt, 60 Hz):
//   joint    the largest change of a joint's local rotation in one tick, deg
//   elbow    the largest elbow displacement in one tick beyond the wrist's
//            own, cm (an arm carries its elbow with its hand; an elbow that
//            swings while the hand barely moves is the pop)
//   wrist    the largest wrist displacement in one tick, cm
//   beyond   the hand's displacement in one tick beyond its goal's own, cm
//            (|hand step| - |goal step|: a hand that jumps to catch up)
//   accel    the peak hand acceleration beyond its target's own, m/s^2,
//            outside a retarget's first two ticks (second differences of the
//            hand's and the target's positions)
//   flips    elbow turns over 20 deg about the shoulder-wrist axis in one
//            tick while the goal moved less than 1 cm
//   knee1    the knees' change on the first tick against p_init, deg
//   lag      tracked targets: the hand's distance from the target once
//            intercepted (after 1 s), cm
//   reached  tasks whose hand arrived on its target (scenes and the built-in
//            reaches), and arm ticks reached
//   lim/pos  arm ticks failing on a joint limit where the position alone
//            could have been taken within the limits
// The cases: every shipped scene (default, figure10's three behaviors,
// figure11, two-arms), the built-in character's reaches at a table and a
// shelf, a seeded random sweep of continuous target paths (direct targets
// moved every tick, animated reaches, tracked targets) on both rigs with
// boxes in the way (--sweep-ticks over both), and a target tracked on a line
// at 1 m/s and on a 0.5 m circle once a second.
//
//   reach_continuity [--dt S] [--only NAME] [--max-ticks N] [--sweep-ticks N]
//                    [--seed N] [--paper] [--check] [--max-flips N] [--list N]
//                    [--trace FROM:TO]
//
// --trace prints every arm's outcome tick by tick over [FROM, TO] (with
// --only, one case's).
// --check: exit status 1 when a case breaks the thresholds (measure.h
// Limits: 12 deg, 3 cm, 1 cm, 10 m/s^2, no flips, 0.5 deg on tick 1, tracking
// lag 1 cm); --max-flips N: exit status 1 when a case flips more than N
// times (for the sweep, whose other figures are over); --paper runs the paper's one-shot search instead (continuity
// off), for comparison. Exit status 1 too when a pose is not finite or a
// case could not run, 2 for bad options.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "cases.h"
#include "reach/ik/math.h"

namespace reach::continuity {
namespace {

struct Cli {
  Options run;
  std::string only;
  bool check = false;
  int max_flips = -1;  // -1: not checked
  int list = 4;
};

bool Parse(int argc, char** argv, Cli* c) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--check") { c->check = true; continue; }
    if (a == "--paper") { c->run.paper = true; continue; }
    if (i + 1 >= argc) return false;
    const char* v = argv[++i];
    if (a == "--dt") c->run.dt = std::atof(v);
    else if (a == "--only") c->only = v;
    else if (a == "--max-ticks") c->run.max_ticks = std::atoi(v);
    else if (a == "--sweep-ticks") c->run.sweep_ticks = std::atoi(v);
    else if (a == "--seed") c->run.seed = std::strtoull(v, nullptr, 10);
    else if (a == "--list") c->list = std::atoi(v);
    else if (a == "--max-flips") c->max_flips = std::atoi(v);
    else if (a == "--trace") {
      if (std::sscanf(v, "%d:%d", &c->run.trace_from, &c->run.trace_to) != 2) return false;
    }
    else return false;
  }
  return c->run.dt > 0 && c->run.max_ticks >= 0 && c->run.sweep_ticks >= 0 && c->list >= 0;
}

// What a case broke, or empty.
std::string Broken(const Case& c, const Result& r) {
  const Limits l;
  std::string why;
  auto add = [&](bool bad, const std::string& what) {
    if (bad) why += (why.empty() ? "" : ", ") + what;
  };
  add(ToDeg(r.joint.value) > l.joint_deg, "joint " + std::to_string(ToDeg(r.joint.value)) + " deg");
  add(100 * r.elbow.value > l.elbow_cm, "elbow " + std::to_string(100 * r.elbow.value) + " cm");
  add(100 * r.beyond.value > l.beyond_cm, "hand beyond its goal " + std::to_string(100 * r.beyond.value) + " cm");
  add(r.acceleration.value > l.acceleration, "acceleration " + std::to_string(r.acceleration.value) + " m/s^2");
  add(r.flips > l.flips, std::to_string(r.flips) + " flips");
  add(ToDeg(r.knee_tick1) > l.knee_tick1_deg, "knees on tick 1 " + std::to_string(ToDeg(r.knee_tick1)) + " deg");
  add(c.tracking && 100 * r.lag.value > 1.0, "tracking lag " + std::to_string(100 * r.lag.value) + " cm");
  add(r.non_finite > 0, "non-finite poses");
  add(r.failed, "did not run");
  return why;
}

void Print(const Case& c, const Result& r) {
  char reached[32] = "-";
  if (r.tasks > 0) std::snprintf(reached, sizeof reached, "%d/%d", r.tasks_reached, r.tasks);
  char lag[16] = "-";
  if (c.tracking) std::snprintf(lag, sizeof lag, "%.2f", 100 * r.lag.value);
  std::printf("%-16s %7d %6.2f %-18.18s %5.2f %5.2f %6.2f %6.2f %5d %5.2f %6s %7s %6.1f%% %5d\n",
              c.name.c_str(), r.ticks, ToDeg(r.joint.value), r.joint.where.c_str(),
              100 * r.elbow.value, 100 * r.wrist.value, 100 * r.beyond.value, r.acceleration.value,
              r.flips, ToDeg(r.knee_tick1), lag, reached,
              r.arm_ticks > 0 ? 100.0 * r.reached_ticks / r.arm_ticks : 100.0, r.limit_with_position_valid);
}

int Main(int argc, char** argv) {
  Cli cli;
  if (!Parse(argc, argv, &cli)) {
    std::fprintf(stderr,
                 "usage: reach_continuity [--dt S] [--only NAME] [--max-ticks N] [--sweep-ticks N] "
                 "[--seed N] [--paper] [--check] [--max-flips N] [--list N] [--trace FROM:TO]\n");
    return 2;
  }
  std::printf("continuity at dt %.4g s (%s)\n\n", cli.run.dt,
              cli.run.paper ? "the paper's one-shot search" : "the engine");
  std::printf("%-16s %7s %6s %-18s %5s %5s %6s %6s %5s %5s %6s %7s %7s %5s\n", "case", "ticks",
              "joint", "(deg, where)", "elbow", "wrist", "beyond", "accel", "flips", "knee1", "lag",
              "reached", "ticks", "lim/p");
  std::printf("%-16s %7s %6s %-18s %5s %5s %6s %6s %5s %5s %6s %7s %7s %5s\n", "", "", "deg", "",
              "cm", "cm", "cm", "m/s2", "", "deg", "cm", "tasks", "reached", "");
  int broken = 0, unusable = 0, flipped = 0;
  std::vector<std::string> notes;
  for (const Case& c : AllCases()) {
    if (!cli.only.empty() && c.name.find(cli.only) == std::string::npos) continue;
    Result r;
    c.run(cli.run, &r);
    Print(c, r);
    unusable += r.non_finite > 0 || r.failed ? 1 : 0;
    flipped += cli.max_flips >= 0 && r.flips > cli.max_flips ? 1 : 0;
    const std::string why = Broken(c, r);
    if (!why.empty()) {
      ++broken;
      notes.push_back(c.name + ": " + why + " (worst joint " + r.joint.where + " at tick " +
                      std::to_string(r.joint.tick) + ", elbow at tick " + std::to_string(r.elbow.tick) +
                      ", beyond at tick " + std::to_string(r.beyond.tick) + ", acceleration at tick " +
                      std::to_string(r.acceleration.tick) + ")");
    }
    for (int i = 0; i < static_cast<int>(r.flip_events.size()) && i < cli.list; ++i) {
      notes.push_back(c.name + ": " + r.flip_events[static_cast<size_t>(i)]);
    }
    for (int i = 0; i < static_cast<int>(r.events.size()) && i < cli.list; ++i) {
      notes.push_back(c.name + ": " + r.events[static_cast<size_t>(i)]);
    }
  }
  if (!notes.empty()) std::printf("\n");
  for (const std::string& n : notes) std::printf("%s\n", n.c_str());
  if (broken > 0) std::printf("\n%d case(s) over the thresholds\n", broken);
  if (flipped > 0) std::printf("%d case(s) with more than %d flips\n", flipped, cli.max_flips);
  return unusable > 0 || flipped > 0 || (cli.check && broken > 0) ? 1 : 0;
}

}  // namespace
}  // namespace reach::continuity

int main(int argc, char** argv) { return reach::continuity::Main(argc, argv); }
