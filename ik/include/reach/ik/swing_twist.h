// Swing-and-twist decomposition of rotations (Grassia 1998; paper
// "Parameterization"). A swing is a rotation whose axis lies in the local x-y
// plane, stored as a 2D axis-angle (axis * angle). A twist is a rotation about
// local z. A joint rotation is q = q_swing(s) * q_twist(t), i.e. the swing is
// applied after (outside) the twist, as in the paper's q(v0,v1,0) q(0,0,v2).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reach {

// Rotation of angle |a| about a / |a| (the exponential map). Exact and finite
// for a = 0 and for tiny |a| (series expansion). Non-finite a gives identity.
Eigen::Quaterniond ExpMap(const Eigen::Vector3d& axis_angle);

// Inverse of ExpMap: axis * angle with angle in [0, pi]. The quaternion is
// normalized first; q and -q give the same result.
Eigen::Vector3d LogMap(const Eigen::Quaterniond& q);

// q(sx, sy, 0): the swing rotation of 2D axis-angle s (paper, "Base Twist").
Eigen::Quaterniond SwingQuat(const Eigen::Vector2d& swing);
// q(0, 0, t): rotation of angle t about z.
Eigen::Quaterniond TwistQuat(double twist);

struct SwingTwist {
  Eigen::Vector2d swing = Eigen::Vector2d::Zero();  // 2D axis-angle in x-y, rad
  double twist = 0;                                 // about z, rad, in (-pi, pi]
};

// Swing angles within this of pi count as near the singularity: the swing's
// axis (and so the split between swing and twist) is ill-conditioned there.
inline constexpr double kSwingSingularityMargin = 1e-6;

struct [[nodiscard]] SwingTwistResult {
  SwingTwist value;          // always finite
  bool near_singularity = false;  // swing angle within kSwingSingularityMargin of pi
};

// Decomposes q = SwingQuat(swing) * TwistQuat(twist). At the singularity
// (q rotates z onto -z) the twist is undefined: twist = 0 and the swing is pi
// about the axis that q maps consistently; near_singularity is set.
SwingTwistResult DecomposeSwingTwist(const Eigen::Quaterniond& q);

// Decomposes q = TwistQuat(twist) * SwingQuat(swing): the twist-then-swing
// order used by the paper's mid twist and end swing (eqs. 5 and 6).
SwingTwistResult DecomposeTwistSwing(const Eigen::Quaterniond& q);

// SwingQuat(st.swing) * TwistQuat(st.twist).
Eigen::Quaterniond ComposeSwingTwist(const SwingTwist& st);

}  // namespace reach
