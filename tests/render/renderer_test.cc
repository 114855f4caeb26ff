#include "reach/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "reach/engine/skeleton.h"
#include "reach/render/image.h"
#include "reach/render/mesh.h"
#include "render_test_util.h"

namespace reach {
namespace {

using test::FindRed;
using test::IsRed;
using test::RedPixels;
using test::MakeRenderer;
using test::SmallOptions;

constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector2d> ProjectedCorners(const Camera& camera, int w, int h,
                                              const Eigen::Isometry3d& pose,
                                              const Eigen::Vector3d& half) {
  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                                (i & 4 ? 1 : -1) * half.z());
    const std::optional<Eigen::Vector3d> p = ProjectToPixel(camera, w, h, pose * local);
    if (p) corners.emplace_back(p->x(), p->y());
  }
  return corners;
}

// Area of the convex hull of the points (monotone chain).
double HullArea(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  double area = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(area) / 2;
}

TEST(Renderer, StartsHeadlessWithMultisampling) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  const RenderInfo& info = renderer->info();
  EXPECT_FALSE(info.platform.empty());
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_EQ(info.samples, 4) << info.renderer;
  EXPECT_EQ(info.shadow_map_size, 1024);
  EXPECT_EQ(renderer->width(), 320);
  EXPECT_EQ(renderer->height(), 240);
}

TEST(Renderer, RejectsNonPositiveSize) {
  RendererOptions options;
  options.width = 0;
  EXPECT_THROW(Renderer{options}, RenderError);
}

TEST(Renderer, BoxInFrontOfTheCameraIsNotBlank) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  camera.eye = Eigen::Vector3d(0, 1.2, 3);
  camera.target = Eigen::Vector3d(0, 1, 0);
  Image image;
  ASSERT_TRUE(renderer->BeginFrame(camera));
  renderer->DrawBox(Eigen::Isometry3d(Eigen::Translation3d(0, 1, 0)), Eigen::Vector3d(0.3, 0.3, 0.3),
                    Rgb(0xe02020));
  const FrameStats stats = renderer->EndFrame(&image);
  EXPECT_EQ(stats.items, 1);
  EXPECT_EQ(stats.dropped, 0);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  // Not blank: many distinct colours, and the box is there.
  std::vector<bool> seen(1 << 15, false);
  int distinct = 0;
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    const int key = (image.rgb[i] >> 3) << 10 | (image.rgb[i + 1] >> 3) << 5 | (image.rgb[i + 2] >> 3);
    if (!seen[key]) {
      seen[key] = true;
      ++distinct;
    }
  }
  EXPECT_GT(distinct, 20);
  EXPECT_GT(FindRed(image).count, 1000);
}

// The box's pixels lie inside the bounding rectangle of its 8 projected
// corners, and cover the convex hull of those corners (its silhouette).
TEST(Renderer, BoxPixelsMatchItsProjectedBounds) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  FloorStyle floor;
  floor.visible = false;
  renderer->SetFloor(floor);
  const uint64_t seed = 20240611;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  Image image;
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    const Eigen::Vector3d centre(unit(rng) - 0.5, 0.8 + 0.4 * unit(rng), unit(rng) - 0.5);
    const Eigen::Vector3d half(0.1 + 0.25 * unit(rng), 0.1 + 0.25 * unit(rng), 0.1 + 0.25 * unit(rng));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(centre);
    pose.rotate(Eigen::AngleAxisd(2 * kPi * unit(rng), Eigen::Vector3d::UnitY()));
    pose.rotate(Eigen::AngleAxisd(0.6 * (unit(rng) - 0.5), Eigen::Vector3d::UnitX()));
    const double azimuth = 2 * kPi * unit(rng), elevation = (-15 + 60 * unit(rng)) * kPi / 180;
    const double distance = 2 + 1.5 * unit(rng);
    Camera camera;
    camera.target = centre + 0.1 * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    camera.eye = centre + distance * Eigen::Vector3d(std::cos(elevation) * std::sin(azimuth),
                                                     std::sin(elevation),
                                                     std::cos(elevation) * std::cos(azimuth));
    camera.fov_y = (35 + 20 * unit(rng)) * kPi / 180;
    ASSERT_TRUE(renderer->BeginFrame(camera));
    renderer->DrawBox(pose, half, Rgb(0xe02020));
    renderer->EndFrame(&image);

    const std::vector<Eigen::Vector2d> corners =
        ProjectedCorners(camera, image.width, image.height, pose, half);
    ASSERT_EQ(corners.size(), 8u);
    Eigen::Vector2d lo = corners[0], hi = corners[0];
    for (const Eigen::Vector2d& c : corners) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    const RedPixels red = FindRed(image);
    ASSERT_GT(red.count, 100);
    // Inside the rectangle, up to the pixel a partly covered edge rounds to.
    EXPECT_GE(red.lo.x(), lo.x() - 1.0);
    EXPECT_GE(red.lo.y(), lo.y() - 1.0);
    EXPECT_LE(red.hi.x(), hi.x() + 1.0);
    EXPECT_LE(red.hi.y(), hi.y() + 1.0);
    // Reaching its edges: the rectangle is the box's, not a smaller one.
    EXPECT_LE(red.lo.x(), lo.x() + 2.0);
    EXPECT_LE(red.lo.y(), lo.y() + 2.0);
    EXPECT_GE(red.hi.x(), hi.x() - 2.0);
    EXPECT_GE(red.hi.y(), hi.y() - 2.0);
    // Mostly filled: the silhouette (hull of the corners) is covered.
    const double rect_area = (hi - lo).prod();
    const double hull_area = HullArea(corners);
    EXPECT_GT(red.count, 0.5 * rect_area);
    EXPECT_NEAR(static_cast<double>(red.count) / hull_area, 1.0, 0.08)
        << "red " << red.count << " hull " << hull_area;
  }
}

// A skinned box bound to one bone moves with it; a vertex weighted
// 0.3 / 0.3 between a still and a moved bone is normalised to halfway.
TEST(Renderer, SkinnedMeshFollowsItsBones) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  FloorStyle floor;
  floor.visible = false;
  renderer->SetFloor(floor);
  const Skeleton skeleton({JointDef{"root", -1, Transform{}},
                           JointDef{"child", 0, Transform{Eigen::Vector3d(0, 1, 0), Eigen::Quaterniond::Identity()}}});
  const Eigen::Vector3d half(0.15, 0.15, 0.15);
  SkinnedMeshData rigid;
  AppendMesh(MakeBoxMesh(half), Eigen::Isometry3d(Eigen::Translation3d(0, 1, 0)), &rigid.mesh);
  rigid.bind_model.assign(skeleton.rest_model().begin(), skeleton.rest_model().end());
  VertexInfluences on_child;
  on_child.bones[0] = 1;
  on_child.weights[0] = 1;
  rigid.influences.assign(rigid.mesh.positions.size(), on_child);
  SkinnedMeshData blended = rigid;
  VertexInfluences halfway;
  halfway.bones[0] = 0;
  halfway.weights[0] = 0.3;
  halfway.bones[1] = 1;
  halfway.weights[1] = 0.3;
  blended.influences.assign(blended.mesh.positions.size(), halfway);
  const SkinnedMeshId rigid_id = renderer->AddSkinnedMesh(rigid);
  const SkinnedMeshId blended_id = renderer->AddSkinnedMesh(blended);
  EXPECT_EQ(renderer->RequiredJoints(rigid_id), 2);

  Camera camera;
  camera.eye = Eigen::Vector3d(0, 1, 3);
  camera.target = Eigen::Vector3d(0, 1, 0);
  std::vector<Transform> pose(skeleton.rest_model().begin(), skeleton.rest_model().end());
  auto centroid = [&](SkinnedMeshId id) {
    Image image;
    EXPECT_TRUE(renderer->BeginFrame(camera));
    renderer->DrawSkinnedMesh(id, Eigen::Isometry3d::Identity(), pose, Rgb(0xe02020));
    const FrameStats stats = renderer->EndFrame(&image);
    EXPECT_EQ(stats.dropped, 0);
    const RedPixels red = FindRed(image);
    EXPECT_GT(red.count, 100);
    return red.centroid;
  };
  auto projected_x = [&](double x) {
    return ProjectToPixel(camera, 320, 240, Eigen::Vector3d(x, 1, 0))->x();
  };
  const Eigen::Vector2d rest = centroid(rigid_id);
  EXPECT_NEAR(rest.x(), projected_x(0), 1.0);
  pose[1].translation.x() += 0.4;
  const Eigen::Vector2d moved = centroid(rigid_id);
  EXPECT_NEAR(moved.x() - rest.x(), projected_x(0.4) - projected_x(0), 1.5);
  EXPECT_NEAR(moved.y(), rest.y(), 1.0);
  const Eigen::Vector2d half_moved = centroid(blended_id);
  EXPECT_NEAR(half_moved.x() - rest.x(), projected_x(0.2) - projected_x(0), 1.5);
  // A rotated bone turns the skin about the joint: a quarter turn about z
  // at the root swings the box from +y to -x.
  pose[1] = Transform{};
  pose[0].rotation = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  pose[1] = pose[0] * skeleton.rest_local(1);
  camera.target = Eigen::Vector3d(-0.5, 0.5, 0);
  camera.eye = Eigen::Vector3d(-0.5, 0.5, 3);
  const Eigen::Vector2d turned = centroid(rigid_id);
  const Eigen::Vector3d expected = *ProjectToPixel(camera, 320, 240, Eigen::Vector3d(-1, 0, 0));
  EXPECT_NEAR(turned.x(), expected.x(), 1.5);
  EXPECT_NEAR(turned.y(), expected.y(), 1.5);
}

// SkinPositions is the renderer's skinning: a skinned mesh drawn in a pose
// with blended weights and turned bones, and the same mesh skinned by
// SkinPositions and drawn as a static mesh, cover the same pixels.
TEST(Renderer, SkinPositionsAreWhereTheShaderPutsTheVertices) {
  RendererOptions options = SmallOptions();
  options.shadow_map_size = 0;
  options.samples = 0;
  std::unique_ptr<Renderer> renderer = MakeRenderer(options);
  ASSERT_NE(renderer, nullptr);
  FloorStyle floor;
  floor.visible = false;
  renderer->SetFloor(floor);
  const Skeleton skeleton({JointDef{"root", -1, Transform{}},
                           JointDef{"mid", 0, Transform{Eigen::Vector3d(0, 0.4, 0), Eigen::Quaterniond::Identity()}},
                           JointDef{"tip", 1, Transform{Eigen::Vector3d(0, 0.4, 0), Eigen::Quaterniond::Identity()}}});
  SkinnedMeshData skin = MakeCapsuleSkin(skeleton, std::vector<SkinCapsule>{{0, {0, 0, 0}, {0, 0.8, 0}, 0.08}});
  // Weights by height, as a limb's skin has them: root below 0.4 m fading
  // into mid, mid into tip above; unnormalised (the shader normalises).
  for (size_t v = 0; v < skin.influences.size(); ++v) {
    const double t = std::clamp(skin.mesh.positions[v].y() / 0.4, 0.0, 2.0);
    VertexInfluences& in = skin.influences[v];
    in.bones[0] = 0;
    in.weights[0] = 2 * std::max(0.0, 1 - t);
    in.bones[1] = 1;
    in.weights[1] = 2 * (1 - std::abs(1 - t)) + 1e-3;
    in.bones[2] = 2;
    in.weights[2] = 2 * std::max(0.0, t - 1);
  }
  std::vector<Transform> pose(skeleton.rest_model().begin(), skeleton.rest_model().end());
  pose[0].rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 0, 1).normalized()));
  pose[1] = pose[0] * Transform{Eigen::Vector3d(0, 0.4, 0),
                                Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()))};
  pose[2] = pose[1] * Transform{Eigen::Vector3d(0, 0.4, 0),
                                Eigen::Quaterniond(Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitX()))};
  const Eigen::Isometry3d world(Eigen::Translation3d(0.1, 0.4, 0));
  std::vector<Eigen::Vector3d> cpu;
  SkinPositions(skin, pose, world, &cpu);
  MeshData posed = skin.mesh;
  posed.positions = cpu;
  const SkinnedMeshId skinned_id = renderer->AddSkinnedMesh(skin);
  const MeshId posed_id = renderer->AddMesh(posed);
  Camera camera;
  camera.eye = Eigen::Vector3d(0, 0.9, 2.2);
  camera.target = Eigen::Vector3d(0, 0.9, 0);
  Image gpu, from_cpu;
  ASSERT_TRUE(renderer->BeginFrame(camera));
  renderer->DrawSkinnedMesh(skinned_id, world, pose, Style(Rgb(0xff0000)).Lit(false));
  renderer->EndFrame(&gpu);
  ASSERT_TRUE(renderer->BeginFrame(camera));
  renderer->DrawMesh(posed_id, Eigen::Isometry3d::Identity(), Style(Rgb(0xff0000)).Lit(false));
  renderer->EndFrame(&from_cpu);
  const RedPixels a = FindRed(gpu), b = FindRed(from_cpu);
  EXPECT_GT(a.count, 2000);
  // Float rounding in the shader moves a pixel of the outline at most.
  long differ = 0;
  for (int y = 0; y < gpu.height; ++y)
    for (int x = 0; x < gpu.width; ++x) differ += IsRed(gpu.pixel(x, y)) != IsRed(from_cpu.pixel(x, y)) ? 1 : 0;
  EXPECT_LE(differ, 10) << a.count << " red pixels";
  EXPECT_LT((a.centroid - b.centroid).norm(), 0.01);
  // A pose moved by 4 mm is seen: the comparison can fail.
  std::vector<Transform> off = pose;
  for (Transform& t : off) t.translation.x() += 0.004;
  ASSERT_TRUE(renderer->BeginFrame(camera));
  renderer->DrawSkinnedMesh(skinned_id, world, off, Style(Rgb(0xff0000)).Lit(false));
  Image moved;
  renderer->EndFrame(&moved);
  EXPECT_GT((FindRed(moved).centroid - b.centroid).norm(), 0.3);
}

TEST(Renderer, DropsBadInputAndDrawsTheRest) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  Image empty, bad;
  ASSERT_TRUE(renderer->BeginFrame(camera));
  renderer->EndFrame(&empty);

  const Skeleton skeleton({JointDef{"root", -1, Transform{}}, JointDef{"child", 0, Transform{}}});
  SkinnedMeshData skin = MakeCapsuleSkin(skeleton, std::vector<SkinCapsule>{{1, {0, 0, 0}, {0, 0.3, 0}, 0.05}});
  const SkinnedMeshId skin_id = renderer->AddSkinnedMesh(skin);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(renderer->BeginFrame(camera));
  renderer->DrawSphere(Eigen::Vector3d(nan, 0, 0), 0.1, Rgb(0xff0000));
  renderer->DrawSphere(Eigen::Vector3d(0, 1, 0), 0, Rgb(0xff0000));
  renderer->DrawSphere(Eigen::Vector3d(0, 1, 0), -1, Rgb(0xff0000));
  renderer->DrawBox(Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.1, nan, 0.1), Rgb(0xff0000));
  renderer->DrawCapsule(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0), nan, Rgb(0xff0000));
  renderer->DrawMesh(MeshId{42}, Eigen::Isometry3d::Identity(), Rgb(0xff0000));
  renderer->DrawMesh(MeshId{}, Eigen::Isometry3d::Identity(), Rgb(0xff0000));
  std::vector<Transform> short_pose(1);
  renderer->DrawSkinnedMesh(skin_id, Eigen::Isometry3d::Identity(), short_pose, Rgb(0xff0000));
  std::vector<Transform> non_unit(2);
  non_unit[1].rotation = Eigen::Quaterniond(2, 0, 0, 0);
  renderer->DrawSkinnedMesh(skin_id, Eigen::Isometry3d::Identity(), non_unit, Rgb(0xff0000));
  const std::vector<Eigen::Vector3d> path = {{0, 1, 0}, {nan, 1, 0}};
  renderer->DrawPolyline(path, 0.01, Rgb(0xff0000));
  renderer->DrawCircle(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::Zero(), 0.2, 0.01, Rgb(0xff0000));
  renderer->DrawSphere(Eigen::Vector3d(0, 1, 0), 0.2, Style(Rgb(0xff0000)).Opacity(0));  // invisible, not bad
  const FrameStats stats = renderer->EndFrame(&bad);
  EXPECT_EQ(stats.dropped, 11);
  EXPECT_EQ(stats.items, 0);
  EXPECT_EQ(bad.rgb, empty.rgb);
}

// A removed mesh is dropped like an unknown one; removing it again, or an id
// that never existed, does nothing; the other meshes still draw.
TEST(Renderer, RemovedMeshesAreDroppedAndTheRestStillDraw) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  camera.eye = Eigen::Vector3d(0, 1.2, 3);
  camera.target = Eigen::Vector3d(0, 1, 0);
  const MeshId kept = renderer->AddMesh(MakeSphereMesh(0.3));
  const MeshId removed = renderer->AddMesh(MakeBoxMesh(Eigen::Vector3d(0.3, 0.3, 0.3)));
  const Skeleton skeleton({JointDef{"root", -1, Transform{}}, JointDef{"child", 0, Transform{}}});
  const SkinnedMeshId skin = renderer->AddSkinnedMesh(
      MakeCapsuleSkin(skeleton, std::vector<SkinCapsule>{{1, {0, 0, 0}, {0, 0.3, 0}, 0.05}}));
  renderer->RemoveMesh(removed);
  renderer->RemoveMesh(removed);
  renderer->RemoveMesh(MeshId{999});
  renderer->RemoveMesh(MeshId{});
  renderer->RemoveSkinnedMesh(skin);
  renderer->RemoveSkinnedMesh(skin);
  renderer->RemoveSkinnedMesh(SkinnedMeshId{999});
  EXPECT_EQ(renderer->RequiredJoints(skin), 0);

  const std::vector<Transform> pose(2);
  Image image;
  ASSERT_TRUE(renderer->BeginFrame(camera));
  renderer->DrawMesh(removed, Eigen::Isometry3d(Eigen::Translation3d(0.6, 1, 0)), Rgb(0xe02020));
  renderer->DrawSkinnedMesh(skin, Eigen::Isometry3d::Identity(), pose, Rgb(0xe02020));
  renderer->DrawMesh(kept, Eigen::Isometry3d(Eigen::Translation3d(-0.6, 1, 0)), Rgb(0xe02020));
  const FrameStats stats = renderer->EndFrame(&image);
  EXPECT_EQ(stats.dropped, 2);
  EXPECT_EQ(stats.items, 1);
  const RedPixels red = FindRed(image);
  EXPECT_GT(red.count, 500);
  EXPECT_LT(red.hi.x(), image.width / 2.0);  // only the kept sphere, on the left
}

TEST(Renderer, InvalidCameraShowsOnlyTheBackground) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  camera.target = camera.eye;
  Image image;
  EXPECT_FALSE(renderer->BeginFrame(camera));
  renderer->DrawSphere(Eigen::Vector3d(0, 1, 0), 0.3, Rgb(0xe02020));
  const FrameStats stats = renderer->EndFrame(&image);
  EXPECT_FALSE(stats.camera_valid);
  EXPECT_EQ(stats.items, 0);
  EXPECT_EQ(FindRed(image).count, 0);
}

TEST(Renderer, AddMeshRejectsBadDataWithTheReason) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  MeshData mesh = MakeBoxMesh(Eigen::Vector3d::Ones());
  mesh.indices.back() = 1000;
  try {
    renderer->AddMesh(mesh);
    ADD_FAILURE() << "no throw";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("index 1000"), std::string::npos) << e.what();
  }
}

TEST(Renderer, RendersTheSameFrameTheSameWay) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  const MeshId mesh = renderer->AddMesh(MakeSphereMesh(0.3));
  Camera camera;
  Image first, second;
  for (Image* image : {&first, &second}) {
    renderer->BeginFrame(camera);
    renderer->DrawMesh(mesh, Eigen::Isometry3d(Eigen::Translation3d(0, 1, 0)), Rgb(0x4080c0));
    renderer->DrawPolyline(std::vector<Eigen::Vector3d>{{-0.5, 0.5, 0}, {0, 1.5, 0.2}, {0.5, 0.5, 0}},
                           0.01, Rgb(0xe0a020));
    renderer->EndFrame(image);
  }
  EXPECT_EQ(first.rgb, second.rgb);
}

// The floor point under a box is darker with the sun straight above than
// with shadows off.
TEST(Renderer, BoxShadowsTheFloorBelowIt) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  camera.eye = Eigen::Vector3d(0, 0.3, 3);
  camera.target = Eigen::Vector3d(0, 0.2, 0);
  const Eigen::Vector3d under(0, 0, 0.25);
  const Eigen::Vector3d px = *ProjectToPixel(camera, 320, 240, under);
  auto brightness = [&](bool shadows) {
    Lighting lighting;
    lighting.to_light = Eigen::Vector3d::UnitY();
    lighting.shadows = shadows;
    renderer->SetLighting(lighting);
    Image image;
    renderer->BeginFrame(camera);
    renderer->DrawBox(Eigen::Isometry3d(Eigen::Translation3d(0, 0.5, 0.25)), Eigen::Vector3d(0.3, 0.05, 0.3),
                      Rgb(0x808080));
    renderer->EndFrame(&image);
    const uint8_t* p = image.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
    return p[0] + p[1] + p[2];
  };
  const int lit = brightness(false), shadowed = brightness(true);
  EXPECT_LT(shadowed, 0.7 * lit) << "lit " << lit << " shadowed " << shadowed;
}

// An x-ray marker hidden behind a box still shows through it, faintly.
TEST(Renderer, XRayItemsShowThroughOccluders) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  camera.eye = Eigen::Vector3d(0, 1, 3);
  camera.target = Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d px = *ProjectToPixel(camera, 320, 240, Eigen::Vector3d(0, 1, 0));
  auto centre_pixel = [&](bool x_ray) {
    Image image;
    renderer->BeginFrame(camera);
    renderer->DrawBox(Eigen::Isometry3d(Eigen::Translation3d(0, 1, 0.5)), Eigen::Vector3d(0.3, 0.3, 0.05),
                      Rgb(0x808080));
    renderer->DrawSphere(Eigen::Vector3d(0, 1, 0), 0.1, Style(Rgb(0xff0000)).XRay(x_ray).Lit(false));
    renderer->EndFrame(&image);
    const uint8_t* p = image.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
    return Eigen::Vector3i(p[0], p[1], p[2]);
  };
  const Eigen::Vector3i hidden = centre_pixel(false), ghost = centre_pixel(true);
  EXPECT_GT(ghost.x() - ghost.y(), hidden.x() - hidden.y() + 30)
      << "hidden " << hidden.transpose() << " ghost " << ghost.transpose();
}

TEST(Renderer, TranslucentItemsBlendWithWhatIsBehind) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  const Eigen::Vector3d px = *ProjectToPixel(camera, 320, 240, camera.target);
  auto centre_red = [&](float opacity) {
    Image image;
    renderer->BeginFrame(camera);
    renderer->DrawSphere(camera.target, 0.3, Style(Rgb(0xff0000)).Opacity(opacity).Lit(false));
    renderer->EndFrame(&image);
    const uint8_t* p = image.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
    return Eigen::Vector3i(p[0], p[1], p[2]);
  };
  const Eigen::Vector3i opaque = centre_red(1), half = centre_red(0.5f), none = centre_red(0);
  EXPECT_EQ(opaque, Eigen::Vector3i(255, 0, 0));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(half[c], (opaque[c] + none[c]) / 2.0, 3) << c;
  }
}

TEST(Renderer, MeshWithoutNormalsIsShadedFromBothSides) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  MeshData quad;
  quad.positions = {{-0.3, 0.7, 0}, {0.3, 0.7, 0}, {0.3, 1.3, 0}, {-0.3, 1.3, 0}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  const MeshId id = renderer->AddMesh(quad);
  for (double z : {3.0, -3.0}) {
    SCOPED_TRACE(z);
    Camera camera;
    camera.eye = Eigen::Vector3d(0, 1, z);
    camera.target = Eigen::Vector3d(0, 1, 0);
    Image image;
    renderer->BeginFrame(camera);
    renderer->DrawMesh(id, Eigen::Isometry3d::Identity(), Rgb(0xe02020));
    renderer->EndFrame(&image);
    EXPECT_GT(FindRed(image).count, 1000);
  }
}

// Renderers share the process's EGL display: one going away leaves the
// others working.
TEST(Renderer, SeveralRenderersLiveInOneProcess) {
  std::unique_ptr<Renderer> a = MakeRenderer(SmallOptions());
  ASSERT_NE(a, nullptr);
  Camera camera;
  Image before, after;
  auto draw = [&](Renderer& r, Image* image) {
    r.BeginFrame(camera);
    r.DrawSphere(camera.target, 0.3, Rgb(0xe02020));
    r.EndFrame(image);
  };
  draw(*a, &before);
  {
    std::unique_ptr<Renderer> b = MakeRenderer(SmallOptions());
    ASSERT_NE(b, nullptr);
    Image other;
    draw(*b, &other);
    EXPECT_EQ(other.rgb, before.rgb);
    draw(*a, &after);
    EXPECT_EQ(after.rgb, before.rgb);
  }
  draw(*a, &after);
  EXPECT_EQ(after.rgb, before.rgb);
}

// The floor's checker shows from the first frame on: two neighbouring
// cells differ, and the same cell repeats two cells on.
TEST(Renderer, FloorShowsItsCheckerFromTheFirstFrame) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  camera.eye = Eigen::Vector3d(0.1, 3, 0.2);
  camera.target = Eigen::Vector3d(0, 0, 0);
  Image image;
  renderer->BeginFrame(camera);
  renderer->EndFrame(&image);
  auto pixel_at = [&](double x, double z) {
    const Eigen::Vector3d p = *ProjectToPixel(camera, 320, 240, Eigen::Vector3d(x, 0, z));
    const uint8_t* q = image.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
    return q[0] + q[1] + q[2];
  };
  const double cell = renderer->floor().cell;
  const int a = pixel_at(0.5 * cell, 0.5 * cell), b = pixel_at(1.5 * cell, 0.5 * cell);
  const int a_again = pixel_at(-1.5 * cell, 0.5 * cell);
  EXPECT_GT(std::abs(a - b), 30) << a << " " << b;
  EXPECT_NEAR(a, a_again, 3);
}

// What lies below the floor is hidden by it (the multisampled layer is
// clipped at the floor); seen without the floor it shows.
TEST(Renderer, FloorHidesWhatIsBelowIt) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  camera.eye = Eigen::Vector3d(0, 2, 2);
  camera.target = Eigen::Vector3d(0, 0, 0);
  auto red_count = [&](bool floor_visible) {
    FloorStyle floor;
    floor.visible = floor_visible;
    renderer->SetFloor(floor);
    Image image;
    renderer->BeginFrame(camera);
    renderer->DrawSphere(Eigen::Vector3d(0, -0.2, 0), 0.3, Rgb(0xe02020));  // a cap pokes out
    renderer->EndFrame(&image);
    return FindRed(image).count;
  };
  const long with_floor = red_count(true), without = red_count(false);
  EXPECT_GT(with_floor, 100);
  EXPECT_LT(with_floor, without / 2) << with_floor << " " << without;
}

// 4x multisampling: a box edge over the sky leaves pixels between the two
// colours; with one sample per pixel almost none.
TEST(Renderer, MultisamplingSmoothsEdges) {
  auto blended_pixels = [](int samples) {
    RendererOptions options = SmallOptions();
    options.samples = samples;
    std::unique_ptr<Renderer> renderer = MakeRenderer(options);
    if (renderer == nullptr) return -1;
    FloorStyle floor;
    floor.visible = false;
    renderer->SetFloor(floor);
    Camera camera;
    camera.eye = Eigen::Vector3d(0, 1, 3);
    camera.target = Eigen::Vector3d(0, 1, 0);
    Image image;
    renderer->BeginFrame(camera);
    Eigen::Isometry3d pose(Eigen::Translation3d(0, 1, 0));
    pose.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));  // slanted edges
    renderer->DrawBox(pose, Eigen::Vector3d(0.4, 0.4, 0.01), Style(Rgb(0xff0000)).Lit(false));
    renderer->EndFrame(&image);
    int blended = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const uint8_t* p = image.pixel(x, y);
        // Between pure red (255, 0, 0) and the sky (green above 190):
        // partly covered.
        if (p[1] > 20 && p[1] < 170 && p[0] > p[1] + 20) ++blended;
      }
    }
    return blended;
  };
  const int four = blended_pixels(4), one = blended_pixels(0);
  // The square's edges are about 4 x 80 px long: most of their pixels blend.
  EXPECT_GT(four, 200) << four;
  EXPECT_LT(one, four / 4) << one << " " << four;
}

// The 2D overlay lands at the pixels it names, over the 3D items, and
// shows without any 3D item or a valid camera.
TEST(RendererOverlay, ShapesLandAtTheirPixelsOverTheScene) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  camera.eye = Eigen::Vector3d(0, 1, 3);
  camera.target = Eigen::Vector3d(0, 1, 0);
  Image image;
  ASSERT_TRUE(renderer->BeginFrame(camera));
  renderer->DrawSphere(camera.target, 0.4, Style(Rgb(0x2040e0)).Lit(false));
  renderer->FillRect2D(Eigen::Vector2d(150, 110), Eigen::Vector2d(170, 130), Rgb(0xff0000));
  renderer->DrawPoint2D(Eigen::Vector2d(40, 40), 10, Rgb(0xff0000));
  renderer->DrawLine2D(Eigen::Vector2d(200, 200), Eigen::Vector2d(300, 200), 4, Rgb(0xff0000));
  const FrameStats stats = renderer->EndFrame(&image);
  EXPECT_EQ(stats.overlay_items, 3);
  EXPECT_EQ(stats.dropped, 0);
  // The rectangle covers the sphere's centre: red, not blue.
  const uint8_t* centre = image.pixel(160, 120);
  EXPECT_TRUE(IsRed(centre)) << int(centre[0]) << " " << int(centre[1]) << " " << int(centre[2]);
  const RedPixels red = FindRed(image);
  // 400 px of rectangle, pi 100 of disc, 400 of line, edges partly.
  EXPECT_NEAR(static_cast<double>(red.count), 400 + 3.14159 * 100 + 400, 60);
  EXPECT_NEAR(red.lo.x(), 30.5, 1.0);
  EXPECT_NEAR(red.lo.y(), 30.5, 1.0);
  EXPECT_NEAR(red.hi.x(), 299.5, 1.0);
  EXPECT_NEAR(red.hi.y(), 201.5, 1.0);
  EXPECT_TRUE(IsRed(image.pixel(40, 40)));
  EXPECT_TRUE(IsRed(image.pixel(250, 199)));
  EXPECT_FALSE(IsRed(image.pixel(250, 204)));

  Camera invalid;
  invalid.target = invalid.eye;
  EXPECT_FALSE(renderer->BeginFrame(invalid));
  renderer->DrawPoint2D(Eigen::Vector2d(40, 40), 10, Rgb(0xff0000));
  renderer->EndFrame(&image);
  EXPECT_NEAR(static_cast<double>(FindRed(image).count), 3.14159 * 100, 20);
}

TEST(RendererOverlay, TranslucentShapesBlendAndBadInputIsDropped) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  Camera camera;
  auto pixel = [&](float opacity) {
    Image image;
    renderer->BeginFrame(camera);
    renderer->FillRect2D(Eigen::Vector2d(0, 0), Eigen::Vector2d(320, 240), Rgb(0x000000));
    renderer->FillTriangle2D(Eigen::Vector2d(100, 100), Eigen::Vector2d(200, 100),
                             Eigen::Vector2d(150, 200), Style(Rgb(0xffffff)).Opacity(opacity));
    renderer->EndFrame(&image);
    return static_cast<int>(image.pixel(150, 130)[1]);
  };
  EXPECT_EQ(pixel(1), 255);
  EXPECT_NEAR(pixel(0.5f), 128, 3);
  EXPECT_EQ(pixel(0), 0);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  Image image;
  renderer->BeginFrame(camera);
  renderer->DrawLine2D(Eigen::Vector2d(nan, 0), Eigen::Vector2d(1, 1), 2, Rgb(0xff0000));
  renderer->DrawLine2D(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), 0, Rgb(0xff0000));
  renderer->DrawPoint2D(Eigen::Vector2d(10, 10), -1, Rgb(0xff0000));
  renderer->DrawEllipse2D(Eigen::Vector2d(50, 50), Eigen::Vector2d(10, 0), 0, 1, Rgb(0xff0000));
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {nan, 1}, {2, 2}};
  renderer->DrawPolyline2D(path, 1, Rgb(0xff0000));
  renderer->FillConvexPolygon2D(path, Rgb(0xff0000));
  const FrameStats stats = renderer->EndFrame(&image);
  EXPECT_EQ(stats.dropped, 6);
  EXPECT_EQ(stats.overlay_items, 0);
  EXPECT_EQ(FindRed(image).count, 0);
}

// An ellipse outline passes through the ends of its rotated semi-axes and
// leaves its centre empty; PlotFrame keeps the aspect and turns y up.
TEST(RendererOverlay, EllipseOutlineFollowsItsAxes) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(SmallOptions());
  ASSERT_NE(renderer, nullptr);
  FloorStyle floor;
  floor.visible = false;
  renderer->SetFloor(floor);
  const PlotFrame plot(Eigen::Vector2d(-2, -1), Eigen::Vector2d(2, 1), Eigen::Vector2d(0, 0),
                       Eigen::Vector2d(320, 240));
  EXPECT_DOUBLE_EQ(plot.scale(), 80);
  EXPECT_TRUE(plot.ToPixel(Eigen::Vector2d(0, 0)).isApprox(Eigen::Vector2d(160, 120)));
  EXPECT_TRUE(plot.ToPixel(Eigen::Vector2d(1, 1)).isApprox(Eigen::Vector2d(240, 40)));
  const Eigen::Vector2d centre = plot.ToPixel(Eigen::Vector2d(0, 0));
  const double angle = 0.5;
  const Eigen::Vector2d axes(100, 40);
  Image image, background;
  renderer->BeginFrame(Camera());
  renderer->EndFrame(&background);
  renderer->BeginFrame(Camera());
  renderer->DrawEllipse2D(centre, axes, angle, 3, Rgb(0xff0000));
  renderer->EndFrame(&image);
  const Eigen::Vector2d u(std::cos(angle), std::sin(angle)), v(-u.y(), u.x());
  const std::vector<Eigen::Vector2d> ends = {centre + axes.x() * u, centre - axes.x() * u,
                                            centre + axes.y() * v, centre - axes.y() * v};
  for (const Eigen::Vector2d& end : ends) {
    EXPECT_TRUE(IsRed(image.pixel(static_cast<int>(end.x()), static_cast<int>(end.y()))))
        << end.transpose();
  }
  EXPECT_FALSE(IsRed(image.pixel(160, 120)));
  // Covered area, from each pixel's green going from the sky's to red's 0,
  // against the perimeter (Ramanujan) times the width.
  double area = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double sky = background.pixel(x, y)[1];
      area += (sky - image.pixel(x, y)[1]) / sky;
    }
  }
  const double a = axes.x(), b = axes.y();
  const double perimeter = 3.14159265 * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  EXPECT_NEAR(area, 3 * perimeter, 0.05 * 3 * perimeter);
}

TEST(RenderDevice, ParsesItsNames) {
  for (RenderDevice d : {RenderDevice::kAuto, RenderDevice::kSoftware, RenderDevice::kGpu}) {
    RenderDevice parsed = RenderDevice::kGpu == d ? RenderDevice::kAuto : RenderDevice::kGpu;
    EXPECT_TRUE(ParseRenderDevice(ToString(d), &parsed));
    EXPECT_EQ(parsed, d);
  }
  RenderDevice untouched = RenderDevice::kSoftware;
  EXPECT_FALSE(ParseRenderDevice("cpu", &untouched));
  EXPECT_EQ(untouched, RenderDevice::kSoftware);
}

}  // namespace
}  // namespace reach
