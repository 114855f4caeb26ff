// `reach swing-plane [behavior.xml | scene.xml] [--query sx,sy]`: the paper's
// Figure 8 for one body behavior: its swing-plane triangulation with the
// valid swing ellipse, the key swings and the query swing (the triangle that
// holds it shaded, the three keys' barycentric weights written), beside the
// character rendered in the posture the method gives for a target in that
// swing direction (p_B blended by f_weight, legs and arm solved). One PNG.
//
// Exit codes: 0 written; 1 the file cannot be loaded or has no behavior, the
// renderer cannot start, or the PNG cannot be written; 2 a bad option.
#pragma once

#include <array>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "reach/ik/behavior.h"
#include "reach/render/image.h"

namespace reach::cli {

// The swing-plane half of the figure: triangulation, ellipse, keys, query
// (rad) and, when `keys` are given, that triangle shaded with its weights.
struct SwingPlot {
  const BodyBehavior* behavior = nullptr;
  Eigen::Vector2d query = Eigen::Vector2d::Zero();  // rad
  std::array<KeyId, 3> keys = {kNoKey, kNoKey, kNoKey};
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();
  std::string title;
};
// Draws the plot into the square [x0, x0 + size) x [y0, y0 + size) of `image`.
void DrawSwingPlot(const SwingPlot& plot, int x0, int y0, int size, Image* image);
// Where swing `s` (rad) lands in that square, px.
Eigen::Vector2d SwingToPixel(const BodyBehavior& behavior, const Eigen::Vector2d& s, int x0,
                             int y0, int size);

int RunSwingPlane(std::span<const std::string_view> args, std::istream& in, std::ostream& out,
                  std::ostream& err);

}  // namespace reach::cli
