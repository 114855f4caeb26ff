// The collision world's pair tests: a body part against an obstacle or
// another part, in closed form for capsules (segments against triangles,
// segments, points) and with Bullet's GJK/EPA for everything else (hulls,
// boxes). Each returns whether the pair is within `threshold` and, if so,
// the Hit. Everything lives on the caller's stack.
#pragma once

#include "collision_internal.h"

namespace reach::collision_detail {

bool TestPartObstacle(const Part& part, const PartPose& pose, const Obstacle& ob,
                      double threshold, bool first_only, Hit* hit);
bool TestPartPart(const Part& p, const PartPose& pp, const Part& q, const PartPose& qp,
                  double threshold, Hit* hit);

}  // namespace reach::collision_detail
