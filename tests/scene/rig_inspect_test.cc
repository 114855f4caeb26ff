// reach inspect's report (rig_inspect.h) on Debian's assimp-testmodels rigs:
// the scale, up and forward it guesses, the limbs and roles with why, the
// retargeting of behaviors' spine, the stance and the XML to fix a guess.
#include "reach/scene/rig_inspect.h"

#include <string>

#include <gtest/gtest.h>

#include "reach/scene/load_error.h"

namespace reach {
namespace {

const std::string kModels = REACH_ASSIMP_MODELS_DIR;

void ExpectSays(const std::string& report, const std::vector<std::string>& lines) {
  for (const std::string& l : lines) EXPECT_NE(report.find(l), std::string::npos) << l << "\n---\n" << report;
}

TEST(InspectRig, BcnEpilepticInMetresWithFourSpineJoints) {
  const std::string r = InspectRig(kModels + "/X/BCN_Epileptic.X");
  ExpectSays(r, {"BCN_Epileptic.X: 54 joints, 3 skinned meshes (5126 triangles)",
                 "up: y as given (the chest is above the ankles along +y)",
                 "as metres that is 1.81 m: scale=\"1\" (as given)",
                 "forward: 0.00 0.00 1.00 (the left hip's side x up), as given",
                 "      B_Hip_Left  0.132 m  [left-leg base, thigh_l]",
                 "right-arm 'B_UpperArm_Right' (upperarm), 'B_ForeArm_Right' (forearm), 'B_Hand_Right' (hand)",
                 "spine_03   B_Spine4: the chest: the lowest common ancestor of the upper arms",
                 "spine of 4 joints (B_Spine1 0.111 m, B_Spine2 0.118 m, B_Spine3 0.130 m, B_Spine4 0.131 m): "
                 "spine_01..03 spread by bone length",
                 "rest pose: arms down (10 deg, 9 deg from hanging down), legs under the hips",
                 "<limb kind=\"left-leg\" base=\"B_Hip_Left\" mid=\"B_Knee_Left\" end=\"B_Ankle_Left\"/>",
                 "<alias role=\"spine_03\" joint=\"B_Spine4\"/>"});
}

// CMU's BVH: CMU units, a T-pose with the thighs 20 deg out at rest, a
// T-pose with the legs together in frame 0.
TEST(InspectRig, CmuBvhInCmuUnitsRestingInATPoseWithItsLegsApart) {
  const std::string r = InspectRig(kModels + "/BVH/01_01.bvh");
  ExpectSays(r, {"01_01.bvh: 38 joints, 0 skinned meshes (0 triangles), an animation of 2752 frames at 120.0 fps",
                 "as CMU units (1/0.45 inch) that is 1.45 m: scale=\"0.0564444\"",
                 "rest pose: arms T-pose (90 deg, 90 deg from hanging down), legs apart (20 deg, 20 deg out)",
                 "frame 0:   arms T-pose",
                 "the default initial posture (relax=\"auto\") is the rest pose with the arms relaxed and the legs "
                 "under the hips",
                 "spine_01..03 one to one"});
  // At the scale it suggests, the lengths are in metres.
  const std::string scaled = InspectRig(kModels + "/BVH/01_01.bvh", {0.0254 / 0.45});
  ExpectSays(scaled, {"scale=\"0.0564444\" (as given)", "scale=\"0.0564444\">"});
}

// Boxing_Toes.bvh: centimetres, two spine joints (Ab, Chest).
TEST(InspectRig, BoxingToesInCentimetresWithTwoSpineJoints) {
  const std::string r = InspectRig(kModels + "/BVH/Boxing_Toes.bvh");
  ExpectSays(r, {"as centimetres that is 1.73 m: scale=\"0.01\"", "spine_02   (none)",
                 "spine of 2 joints (Ab 22.417 m, Chest 22.417 m): spine_01..03 spread by bone length",
                 "spine_02   -> Ab 50%, Chest 50%", "clavicle_r -> RightCollar",
                 "right-arm 'RightShoulder' (shoulder), 'RightElbow' (elbow), 'RightWrist' (wrist)"});
}

// Testwuson.X is a four-legged toon: no limb of a human, each said why.
TEST(InspectRig, AQuadrupedSaysWhichLimbsAreMissingAndWhy) {
  const std::string r = InspectRig(kModels + "/X/Testwuson.X");
  ExpectSays(r, {"up: set up=\"z\"", "          ForeLeg_L_01  0.350 m",
                 "right-arm no joint of the right side (a word right or r) is named like its base (the shoulder): "
                 "upperarm, uparm, arm, humerus or shoulder",
                 "(no character: a limb was not found)",
                 "<!-- <limb kind=\"right-arm\" base=\"?\" mid=\"?\" end=\"?\"/>: three joints in a chain -->"});
}

TEST(InspectRig, AFileWithoutASkeletonIsALoadErrorWithItsHint) {
  try {
    (void)InspectRig(kModels + "/IQM/mrfixit.iqm");
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_NE(e.message().find("its IQM header declares 75 joints"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace reach
