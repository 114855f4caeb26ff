// An outside project: finds the installed ReachIK package with its three
// components and uses each: one arm goal solved exactly (ik), the default
// character reaching a target over a few ticks (engine), and a shipped
// scene loaded from the installed resources and stepped (scene). Prints
// where the resources were found; exits non-zero unless all three work.
#include <cstdio>
#include <memory>
#include <string>

#include <reach/engine/collision_world.h>
#include <reach/engine/default_character.h>
#include <reach/engine/reach.h>
#include <reach/engine/world.h>
#include <reach/ik/limb.h>
#include <reach/ik/solve.h>
#include <reach/scene/load_error.h>
#include <reach/scene/resources.h>
#include <reach/scene/scene.h>

namespace {

bool SolvesAnArmGoal() {
  const reach::Limb arm = reach::MakeLimb(reach::LimbKind::kRightArm, 0.30, 0.26);
  reach::LimbConfig config;
  config << 0.3, -0.4, 0.2, 1.1, 0.1, 0.1, -0.05;
  const reach::LimbPose pose = reach::ForwardKinematics(arm, config);
  double swivel = 0;
  if (!reach::SwivelOf(arm, config, &swivel)) return false;
  reach::LimbGoal goal;
  goal.position = pose.end;
  goal.orientation = pose.end_rotation;
  const reach::LimbSolution solution = reach::Solve(arm, goal, swivel);
  const double error = (reach::ForwardKinematics(arm, solution.config).end - pose.end).norm();
  std::printf("ik: %s, error %g m\n", reach::ToString(solution.status), error);
  return solution.ok() && error < 1e-9;
}

bool ReachesWithTheDefaultCharacter() {
  reach::World world;
  reach::CollisionWorld collision;
  const reach::Entity hero = reach::AddCharacter(world, reach::MakeDefaultCharacterSetup(), &collision);
  reach::HandTarget target;
  target.position_ws = Eigen::Vector3d(-0.25, 1.1, 0.35);
  target.duration = 0.5;
  if (reach::SetReachTarget(world, hero, reach::Hand::kRight, target) != reach::TargetStatus::kOk) return false;
  reach::TickOptions options;
  options.dt = 1.0 / 60;
  options.collision = &collision;
  for (int i = 0; i < 60; ++i) reach::Tick(world, options);
  const reach::ReachOutcome* o = reach::GetOutcome(world, hero);
  const double to_go = (reach::GetHandWorld(world, hero, reach::Hand::kRight)->effector - target.position_ws).norm();
  std::printf("engine: %s, %g m to go\n", reach::ToString(o->status), to_go);
  return o->status == reach::LimbStatus::kReached && to_go < 1e-6;
}

bool LoadsAndStepsAShippedScene() {
  const std::string file = reach::ResourcesDir() + "/scenes/figure11.xml";
  try {
    auto scene = std::make_shared<const reach::Scene>(reach::LoadScene(file));
    reach::SceneRun run(scene);
    for (int i = 0; i < 30; ++i) run.Step(1.0 / 30);
    std::printf("scene: %s, %zu characters, %zu tasks, stepped to %.2f s\n", file.c_str(), scene->characters.size(),
                scene->tasks.size(), run.time());
    return scene->characters.size() == 1 && run.time() > 0.99;
  } catch (const reach::LoadError& e) {
    std::printf("scene: %s\n", e.what());
    return false;
  }
}

}  // namespace

int main() {
  std::printf("resources=%s\n", reach::ResourcesDir().c_str());
  const bool ik = SolvesAnArmGoal();
  const bool engine = ReachesWithTheDefaultCharacter();
  const bool scene = LoadsAndStepsAShippedScene();
  return ik && engine && scene ? 0 : 1;
}
