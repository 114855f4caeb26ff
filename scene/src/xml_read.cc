// Scene and behavior XML to plain data, with every check that needs no asset.
#include <cmath>
#include <set>
#include <stdexcept>

#include "reach/engine/physics_world.h"
#include "reach/ik/math.h"
#include "reach/scene/export.h"
#include "reach/scene/limb_guess.h"
#include "reach/scene/recorder.h"
#include "reach/scene/scene_limits.h"
#include "reach/scene/scene_xml.h"
#include "xml_util.h"

namespace reach {
namespace {

using xml::Bound;
using xml::Element;
using xml::EnumName;
using xml::FileContext;
using xml::FormatNumber;

const EnumName<AngleUnit> kAngleUnits[] = {{AngleUnit::kDegrees, "degrees"},
                                           {AngleUnit::kRadians, "radians"}};
const EnumName<LimbKind> kArms[] = {{LimbKind::kRightArm, "right"}, {LimbKind::kLeftArm, "left"}};
const EnumName<LimbKind> kLimbKinds[] = {{LimbKind::kRightArm, "right-arm"},
                                         {LimbKind::kLeftArm, "left-arm"},
                                         {LimbKind::kRightLeg, "right-leg"},
                                         {LimbKind::kLeftLeg, "left-leg"}};
const EnumName<JointType> kJointTypes[] = {{JointType::kRootTranslation, "root_translation"},
                                           {JointType::kBall, "ball"},
                                           {JointType::kEuler2, "euler2"},
                                           {JointType::kHinge, "hinge"}};
const EnumName<WeightKind> kWeightKinds[] = {{WeightKind::kQuadratic, "quadratic"},
                                             {WeightKind::kSmoothstep, "smoothstep"},
                                             {WeightKind::kConstant, "constant"}};
const EnumName<UpAxis> kUpAxes[] = {{UpAxis::kY, "y"}, {UpAxis::kZ, "z"}};
const EnumName<PartFit> kPartFits[] = {{PartFit::kDefault, "default"},
                                       {PartFit::kSkeleton, "skeleton"},
                                       {PartFit::kMesh, "mesh"},
                                       {PartFit::kNone, "none"}};
const EnumName<InitialPostureDesc::From> kInitialFrom[] = {
    {InitialPostureDesc::From::kDefault, "default"},
    {InitialPostureDesc::From::kRest, "rest"},
    {InitialPostureDesc::From::kFrame, "frame"}};
const EnumName<InitialPostureDesc::Relax> kInitialRelax[] = {
    {InitialPostureDesc::Relax::kAuto, "auto"},
    {InitialPostureDesc::Relax::kAlways, "always"},
    {InitialPostureDesc::Relax::kNever, "never"}};
const EnumName<TaskDesc::Space> kSpaces[] = {{TaskDesc::Space::kWorld, "world"},
                                             {TaskDesc::Space::kCharacter, "character"}};
const EnumName<MotionType> kMotions[] = {{MotionType::kStatic, "static"},
                                         {MotionType::kKinematic, "kinematic"},
                                         {MotionType::kDynamic, "dynamic"}};
const EnumName<PathEnd> kPathEnds[] = {{PathEnd::kHold, "hold"}, {PathEnd::kLoop, "loop"}};

// An angle bound given in degrees, in `unit`.
Bound AngleBound(double lo_deg, double hi_deg, bool lo_open, bool hi_open, AngleUnit unit) {
  const double f = unit == AngleUnit::kDegrees ? 1.0 : Deg(1.0);
  return {lo_deg * f, hi_deg * f, lo_open, hi_open, ToString(unit)};
}

// The ranges of scene_limits.h, with their units.
Bound FreeAngle(AngleUnit unit) {
  return AngleBound(-kMaxAngleDegrees, kMaxAngleDegrees, false, false, unit);
}
Bound Coordinate() { return Bound::Symmetric(kMaxCoordinate, "m"); }
Bound Direction() { return Bound::Symmetric(kMaxCoordinate); }
Bound BodyLength() { return Bound::Symmetric(kMaxBodyLength, "m"); }
Bound PositiveBodyLength() { return Bound::OpenClosed(0, kMaxBodyLength, "m"); }
Bound ObstacleSize() { return Bound::OpenClosed(0, kMaxObstacleSize, "m"); }
Bound Scale() { return Bound::Closed(kMinScale, kMaxScale); }
Bound Time() { return Bound::Closed(0, kMaxSceneTime, "s"); }
Bound Duration() { return Bound::OpenClosed(0, kMaxSceneTime, "s"); }
// The physics world's: friction coefficients, gravity (m/s^2) and masses.
constexpr double kMaxFriction = 100;
constexpr double kMaxGravity = 1000;
Bound Friction() { return Bound::Closed(0, kMaxFriction); }
Bound Mass() { return Bound::Closed(kMinPhysicsMass, kMaxPhysicsMass, "kg"); }
// A simulated body's half extents and radii (physics_world.h).
Bound BodySize() { return Bound::Closed(kMinPhysicsSize, kMaxObstacleSize, "m"); }
// A unit quaternion's components, with the unit test's tolerance.
Bound QuaternionComponent() { return Bound::Symmetric(1 + kUnitTolerance); }
// A posture joint's values: metres for a root translation, else angles.
Bound JointValues(JointType type, AngleUnit unit) {
  return type == JointType::kRootTranslation ? BodyLength() : FreeAngle(unit);
}

// Rejects a second element of a kind that may appear once.
class Once {
 public:
  void Check(const Element& e) {
    const auto [it, inserted] = seen_.emplace(e.tag(), e.line());
    if (!inserted)
      e.Fail("only one " + e.Tag() + " is allowed here; the first is at line " +
             std::to_string(it->second));
  }

 private:
  std::map<std::string, int> seen_;
};

// --- Behaviors --------------------------------------------------------------

std::vector<double> ReadJointValues(Element& e, const std::map<std::string, JointType>& types,
                                    const std::string& joint, AngleUnit unit) {
  const auto it = types.find(joint);
  if (it == types.end()) {
    std::string known;
    for (const auto& [name, type] : types) known += (known.empty() ? "" : ", ") + name;
    e.FailAt("name", "joint '" + joint + "' is not in the behavior's <layout>; expected one of: " +
                         known);
  }
  const int count = ValueCount(it->second);
  if (!e.Has("values")) e.Fail(e.Tag() + " needs 'values'");
  std::optional<std::vector<double>> v = xml::ParseNumbers(*e.String("values"));
  if (!v || static_cast<int>(v->size()) != count)
    e.FailAt("values", "joint '" + joint + "' is " + ToString(it->second) + ": 'values' expected " +
                           std::to_string(count) + (count == 1 ? " number" : " numbers") +
                           ", got '" + e.String("values")->substr(0, 80) + "'");
  const Bound bound = JointValues(it->second, unit);
  for (const double x : *v)
    if (!bound.Contains(x))
      e.FailAt("values", "joint '" + joint + "' is " + ToString(it->second) + ": each of its 'values' must be " +
                             bound.Describe() + ", got " + FormatNumber(x));
  return *v;
}

// <joint name values/> children of a posture (neutral, key, frame key).
void ReadPostureJoints(Element& e, const std::map<std::string, JointType>& types,
                       std::vector<Element>& children, std::vector<JointValuesDesc>* out,
                       std::optional<SwivelDesc>* swivel, AngleUnit unit) {
  std::map<std::string, int> seen;
  Once once;
  for (Element& c : children) {
    if (std::string_view(c.tag()) == "swivel") {
      once.Check(c);
      SwivelDesc s;
      s.initial = c.RequireNumber("initial", FreeAngle(unit));
      s.min = c.RequireNumber("min", FreeAngle(unit));
      s.max = c.RequireNumber("max", FreeAngle(unit));
      s.where = c.where();
      c.CheckAttributes();
      c.CheckEmpty();
      if (!(s.min <= s.initial && s.initial <= s.max))
        c.Fail("<swivel> needs min <= initial <= max, got min " + FormatNumber(s.min) +
               ", initial " + FormatNumber(s.initial) + ", max " + FormatNumber(s.max));
      *swivel = s;
      continue;
    }
    JointValuesDesc v;
    v.joint = c.RequireName("name");
    v.values = ReadJointValues(c, types, v.joint, unit);
    v.where = c.where();
    c.CheckAttributes();
    c.CheckEmpty();
    const auto [it, inserted] = seen.emplace(v.joint, c.line());
    if (!inserted)
      c.FailAt("name", "joint '" + v.joint + "' is already set in this " + e.Tag() + " at line " +
                           std::to_string(it->second));
    out->push_back(std::move(v));
  }
}

void ReadBehaviorBody(Element& e, AngleUnit inherited, BehaviorDesc* b) {
  b->where = e.where();
  b->name = e.Name("name").value_or("");
  b->arm = e.Enum("arm", kArms).value_or(LimbKind::kRightArm);
  b->angles = e.Enum("angles", kAngleUnits).value_or(inherited);
  const AngleUnit u = b->angles;
  e.CheckAttributes();

  std::vector<Element> children =
      e.Children({"range", "weight", "search", "layout", "neutral", "frame-key", "key"});
  Once once;
  std::map<std::string, JointType> types;
  // The layout first: every posture refers to it.
  bool have_layout = false;
  for (Element& c : children) {
    if (std::string_view(c.tag()) != "layout") continue;
    once.Check(c);
    have_layout = true;
    c.CheckAttributes();
    for (Element& j : c.Children({"joint"})) {
      LayoutJointDesc d;
      d.name = j.RequireName("name");
      if (!j.Has("type")) j.Fail("<joint> needs 'type'");
      d.type = *j.Enum("type", kJointTypes);
      d.where = j.where();
      j.CheckAttributes();
      j.CheckEmpty();
      if (!types.emplace(d.name, d.type).second)
        j.FailAt("name", "joint '" + d.name + "' is already in the <layout>");
      b->layout.push_back(std::move(d));
    }
    if (b->layout.empty()) c.Fail("<layout> needs at least one <joint>");
  }
  if (!have_layout) e.Fail(e.Tag() + " needs a <layout> of the joints it controls");

  std::map<std::pair<double, double>, int> swings;
  std::set<int> corners;
  for (Element& c : children) {
    const std::string_view tag = c.tag();
    if (tag == "layout") continue;
    if (tag == "range") {
      once.Check(c);
      b->range = c.Vector<2>("base-swing", AngleBound(0, 180, true, true, u));
      b->frame_margin = c.Number("frame-margin", AngleBound(0, 180, true, true, u));
      c.CheckAttributes();
      c.CheckEmpty();
      if (!b->range && !b->frame_margin) c.Fail("<range> needs 'base-swing' or 'frame-margin'");
    } else if (tag == "weight") {
      once.Check(c);
      WeightDesc& w = b->weight;
      w.where = c.where();
      w.kind = c.Enum("kind", kWeightKinds).value_or(WeightKind::kQuadratic);
      w.arm_length = c.Number("arm-length", PositiveBodyLength());
      const std::optional<double> k = c.Number("k", Bound::OpenClosed(0, 1));
      const std::optional<double> constant = c.Number("constant", Bound::Closed(0, 1));
      c.CheckAttributes();
      c.CheckEmpty();
      if (k && w.kind != WeightKind::kQuadratic)
        c.FailAt("k", "<weight> 'k' is for kind 'quadratic' only");
      if (constant && w.kind != WeightKind::kConstant)
        c.FailAt("constant", "<weight> 'constant' is for kind 'constant' only");
      if (w.arm_length && w.kind == WeightKind::kConstant)
        c.FailAt("arm-length", "<weight> 'arm-length' is not used by kind 'constant'");
      if (k) w.k = *k;
      if (constant) w.constant = *constant;
    } else if (tag == "search") {
      once.Check(c);
      SearchDesc& s = b->search;
      s.where = c.where();
      s.initial = c.Number("initial", FreeAngle(u));
      s.min = c.Number("min", FreeAngle(u));
      s.max = c.Number("max", FreeAngle(u));
      s.step = c.Number("step", AngleBound(0, kMaxAngleDegrees, true, false, u));
      s.growth = c.Number("growth", AngleBound(0, kMaxAngleDegrees, false, false, u));
      s.max_tests = c.Integer("max-tests", 1, 100000);
      s.use_limit_intervals = c.Bool("limit-intervals");
      c.CheckAttributes();
      c.CheckEmpty();
      if (s.min && s.max && *s.min > *s.max)
        c.Fail("<search> needs min <= max, got min " + FormatNumber(*s.min) + ", max " +
               FormatNumber(*s.max));
      if (s.initial && ((s.min && *s.initial < *s.min) || (s.max && *s.initial > *s.max)))
        c.FailAt("initial", "<search> 'initial' must lie within [min, max]");
    } else if (tag == "neutral") {
      once.Check(c);
      c.CheckAttributes();
      std::vector<Element> joints = c.Children({"joint"});
      std::optional<SwivelDesc> unused;
      ReadPostureJoints(c, types, joints, &b->neutral, &unused, u);
    } else if (tag == "frame-key") {
      FrameKeyDesc k;
      k.where = c.where();
      if (!c.Has("corner")) c.Fail("<frame-key> needs 'corner' (0..3)");
      k.corner = *c.Integer("corner", 0, 3);
      c.CheckAttributes();
      if (!corners.insert(k.corner).second)
        c.FailAt("corner", "frame key " + std::to_string(k.corner) + " is already given");
      std::vector<Element> joints = c.Children({"joint", "swivel"});
      ReadPostureJoints(c, types, joints, &k.joints, &k.swivel, u);
      b->frame_keys.push_back(std::move(k));
    } else if (tag == "key") {
      BehaviorKeyDesc k;
      k.where = c.where();
      k.swing = c.RequireVector<2>("swing", AngleBound(-180, 180, false, false, u));
      c.CheckAttributes();
      const auto [it, inserted] = swings.emplace(std::pair{k.swing.x(), k.swing.y()}, c.line());
      if (!inserted)
        c.FailAt("swing", "a key at swing (" + FormatNumber(k.swing.x()) + ", " +
                              FormatNumber(k.swing.y()) + ") is already at line " +
                              std::to_string(it->second));
      std::vector<Element> joints = c.Children({"joint", "swivel"});
      ReadPostureJoints(c, types, joints, &k.joints, &k.swivel, u);
      if (k.joints.empty()) c.Fail("<key> needs at least one <joint>");
      b->keys.push_back(std::move(k));
    }
  }
}

// --- Scenes -----------------------------------------------------------------

RotationDesc ReadRotation(Element& e, AngleUnit unit, const char* euler_name,
                          const char* quaternion_name, bool* given = nullptr) {
  RotationDesc r;
  const std::optional<Eigen::Vector3d> euler = e.Vector<3>(euler_name, FreeAngle(unit));
  const std::optional<Eigen::Vector4d> q = e.Vector<4>(quaternion_name, QuaternionComponent());
  if (euler && q)
    e.FailAt(quaternion_name, e.Tag() + " takes '" + euler_name + "' or '" + quaternion_name +
                                  "', not both");
  if (euler) {
    r.kind = RotationDesc::Kind::kEuler;
    r.euler = *euler;
  } else if (q) {
    const double norm = q->norm();
    if (std::abs(norm - 1.0) > kUnitTolerance)
      e.FailAt(quaternion_name, e.Tag() + " '" + quaternion_name +
                                    "' must be a unit quaternion (w x y z), its norm is " +
                                    FormatNumber(norm));
    r.kind = RotationDesc::Kind::kQuaternion;
    r.quaternion = *q;
  }
  if (given != nullptr) *given = euler || q;
  return r;
}

TransformDesc ReadTransform(Element& e, AngleUnit unit) {
  TransformDesc t;
  t.position = e.Vector<3>("position", Coordinate()).value_or(Eigen::Vector3d::Zero());
  t.rotation = ReadRotation(e, unit, "euler", "quaternion");
  return t;
}

struct SceneReader {
  FileContext* ctx = nullptr;
  AngleUnit unit = AngleUnit::kDegrees;
  // Names already used, with their lines: lookups stay O(log n) for scenes
  // of many obstacles.
  std::map<std::string, int> character_lines, obstacle_lines, variable_lines;

  void ReadLimb(Element& e, CharacterDesc* c, std::map<int, int>* seen) {
    LimbMapDesc l;
    l.where = e.where();
    if (!e.Has("kind")) e.Fail("<limb> needs 'kind' (right-arm, left-arm, right-leg, left-leg)");
    l.kind = *e.Enum("kind", kLimbKinds);
    l.base = e.RequireName("base");
    l.mid = e.RequireName("mid");
    l.end = e.RequireName("end");
    l.end_offset = e.Vector<3>("end-offset", BodyLength());
    e.CheckAttributes();
    const auto [it, inserted] = seen->emplace(static_cast<int>(l.kind), e.line());
    if (!inserted)
      e.FailAt("kind", std::string("the ") + ToString(l.kind) + " is already mapped at line " +
                           std::to_string(it->second));
    if (l.base == l.mid || l.mid == l.end || l.base == l.end)
      e.Fail("<limb> needs three different joints for base, mid and end, in a chain (shoulder, elbow, wrist; "
             "hip, knee, ankle): a rig without them cannot reach with that limb (reach inspect lists its joints)");
    Once once;
    for (Element& lim : e.Children({"limits"})) {
      once.Check(lim);
      const Bound swing = AngleBound(0, 180, true, false, unit);
      l.limits.base_swing = lim.Vector<2>("base-swing", swing);
      l.limits.base_twist = lim.Vector<2>("base-twist", AngleBound(-360, 360, false, false, unit));
      l.limits.mid_flexion = lim.Vector<2>("mid-flexion", AngleBound(0, 180, false, false, unit));
      l.limits.mid_twist = lim.Vector<2>("mid-twist", AngleBound(-360, 360, false, false, unit));
      l.limits.end_swing = lim.Vector<2>("end-swing", swing);
      lim.CheckAttributes();
      lim.CheckEmpty();
      for (const auto& [name, range] :
           {std::pair{"base-twist", l.limits.base_twist}, std::pair{"mid-flexion", l.limits.mid_flexion},
            std::pair{"mid-twist", l.limits.mid_twist}})
        if (range && (*range)[0] > (*range)[1])
          lim.FailAt(name, std::string("<limits> '") + name + "' needs min <= max, got " +
                               xml::FormatVector<2>(*range));
    }
    c->limbs.push_back(std::move(l));
  }

  void ReadBodyParts(Element& e, CharacterDesc* c) {
    BodyPartsDesc& b = c->body_parts;
    b.where = e.where();
    b.fit = e.Enum("fit", kPartFits).value_or(PartFit::kDefault);
    b.hulls = e.Bool("hulls").value_or(false);
    b.adjacent_hops = e.Integer("adjacent-hops", 0, 64).value_or(1);
    b.rest_clearance = e.Number("rest-clearance", Bound::Closed(0, kMaxBodyLength, "m")).value_or(0.0);
    e.CheckAttributes();
    if (b.hulls && b.fit != PartFit::kMesh)
      e.FailAt("hulls", "<body-parts> 'hulls' needs fit=\"mesh\"");
    std::map<std::string, int> part_lines;
    std::map<std::pair<std::string, std::string>, int> pair_lines;
    for (Element& p : e.Children({"capsule", "hull", "ignore"})) {
      if (std::string_view(p.tag()) == "ignore") {
        IgnoredPairDesc pair;
        pair.where = p.where();
        pair.a = p.RequireName("a");
        pair.b = p.RequireName("b");
        p.CheckAttributes();
        p.CheckEmpty();
        if (pair.a == pair.b)
          p.FailAt("b", "<ignore> names part '" + pair.a + "' twice; it takes two different parts");
        const auto key = std::minmax(pair.a, pair.b);
        const auto [it, fresh] = pair_lines.emplace(std::pair{key.first, key.second}, p.line());
        if (!fresh)
          p.Fail("<ignore>: the pair '" + pair.a + "', '" + pair.b + "' is already ignored at line " +
                 std::to_string(it->second));
        b.ignored.push_back(std::move(pair));
        continue;
      }
      PartDesc d;
      d.where = p.where();
      d.name = p.RequireName("name");
      d.bone = p.RequireName("bone");
      const auto [named, fresh] = part_lines.emplace(d.name, p.line());
      if (!fresh)
        p.FailAt("name", "a body part named '" + d.name + "' is already at line " +
                             std::to_string(named->second));
      if (std::string_view(p.tag()) == "capsule") {
        d.shape = PartDesc::Shape::kCapsule;
        d.a = p.RequireVector<3>("a", BodyLength());
        d.b = p.Vector<3>("b", BodyLength()).value_or(d.a);
        d.radius = p.RequireNumber("radius", PositiveBodyLength());
      } else {
        d.shape = PartDesc::Shape::kHull;
        if (!p.Has("points")) p.Fail("<hull> needs 'points' (x y z for each point)");
        const std::vector<double> v = *p.NumberList("points", 3, BodyLength());
        if (v.size() < 12) p.FailAt("points", "<hull> needs at least 4 points, got " +
                                                  std::to_string(v.size() / 3));
        for (size_t i = 0; i < v.size(); i += 3) d.points.emplace_back(v[i], v[i + 1], v[i + 2]);
      }
      p.CheckAttributes();
      p.CheckEmpty();
      b.parts.push_back(std::move(d));
    }
  }

  void ReadInitialPosture(Element& e, CharacterDesc* c) {
    InitialPostureDesc& p = c->initial;
    p.where = e.where();
    p.from = e.Enum("from", kInitialFrom).value_or(InitialPostureDesc::From::kDefault);
    const std::optional<int> frame = e.Integer("frame", 0, 100000000);
    p.relax = e.Enum("relax", kInitialRelax);
    e.CheckAttributes();
    if (frame && p.from != InitialPostureDesc::From::kFrame)
      e.FailAt("frame", "<initial-posture> 'frame' needs from=\"frame\"");
    if (p.from == InitialPostureDesc::From::kFrame && !frame)
      e.Fail("<initial-posture from=\"frame\"> needs 'frame' (0-based)");
    p.frame = frame.value_or(0);
    if (p.from == InitialPostureDesc::From::kFrame && c->asset == kBuiltinDefaultCharacter)
      e.FailAt("from", "the built-in character has no animation frames");
    std::set<int> limbs;
    for (Element& x : e.Children({"limb", "joint"})) {
      if (std::string_view(x.tag()) == "limb") {
        LimbConfigDesc l;
        l.where = x.where();
        if (!x.Has("kind")) x.Fail("<limb> needs 'kind' (right-arm, left-arm, right-leg, left-leg)");
        l.kind = *x.Enum("kind", kLimbKinds);
        if (!x.Has("config")) x.Fail("<limb> needs 'config' (v0 .. v6)");
        l.values = *x.Vector<7>("config", FreeAngle(unit));
        x.CheckAttributes();
        x.CheckEmpty();
        if (!limbs.insert(static_cast<int>(l.kind)).second)
          x.FailAt("kind", std::string("the ") + ToString(l.kind) + " is already set");
        p.limbs.push_back(std::move(l));
      } else {
        PostureJointDesc j;
        j.where = x.where();
        j.joint = x.RequireName("name");
        j.type = x.Enum("type", kJointTypes)
                     .value_or(j.joint.size() > 12 &&
                                       j.joint.compare(j.joint.size() - 12, 12, ".translation") == 0
                                   ? JointType::kRootTranslation
                                   : JointType::kBall);
        const int count = ValueCount(j.type);
        if (!x.Has("values")) x.Fail("<joint> needs 'values'");
        j.values = *x.Numbers("values", count, JointValues(j.type, unit));
        x.CheckAttributes();
        x.CheckEmpty();
        p.joints.push_back(std::move(j));
      }
    }
  }

  void ReadBehaviorRef(Element& e, CharacterDesc* c, std::map<int, int>* seen) {
    BehaviorRefDesc r;
    r.where = e.where();
    if (!e.Has("arm")) e.Fail("<behavior> needs 'arm' (right or left): the arm it drives");
    r.arm = *e.Enum("arm", kArms);
    r.mirror = e.Bool("mirror").value_or(false);
    const auto [it, inserted] = seen->emplace(static_cast<int>(r.arm), e.line());
    if (!inserted)
      e.FailAt("arm", std::string("the ") + ToString(r.arm) + " already has a behavior at line " +
                          std::to_string(it->second));
    if (e.Has("file")) {
      r.file = e.Path("file")->first;
      e.CheckAttributes();
      if (!e.Children({"range", "weight", "search", "layout", "neutral", "frame-key", "key"}).empty())
        e.Fail("<behavior> with a 'file' takes no inline content");
    } else {
      if (r.mirror) e.FailAt("mirror", "<behavior> 'mirror' is for behaviors read from a 'file'");
      BehaviorDesc b;
      ReadBehaviorBody(e, unit, &b);  // checks the attributes, arm included
      if (b.arm != r.arm) e.FailAt("arm", "inline <behavior> drives the arm it is for");
      r.inline_behavior = std::move(b);
    }
    c->behaviors.push_back(std::move(r));
  }

  void ReadCharacter(Element& e, SceneDesc* s) {
    CharacterDesc c;
    c.where = e.where();
    c.name = e.RequireName("name");
    if (!e.Has("asset"))
      e.Fail(std::string("<character> needs 'asset' (a file, or \"") + kBuiltinDefaultCharacter +
             "\")");
    c.fallback = e.Name("fallback").value_or("");
    if (!c.fallback.empty() && c.fallback != kBuiltinDefaultCharacter)
      e.FailAt("fallback", std::string("<character> 'fallback' can only be \"") +
                               kBuiltinDefaultCharacter + "\", got '" + c.fallback + "'");
    if (*e.String("asset") == kBuiltinDefaultCharacter) {
      c.asset = kBuiltinDefaultCharacter;
      if (!c.fallback.empty()) e.FailAt("fallback", "the built-in character needs no 'fallback'");
    } else if (!c.fallback.empty()) {
      // A missing file is allowed: the fallback replaces it.
      const bool check = ctx->check_files;
      ctx->check_files = false;
      c.asset = e.Path("asset")->first;
      ctx->check_files = check;
    } else {
      c.asset = e.Path("asset")->first;
    }
    c.scale = e.Number("scale", Scale()).value_or(1.0);
    c.up = e.Enum("up", kUpAxes).value_or(UpAxis::kY);
    c.forward = e.Vector<3>("forward", Direction()).value_or(Eigen::Vector3d::UnitZ());
    c.ground = e.Bool("ground").value_or(false);
    c.guess_limbs = e.Bool("guess-limbs").value_or(true);
    c.right_weight = e.Number("right-weight", Bound::Closed(0, 1)).value_or(0.5);
    e.CheckAttributes();
    if (c.forward.norm() < 1e-9 || std::abs(c.forward.normalized().y()) > 1e-6)
      e.FailAt("forward", "<character> 'forward' must be a direction perpendicular to up (0 1 0), got " +
                              xml::FormatVector<3>(c.forward));
    const bool builtin = c.asset == kBuiltinDefaultCharacter;
    if (builtin && (e.Has("scale") || e.Has("up") || e.Has("forward") || e.Has("ground")))
      e.Fail("the built-in character takes no 'scale', 'up', 'forward' or 'ground'");
    const auto [named, fresh] = character_lines.emplace(c.name, e.line());
    if (!fresh)
      e.FailAt("name", "a character named '" + c.name + "' is already at line " +
                           std::to_string(named->second));
    if (static_cast<int>(s->characters.size()) >= kMaxCharacters)
      e.Fail("a scene has at most " + std::to_string(kMaxCharacters) + " characters; this is one more");

    Once once;
    std::map<int, int> limbs, behaviors;
    std::map<std::string, int> aliases;
    std::vector<Element> children =
        e.Children({"placement", "limb", "alias", "body-parts", "initial-posture", "behavior"});
    for (Element& x : children) {
      const std::string_view tag = x.tag();
      if (tag == "placement") {
        once.Check(x);
        c.placement = ReadTransform(x, unit);
        x.CheckAttributes();
        x.CheckEmpty();
      } else if (tag == "limb") {
        if (builtin) x.Fail("the built-in character's limbs are fixed; <limb> is for assets");
        ReadLimb(x, &c, &limbs);
      } else if (tag == "alias") {
        JointAliasDesc a;
        a.where = x.where();
        a.role = x.RequireName("role");
        a.joint = x.RequireName("joint");
        x.CheckAttributes();
        x.CheckEmpty();
        if (!IsRoleName(a.role)) {
          std::string roles;
          for (const char* r : RoleNames()) roles += (roles.empty() ? "" : ", ") + std::string(r);
          x.FailAt("role", "<alias> 'role': '" + a.role.substr(0, 80) + "' is not a role; roles are: " + roles);
        }
        const auto [it, inserted] = aliases.emplace(a.role, x.line());
        if (!inserted)
          x.FailAt("role", "role '" + a.role + "' already has an alias at line " +
                               std::to_string(it->second));
        c.aliases.push_back(std::move(a));
      } else if (tag == "body-parts") {
        once.Check(x);
        ReadBodyParts(x, &c);
        if (!builtin && c.body_parts.fit == PartFit::kDefault && x.Has("fit"))
          x.FailAt("fit", "fit=\"default\" is the built-in character's; assets take skeleton, mesh or none");
      } else if (tag == "initial-posture") {
        once.Check(x);
        ReadInitialPosture(x, &c);
      } else if (tag == "behavior") {
        ReadBehaviorRef(x, &c, &behaviors);
      }
    }
    s->characters.push_back(std::move(c));
  }

  void ReadObstacle(Element& e, SceneDesc* s) {
    ObstacleDesc o;
    o.where = e.where();
    o.name = e.RequireName("name");
    const std::string_view tag = e.tag();
    if (tag == "box") {
      o.kind = ObstacleDesc::Kind::kBox;
      o.pose = ReadTransform(e, unit);
      o.half_extents = e.RequireVector<3>("half-extents", ObstacleSize());
    } else if (tag == "sphere") {
      o.kind = ObstacleDesc::Kind::kSphere;
      o.pose.position = e.Vector<3>("position", Coordinate()).value_or(Eigen::Vector3d::Zero());
      o.radius = e.RequireNumber("radius", ObstacleSize());
    } else if (tag == "capsule") {
      o.kind = ObstacleDesc::Kind::kCapsule;
      o.pose = ReadTransform(e, unit);
      o.radius = e.RequireNumber("radius", ObstacleSize());
      o.half_length = e.RequireNumber("half-length", Bound::Closed(0, kMaxObstacleSize, "m"));
    } else {
      o.kind = ObstacleDesc::Kind::kMesh;
      if (!e.Has("file")) e.Fail("<mesh> needs 'file'");
      o.file = e.Path("file")->first;
      o.pose = ReadTransform(e, unit);
      o.scale = e.Number("scale", Scale()).value_or(1.0);
      o.up = e.Enum("up", kUpAxes).value_or(UpAxis::kY);
      o.closed = e.Bool("closed").value_or(false);
    }
    e.CheckAttributes();
    e.CheckEmpty();
    const auto [named, fresh] = obstacle_lines.emplace(o.name, e.line());
    if (!fresh)
      e.FailAt("name", "an obstacle named '" + o.name + "' is already at line " +
                           std::to_string(named->second));
    s->obstacles.push_back(std::move(o));
  }

  // --- Bodies of the physics world ---

  void ReadPhysics(Element& e, SceneDesc* s) {
    PhysicsDesc p;
    p.where = e.where();
    p.gravity = e.Vector<3>("gravity", Bound::Symmetric(kMaxGravity, "m/s^2")).value_or(p.gravity);
    p.rate = e.Number("rate", Bound::Closed(10, 10000)).value_or(p.rate);
    p.max_substeps = e.Integer("max-substeps", 1, 1000).value_or(p.max_substeps);
    p.solver_iterations = e.Integer("solver-iterations", 1, 1000).value_or(p.solver_iterations);
    p.sleeping = e.Bool("sleeping").value_or(p.sleeping);
    p.friction = e.Number("friction", Friction()).value_or(p.friction);
    p.restitution = e.Number("restitution", Bound::Closed(0, 1)).value_or(p.restitution);
    e.CheckAttributes();
    e.CheckEmpty();
    s->physics = p;
  }

  // The body's one shape element.
  void ReadBodyShape(Element& e, BodyDesc* b) {
    b->shape_where = e.where();
    const std::string_view tag = e.tag();
    if (tag == "box") {
      b->shape = BodyShapeKind::kBox;
      b->half_extents = e.RequireVector<3>("half-extents", BodySize());
    } else if (tag == "sphere") {
      b->shape = BodyShapeKind::kSphere;
      b->radius = e.RequireNumber("radius", BodySize());
    } else if (tag == "capsule") {
      b->shape = BodyShapeKind::kCapsule;
      b->radius = e.RequireNumber("radius", BodySize());
      b->half_length = e.RequireNumber("half-length", Bound::Closed(0, kMaxObstacleSize, "m"));
    } else if (tag == "hull") {
      b->shape = BodyShapeKind::kHull;
      if (!e.Has("points")) e.Fail("<hull> needs 'points' (x y z for each point)");
      const std::vector<double> v = *e.NumberList("points", 3, Coordinate());
      if (v.size() < 12)
        e.FailAt("points", "<hull> of body '" + b->name + "' needs at least 4 points, got " +
                               std::to_string(v.size() / 3));
      for (size_t i = 0; i < v.size(); i += 3) b->points.emplace_back(v[i], v[i + 1], v[i + 2]);
    } else {
      b->shape = BodyShapeKind::kMesh;
      if (!e.Has("file")) e.Fail("<mesh> needs 'file'");
      b->file = e.Path("file")->first;
      b->scale = e.Number("scale", Scale()).value_or(1.0);
      b->up = e.Enum("up", kUpAxes).value_or(UpAxis::kY);
      if (b->motion != MotionType::kStatic)
        e.Fail("a <mesh> body must be static (motion=\"static\"): meshes do not move");
    }
    e.CheckAttributes();
    e.CheckEmpty();
  }

  void ReadPath(Element& e, BodyDesc* b) {
    b->path_where = e.where();
    if (b->motion != MotionType::kKinematic)
      e.Fail("<path> is for kinematic bodies (motion=\"kinematic\")");
    b->path_end = e.Enum("end", kPathEnds).value_or(PathEnd::kHold);
    e.CheckAttributes();
    for (Element& k : e.Children({"key"})) {
      PathKeyDesc key;
      key.where = k.where();
      if (!k.Has("time")) k.Fail("<key> needs 'time' (s)");
      key.time = *k.Number("time", Time());
      key.pose = ReadTransform(k, unit);
      k.CheckAttributes();
      k.CheckEmpty();
      if (!b->path.empty() && !(key.time > b->path.back().time))
        k.FailAt("time", "<key> 'time' " + FormatNumber(key.time) + " must come after " +
                             FormatNumber(b->path.back().time) + " (line " +
                             std::to_string(b->path.back().where.line) + "): key times increase");
      b->path.push_back(std::move(key));
    }
    if (b->path.size() < 2) e.Fail("<path> needs at least two <key>s");
  }

  void ReadBody(Element& e, SceneDesc* s) {
    BodyDesc b;
    b.where = e.where();
    b.name = e.RequireName("name");
    b.motion = e.Enum("motion", kMotions).value_or(MotionType::kDynamic);
    b.mass = e.Number("mass", b.motion == MotionType::kDynamic ? Mass() : Bound::Closed(0, kMaxPhysicsMass, "kg"));
    b.friction = e.Number("friction", Friction()).value_or(b.friction);
    b.restitution = e.Number("restitution", Bound::Closed(0, 1)).value_or(b.restitution);
    b.rolling_friction = e.Number("rolling-friction", Friction()).value_or(0.0);
    b.linear_damping = e.Number("linear-damping", Bound::Closed(0, 1)).value_or(0.0);
    b.angular_damping = e.Number("angular-damping", Bound::Closed(0, 1)).value_or(0.0);
    b.pose = ReadTransform(e, unit);
    b.velocity = e.Vector<3>("velocity", Bound::Symmetric(kMaxPhysicsSpeed, "m/s")).value_or(Eigen::Vector3d::Zero());
    b.angular_velocity = e.Vector<3>("angular-velocity", Bound::Symmetric(kMaxPhysicsSpeed, "rad/s")).value_or(Eigen::Vector3d::Zero());
    b.ground = e.Bool("ground").value_or(false);
    e.CheckAttributes();
    if (b.ground && b.motion != MotionType::kStatic)
      e.FailAt("ground", "'ground' is for static bodies (a floor the characters stand on)");
    if (b.mass && b.motion == MotionType::kStatic)
      e.FailAt("mass", "a static <body> takes no 'mass': it never moves");
    for (const char* v : {"velocity", "angular-velocity"}) {
      if (e.Has(v) && b.motion != MotionType::kDynamic)
        e.FailAt(v, std::string("'") + v + "' is for dynamic bodies; a kinematic body moves along its <path>");
    }
    for (const BodyDesc& other : s->bodies)
      if (other.name == b.name)
        e.FailAt("name", "a body named '" + b.name + "' is already at line " +
                             std::to_string(other.where.line));
    bool shaped = false;
    Once once;
    for (Element& c : e.Children({"box", "sphere", "capsule", "hull", "mesh", "path"})) {
      if (std::string_view(c.tag()) == "path") {
        once.Check(c);
        ReadPath(c, &b);
        continue;
      }
      if (shaped)
        c.Fail("a <body> has one shape; " + c.Tag() + " follows the one at line " +
               std::to_string(b.shape_where.line));
      shaped = true;
      ReadBodyShape(c, &b);
    }
    if (!shaped) e.Fail("<body> needs a shape: <box>, <sphere>, <capsule>, <hull> or <mesh>");
    s->bodies.push_back(std::move(b));
  }

  // The named character of a task (empty: the scene's only one).
  void CheckTaskCharacter(Element& e, const TaskDesc& t, const SceneDesc& s) {
    const std::string tag = e.Tag();
    if (t.character.empty()) {
      if (s.characters.size() != 1)
        e.Fail(tag + " needs 'character' when the scene has " + std::to_string(s.characters.size()) +
               " characters");
      return;
    }
    std::string known;
    for (const CharacterDesc& c : s.characters) {
      if (c.name == t.character) return;
      known += (known.empty() ? "'" : ", '") + c.name + "'";
    }
    e.FailAt("character", tag + " 'character': no character named '" + t.character +
                              "'; expected one of: " + known);
  }

  // A task's body names one of the scene's <bodies>, given before the tasks.
  void CheckTaskBody(Element& e, const TaskDesc& t, const SceneDesc& s) {
    const std::string tag = e.Tag();
    std::string known;
    for (const BodyDesc& b : s.bodies) {
      if (b.name == t.body) {
        if (t.kind == TaskDesc::Kind::kGrasp && b.motion == MotionType::kStatic)
          e.FailAt("body", tag + " 'body': '" + t.body + "' is static (line " + std::to_string(b.where.line) +
                               "); a hand can take a dynamic or kinematic body");
        return;
      }
      known += (known.empty() ? "'" : ", '") + b.name + "'";
    }
    e.FailAt("body", tag + " 'body': no body named '" + t.body + "'" +
                         (known.empty() ? std::string("; the scene's <bodies> (given before <tasks>) has none")
                                        : "; expected one of: " + known));
  }

  // <reach>, <grasp>, <place>, <release> (TaskDesc).
  void ReadTask(Element& e, SceneDesc* s) {
    TaskDesc t;
    t.where = e.where();
    const std::string_view tag = e.tag();
    t.kind = tag == "grasp"   ? TaskDesc::Kind::kGrasp
             : tag == "place" ? TaskDesc::Kind::kPlace
             : tag == "release" ? TaskDesc::Kind::kRelease
                                : TaskDesc::Kind::kReach;
    t.character = e.Name("character").value_or("");
    if (!e.Has("hand")) e.Fail(e.Tag() + " needs 'hand' (right or left)");
    t.hand = *e.Enum("hand", kArms);
    const bool on_body = t.kind == TaskDesc::Kind::kGrasp || (t.kind == TaskDesc::Kind::kReach && e.Has("body"));
    if (on_body) {
      if (!e.Has("body")) e.Fail("<grasp> needs 'body' (the name of one of the scene's <bodies>)");
      t.body = e.RequireName("body");
    }
    if (t.kind != TaskDesc::Kind::kRelease) {
      // A target on a body is in the body's frame.
      if (on_body && e.Has("space"))
        e.FailAt("space", e.Tag() + " on a body takes no 'space': its position is in the body's frame");
      t.space = e.Enum("space", kSpaces).value_or(TaskDesc::Space::kWorld);
      t.position = e.RequireVector<3>("position", Coordinate());
      bool oriented = false;
      const RotationDesc r = ReadRotation(e, unit, "euler", "quaternion", &oriented);
      if (oriented) t.orientation = r;
    }
    t.start = e.Number("start", Time()).value_or(0.0);
    // A target on a body is followed, not reached along a motion of its own;
    // a grasp holds the body until a place or a release.
    if (t.kind == TaskDesc::Kind::kReach || t.kind == TaskDesc::Kind::kPlace) {
      if (on_body && e.Has("duration"))
        e.FailAt("duration", "<reach> on a body takes no 'duration': the hand follows the body until it "
                             "gets there (HandTarget::body)");
      t.duration = e.Number("duration", Duration());
      t.hold = e.Number("hold", Time());
    }
    e.CheckAttributes();
    e.CheckEmpty();
    CheckTaskCharacter(e, t, *s);
    if (!t.body.empty()) CheckTaskBody(e, t, *s);
    // Per hand, tasks come in time order: a later start retargets the hand.
    for (auto it = s->tasks.rbegin(); it != s->tasks.rend(); ++it) {
      const bool same_character =
          it->character == t.character || s->characters.size() == 1;
      if (!same_character || it->hand != t.hand) continue;
      if (t.start < it->start)
        e.FailAt("start", e.Tag() + " 'start' " + FormatNumber(t.start) + " is before the start " +
                              FormatNumber(it->start) + " of this hand's previous task (line " +
                              std::to_string(it->where.line) + "); tasks of a hand go in time order");
      break;
    }
    s->tasks.push_back(std::move(t));
  }

  void ReadScene(Element& root, SceneDesc* s) {
    s->where = root.where();
    if (!root.Has("version")) root.Fail("<scene> needs 'version' (1)");
    s->version = *root.Integer("version", 1, 1);
    s->name = root.Name("name").value_or("");
    s->angles = root.Enum("angles", kAngleUnits).value_or(AngleUnit::kDegrees);
    unit = s->angles;
    root.CheckAttributes();
    Once once;
    for (Element& e : root.Children({"variable", "character", "obstacles", "physics", "bodies",
                                     "tasks", "camera", "output"})) {
      const std::string_view tag = e.tag();
      if (tag == "variable") {
        VariableDesc v;
        v.where = e.where();
        v.name = e.RequireName("name");
        v.value = e.RequireString("value");
        e.CheckAttributes();
        e.CheckEmpty();
        for (char ch : v.name)
          if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'))
            e.FailAt("name", "<variable> 'name' may use letters, digits and '_', got '" + v.name + "'");
        ReadVariable(e, &v);
        s->variables.push_back(std::move(v));
      } else if (tag == "character") {
        ReadCharacter(e, s);
      } else if (tag == "obstacles") {
        once.Check(e);
        e.CheckAttributes();
        for (Element& o : e.Children({"box", "sphere", "capsule", "mesh"})) ReadObstacle(o, s);
      } else if (tag == "physics") {
        once.Check(e);
        ReadPhysics(e, s);
      } else if (tag == "bodies") {
        once.Check(e);
        e.CheckAttributes();
        for (Element& b : e.Children({"body"})) ReadBody(b, s);
      } else if (tag == "tasks") {
        once.Check(e);
        e.CheckAttributes();
        for (Element& t : e.Children({"reach", "grasp", "place", "release"})) ReadTask(t, s);
      } else if (tag == "camera") {
        once.Check(e);
        CameraDesc c;
        c.where = e.where();
        c.eye = e.Vector<3>("eye", Coordinate()).value_or(c.eye);
        c.target = e.Vector<3>("target", Coordinate()).value_or(c.target);
        c.up = e.Vector<3>("up", Direction()).value_or(c.up);
        c.fov = e.Number("fov", AngleBound(0, 180, true, true, unit)).value_or(ToDegreesIn(45));
        e.CheckAttributes();
        e.CheckEmpty();
        if ((c.eye - c.target).norm() < 1e-9) e.Fail("<camera> 'eye' and 'target' must differ");
        if (c.up.norm() < 1e-9 || c.up.cross(c.target - c.eye).norm() < 1e-9 * c.up.norm())
          e.FailAt("up", "<camera> 'up' must be non-zero and not along the view direction");
        s->camera = c;
      } else if (tag == "output") {
        once.Check(e);
        OutputDesc& o = s->output;
        o.where = e.where();
        o.width = e.Integer("width", 1, kMaxImageSide).value_or(o.width);
        o.height = e.Integer("height", 1, kMaxImageSide).value_or(o.height);
        if (int64_t{o.width} * o.height > kMaxImagePixels)
          e.Fail("<output> " + std::to_string(o.width) + " x " + std::to_string(o.height) + " is " +
                 std::to_string(int64_t{o.width} * o.height) + " pixels; at most " +
                 std::to_string(kMaxImagePixels) + " (four 4K UHD frames)");
        o.fps = e.Number("fps", Bound::OpenClosed(0, kMaxFps, "frames per second")).value_or(o.fps);
        o.duration = e.Number("duration", Duration());
        for (const FileFormat* f : FileFormats()) {
          const std::string path = e.Name(f->name).value_or("");
          if (!path.empty()) o.files[f->name] = path;
        }
        o.frames = e.Name("frames").value_or("");
        if (!o.frames.empty()) {
          try {
            FramePath(o.frames, 0);
          } catch (const std::invalid_argument& ex) {
            e.FailAt("frames", std::string("<output> 'frames': ") + ex.what());
          }
        }
        e.CheckAttributes();
        e.CheckEmpty();
      }
    }
  }

  // Defines the variable in the file's context: expanded once, within the
  // length and depth limits (scene_limits.h).
  void ReadVariable(const Element& e, VariableDesc* v) {
    const auto line = variable_lines.find(v->name);
    if (line != variable_lines.end())
      e.FailAt("name", "variable '" + v->name + "' is already defined at line " + std::to_string(line->second));
    if (ctx->variables.count(v->name) != 0)
      e.FailAt("name", "variable '" + v->name + "' is already defined (predefined, or given by the program)");
    int depth = 0;
    std::string value;
    try {
      value = xml::ExpandVariables(v->value, ctx->variables, ctx->variable_depths, e.where("value"), &depth);
    } catch (const LoadError& error) {
      throw LoadError(error.file(), error.line(), "<variable> '" + v->name + "': " + error.message());
    }
    if (depth > kMaxVariableDepth)
      e.FailAt("value", "<variable> '" + v->name + "' is defined through " + std::to_string(depth) +
                            " levels of variables; at most " + std::to_string(kMaxVariableDepth));
    variable_lines.emplace(v->name, e.line());
    ctx->variables[v->name] = std::move(value);
    ctx->variable_depths[v->name] = depth;
  }

  // The camera's default field of view, 45 degrees, in the scene's unit.
  double ToDegreesIn(double degrees) const {
    return unit == AngleUnit::kDegrees ? degrees : Deg(degrees);
  }
};

FileContext MakeContext(const std::string& file, const XmlReadOptions& options) {
  FileContext ctx;
  ctx.file = file;
  ctx.variables = DefaultVariables(file);
  for (const auto& [k, v] : options.variables) ctx.variables[k] = v;
  ctx.check_files = options.check_files;
  return ctx;
}

}  // namespace

SceneDesc ReadScene(std::string_view text, const std::string& file, const XmlReadOptions& options) {
  tinyxml2::XMLDocument doc;
  const xml::DecodedText decoded = xml::DecodeText(text, file);
  const tinyxml2::XMLElement* root = xml::ParseRoot(&doc, decoded, file, "scene");
  FileContext ctx = MakeContext(file, options);
  SceneReader reader;
  reader.ctx = &ctx;
  Element e(root, &ctx);
  SceneDesc scene;
  reader.ReadScene(e, &scene);
  return scene;
}

SceneDesc ReadSceneFile(const std::string& path, const XmlReadOptions& options) {
  return ReadScene(xml::ReadTextFile(path, kMaxSceneFileBytes), path, options);
}

BehaviorDesc ReadBehavior(std::string_view text, const std::string& file,
                          const XmlReadOptions& options) {
  tinyxml2::XMLDocument doc;
  const xml::DecodedText decoded = xml::DecodeText(text, file);
  const tinyxml2::XMLElement* root = xml::ParseRoot(&doc, decoded, file, "behavior");
  FileContext ctx = MakeContext(file, options);
  Element e(root, &ctx);
  BehaviorDesc b;
  ReadBehaviorBody(e, AngleUnit::kDegrees, &b);
  return b;
}

BehaviorDesc ReadBehaviorFile(const std::string& path, const XmlReadOptions& options) {
  return ReadBehavior(xml::ReadTextFile(path, kMaxSceneFileBytes), path, options);
}

}  // namespace reach
