// An outside project: finds the installed ReachIK package, links reach::ik,
// and solves one arm goal. Exits non-zero unless the goal is reached exactly.
#include <cstdio>

#include <reach/ik/limb.h>
#include <reach/ik/solve.h>

int main() {
  const reach::Limb arm = reach::MakeLimb(reach::LimbKind::kRightArm, 0.30, 0.26);
  reach::LimbConfig config;
  config << 0.3, -0.4, 0.2, 1.1, 0.1, 0.1, -0.05;
  const reach::LimbPose pose = reach::ForwardKinematics(arm, config);
  double swivel = 0;
  if (!reach::SwivelOf(arm, config, &swivel)) return 1;
  reach::LimbGoal goal;
  goal.position = pose.end;
  goal.orientation = pose.end_rotation;
  const reach::LimbSolution solution = reach::Solve(arm, goal, swivel);
  const reach::LimbPose solved = reach::ForwardKinematics(arm, solution.config);
  const double error = (solved.end - pose.end).norm();
  std::printf("status=%s error=%g\n", reach::ToString(solution.status), error);
  return solution.ok() && error < 1e-9 ? 0 : 1;
}
