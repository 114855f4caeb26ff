// Plain data back to scene and behavior XML. Optional values are written when
// present, others when they differ from their default, so read(write(x)) == x.
#include <tinyxml2.h>

#include "reach/ik/math.h"
#include "reach/scene/recorder.h"
#include "reach/scene/scene_xml.h"
#include "xml_util.h"

namespace reach {
namespace {

using xml::FormatNumber;
using xml::FormatNumbers;
using xml::FormatVector;

const char* ArmName(LimbKind k) { return k == LimbKind::kLeftArm ? "left" : "right"; }

const char* TaskTag(TaskDesc::Kind k) {
  switch (k) {
    case TaskDesc::Kind::kGrasp: return "grasp";
    case TaskDesc::Kind::kPlace: return "place";
    case TaskDesc::Kind::kRelease: return "release";
    case TaskDesc::Kind::kReach: break;
  }
  return "reach";
}

const char* WeightName(WeightKind k) {
  switch (k) {
    case WeightKind::kQuadratic: return "quadratic";
    case WeightKind::kSmoothstep: return "smoothstep";
    case WeightKind::kConstant: return "constant";
    case WeightKind::kCustom: return "custom";
  }
  return "?";
}

class Writer {
 public:
  Writer() : printer_(nullptr, false) { printer_.PushHeader(false, true); }

  void Open(const char* tag) { printer_.OpenElement(tag); }
  void Close() { printer_.CloseElement(); }
  void Attr(const char* name, const std::string& value) { printer_.PushAttribute(name, value.c_str()); }
  void Attr(const char* name, const char* value) { printer_.PushAttribute(name, value); }
  void Num(const char* name, double v) { Attr(name, FormatNumber(v)); }
  void Int(const char* name, int v) { Attr(name, std::to_string(v)); }
  void Bool(const char* name, bool v) { Attr(name, v ? "true" : "false"); }
  template <int N>
  void Vec(const char* name, const Eigen::Matrix<double, N, 1>& v) {
    Attr(name, FormatVector<N>(v));
  }
  void Nums(const char* name, const std::vector<double>& v) { Attr(name, FormatNumbers(v)); }
  void Comment(const char* text) { printer_.PushComment(text); }
  std::string Text() const { return std::string(printer_.CStr()); }

 private:
  tinyxml2::XMLPrinter printer_;
};

void WriteRotation(Writer& w, const RotationDesc& r) {
  if (r.kind == RotationDesc::Kind::kEuler) w.Vec<3>("euler", r.euler);
  if (r.kind == RotationDesc::Kind::kQuaternion) w.Vec<4>("quaternion", r.quaternion);
}

void WriteTransform(Writer& w, const TransformDesc& t) {
  if (t.position != Eigen::Vector3d::Zero()) w.Vec<3>("position", t.position);
  WriteRotation(w, t.rotation);
}

void WriteJointValues(Writer& w, const std::vector<JointValuesDesc>& joints) {
  for (const JointValuesDesc& j : joints) {
    w.Open("joint");
    w.Attr("name", j.joint);
    w.Nums("values", j.values);
    w.Close();
  }
}

void WriteSwivel(Writer& w, const std::optional<SwivelDesc>& s) {
  if (!s) return;
  w.Open("swivel");
  w.Num("initial", s->initial);
  w.Num("min", s->min);
  w.Num("max", s->max);
  w.Close();
}

// The body of a behavior: the root of a behavior file, or inline in a scene
// (`inline_unit`: the scene's unit, the default of an inline behavior).
void WriteBehaviorElement(Writer& w, const BehaviorDesc& b, const BehaviorRefDesc* ref,
                          std::optional<AngleUnit> inline_unit) {
  w.Open("behavior");
  if (ref != nullptr) {
    w.Attr("arm", ArmName(ref->arm));
  } else {
    w.Attr("arm", ArmName(b.arm));
  }
  if (!b.name.empty()) w.Attr("name", b.name);
  if (!inline_unit || b.angles != *inline_unit) w.Attr("angles", ToString(b.angles));
  if (b.range || b.frame_margin) {
    w.Open("range");
    if (b.range) w.Vec<2>("base-swing", *b.range);
    if (b.frame_margin) w.Num("frame-margin", *b.frame_margin);
    w.Close();
  }
  w.Open("weight");
  w.Attr("kind", WeightName(b.weight.kind));
  if (b.weight.arm_length) w.Num("arm-length", *b.weight.arm_length);
  if (b.weight.kind == WeightKind::kQuadratic) w.Num("k", b.weight.k);
  if (b.weight.kind == WeightKind::kConstant) w.Num("constant", b.weight.constant);
  w.Close();
  const SearchDesc& s = b.search;
  if (s.initial || s.min || s.max || s.step || s.growth || s.max_tests || s.use_limit_intervals) {
    w.Open("search");
    if (s.initial) w.Num("initial", *s.initial);
    if (s.min) w.Num("min", *s.min);
    if (s.max) w.Num("max", *s.max);
    if (s.step) w.Num("step", *s.step);
    if (s.growth) w.Num("growth", *s.growth);
    if (s.max_tests) w.Int("max-tests", *s.max_tests);
    if (s.use_limit_intervals) w.Bool("limit-intervals", *s.use_limit_intervals);
    w.Close();
  }
  w.Open("layout");
  for (const LayoutJointDesc& j : b.layout) {
    w.Open("joint");
    w.Attr("name", j.name);
    w.Attr("type", ToString(j.type));
    w.Close();
  }
  w.Close();
  if (!b.neutral.empty()) {
    w.Open("neutral");
    WriteJointValues(w, b.neutral);
    w.Close();
  }
  for (const FrameKeyDesc& k : b.frame_keys) {
    w.Open("frame-key");
    w.Int("corner", k.corner);
    WriteJointValues(w, k.joints);
    WriteSwivel(w, k.swivel);
    w.Close();
  }
  for (const BehaviorKeyDesc& k : b.keys) {
    w.Open("key");
    w.Vec<2>("swing", k.swing);
    WriteJointValues(w, k.joints);
    WriteSwivel(w, k.swivel);
    w.Close();
  }
  w.Close();
}

void WriteCharacter(Writer& w, const SceneDesc& scene, const CharacterDesc& c) {
  const bool builtin = c.asset == kBuiltinDefaultCharacter;
  w.Open("character");
  w.Attr("name", c.name);
  w.Attr("asset", c.asset);
  if (!c.fallback.empty()) w.Attr("fallback", c.fallback);
  if (!builtin) {
    if (c.scale != 1) w.Num("scale", c.scale);
    if (c.up != UpAxis::kY) w.Attr("up", ToString(c.up));
    if (c.forward != Eigen::Vector3d::UnitZ()) w.Vec<3>("forward", c.forward);
    if (c.ground) w.Bool("ground", true);
  }
  if (!c.guess_limbs) w.Bool("guess-limbs", false);
  if (c.right_weight != 0.5) w.Num("right-weight", c.right_weight);
  if (c.placement != TransformDesc{}) {
    w.Open("placement");
    WriteTransform(w, c.placement);
    w.Close();
  }
  for (const LimbMapDesc& l : c.limbs) {
    w.Open("limb");
    w.Attr("kind", ToString(l.kind));
    w.Attr("base", l.base);
    w.Attr("mid", l.mid);
    w.Attr("end", l.end);
    if (l.end_offset) w.Vec<3>("end-offset", *l.end_offset);
    const LimbLimitsDesc& m = l.limits;
    if (m.base_swing || m.base_twist || m.mid_flexion || m.mid_twist || m.end_swing) {
      w.Open("limits");
      if (m.base_swing) w.Vec<2>("base-swing", *m.base_swing);
      if (m.base_twist) w.Vec<2>("base-twist", *m.base_twist);
      if (m.mid_flexion) w.Vec<2>("mid-flexion", *m.mid_flexion);
      if (m.mid_twist) w.Vec<2>("mid-twist", *m.mid_twist);
      if (m.end_swing) w.Vec<2>("end-swing", *m.end_swing);
      w.Close();
    }
    w.Close();
  }
  for (const JointAliasDesc& a : c.aliases) {
    w.Open("alias");
    w.Attr("role", a.role);
    w.Attr("joint", a.joint);
    w.Close();
  }
  const BodyPartsDesc& b = c.body_parts;
  if (b.fit != PartFit::kDefault || b.hulls || b.adjacent_hops != 1 || b.rest_clearance != 0 ||
      !b.parts.empty() || !b.ignored.empty()) {
    w.Open("body-parts");
    if (b.fit != PartFit::kDefault) w.Attr("fit", ToString(b.fit));
    if (b.hulls) w.Bool("hulls", true);
    if (b.adjacent_hops != 1) w.Int("adjacent-hops", b.adjacent_hops);
    if (b.rest_clearance != 0) w.Num("rest-clearance", b.rest_clearance);
    for (const PartDesc& p : b.parts) {
      w.Open(p.shape == PartDesc::Shape::kCapsule ? "capsule" : "hull");
      w.Attr("name", p.name);
      w.Attr("bone", p.bone);
      if (p.shape == PartDesc::Shape::kCapsule) {
        w.Vec<3>("a", p.a);
        if (p.b != p.a) w.Vec<3>("b", p.b);
        w.Num("radius", p.radius);
      } else {
        std::vector<double> flat;
        for (const Eigen::Vector3d& q : p.points) flat.insert(flat.end(), {q.x(), q.y(), q.z()});
        w.Nums("points", flat);
      }
      w.Close();
    }
    for (const IgnoredPairDesc& pair : b.ignored) {
      w.Open("ignore");
      w.Attr("a", pair.a);
      w.Attr("b", pair.b);
      w.Close();
    }
    w.Close();
  }
  const InitialPostureDesc& ip = c.initial;
  if (ip.from != InitialPostureDesc::From::kDefault || ip.relax || !ip.limbs.empty() || !ip.joints.empty()) {
    w.Open("initial-posture");
    static const char* const kFrom[] = {"default", "rest", "frame"};
    static const char* const kRelax[] = {"auto", "always", "never"};
    if (ip.from != InitialPostureDesc::From::kDefault) w.Attr("from", kFrom[static_cast<int>(ip.from)]);
    if (ip.from == InitialPostureDesc::From::kFrame) w.Int("frame", ip.frame);
    if (ip.relax) w.Attr("relax", kRelax[static_cast<int>(*ip.relax)]);
    for (const LimbConfigDesc& l : ip.limbs) {
      w.Open("limb");
      w.Attr("kind", ToString(l.kind));
      w.Vec<7>("config", l.values);
      w.Close();
    }
    for (const PostureJointDesc& j : ip.joints) {
      w.Open("joint");
      w.Attr("name", j.joint);
      w.Attr("type", ToString(j.type));
      w.Nums("values", j.values);
      w.Close();
    }
    w.Close();
  }
  for (const BehaviorRefDesc& r : c.behaviors) {
    if (r.inline_behavior) {
      WriteBehaviorElement(w, *r.inline_behavior, &r, scene.angles);
    } else {
      w.Open("behavior");
      w.Attr("arm", ArmName(r.arm));
      w.Attr("file", r.file);
      if (r.mirror) w.Bool("mirror", true);
      w.Close();
    }
  }
  w.Close();
}

void WriteObstacle(Writer& w, const ObstacleDesc& o) {
  switch (o.kind) {
    case ObstacleDesc::Kind::kBox:
      w.Open("box");
      w.Attr("name", o.name);
      WriteTransform(w, o.pose);
      w.Vec<3>("half-extents", o.half_extents);
      break;
    case ObstacleDesc::Kind::kSphere:
      w.Open("sphere");
      w.Attr("name", o.name);
      if (o.pose.position != Eigen::Vector3d::Zero()) w.Vec<3>("position", o.pose.position);
      w.Num("radius", o.radius);
      break;
    case ObstacleDesc::Kind::kCapsule:
      w.Open("capsule");
      w.Attr("name", o.name);
      WriteTransform(w, o.pose);
      w.Num("radius", o.radius);
      w.Num("half-length", o.half_length);
      break;
    case ObstacleDesc::Kind::kMesh:
      w.Open("mesh");
      w.Attr("name", o.name);
      w.Attr("file", o.file);
      WriteTransform(w, o.pose);
      if (o.scale != 1) w.Num("scale", o.scale);
      if (o.up != UpAxis::kY) w.Attr("up", ToString(o.up));
      if (o.closed) w.Bool("closed", true);
      break;
  }
  w.Close();
}

void WritePhysics(Writer& w, const PhysicsDesc& p) {
  const PhysicsDesc d;
  w.Open("physics");
  if (p.gravity != d.gravity) w.Vec<3>("gravity", p.gravity);
  if (p.rate != d.rate) w.Num("rate", p.rate);
  if (p.max_substeps != d.max_substeps) w.Int("max-substeps", p.max_substeps);
  if (p.solver_iterations != d.solver_iterations) w.Int("solver-iterations", p.solver_iterations);
  if (p.sleeping != d.sleeping) w.Bool("sleeping", p.sleeping);
  if (p.friction != d.friction) w.Num("friction", p.friction);
  if (p.restitution != d.restitution) w.Num("restitution", p.restitution);
  w.Close();
}

void WriteBodyShape(Writer& w, const BodyDesc& b) {
  w.Open(ToString(b.shape));
  switch (b.shape) {
    case BodyShapeKind::kBox: w.Vec<3>("half-extents", b.half_extents); break;
    case BodyShapeKind::kSphere: w.Num("radius", b.radius); break;
    case BodyShapeKind::kCapsule:
      w.Num("radius", b.radius);
      w.Num("half-length", b.half_length);
      break;
    case BodyShapeKind::kHull: {
      std::vector<double> flat;
      for (const Eigen::Vector3d& q : b.points) flat.insert(flat.end(), {q.x(), q.y(), q.z()});
      w.Nums("points", flat);
      break;
    }
    case BodyShapeKind::kMesh:
      w.Attr("file", b.file);
      if (b.scale != 1) w.Num("scale", b.scale);
      if (b.up != UpAxis::kY) w.Attr("up", ToString(b.up));
      break;
  }
  w.Close();
}

void WriteBody(Writer& w, const BodyDesc& b) {
  const BodyDesc d;
  w.Open("body");
  w.Attr("name", b.name);
  if (b.motion != d.motion) w.Attr("motion", ToString(b.motion));
  if (b.mass) w.Num("mass", *b.mass);
  if (b.friction != d.friction) w.Num("friction", b.friction);
  if (b.restitution != d.restitution) w.Num("restitution", b.restitution);
  if (b.rolling_friction != d.rolling_friction) w.Num("rolling-friction", b.rolling_friction);
  if (b.linear_damping != d.linear_damping) w.Num("linear-damping", b.linear_damping);
  if (b.angular_damping != d.angular_damping) w.Num("angular-damping", b.angular_damping);
  WriteTransform(w, b.pose);
  if (b.velocity != d.velocity) w.Vec<3>("velocity", b.velocity);
  if (b.angular_velocity != d.angular_velocity) w.Vec<3>("angular-velocity", b.angular_velocity);
  if (b.ground) w.Bool("ground", true);
  WriteBodyShape(w, b);
  if (!b.path.empty()) {
    w.Open("path");
    if (b.path_end != d.path_end) w.Attr("end", ToString(b.path_end));
    for (const PathKeyDesc& k : b.path) {
      w.Open("key");
      w.Num("time", k.time);
      WriteTransform(w, k.pose);
      w.Close();
    }
    w.Close();
  }
  w.Close();
}

}  // namespace

std::string WriteScene(const SceneDesc& scene) {
  Writer w;
  w.Open("scene");
  w.Int("version", scene.version);
  if (!scene.name.empty()) w.Attr("name", scene.name);
  if (scene.angles != AngleUnit::kDegrees) w.Attr("angles", ToString(scene.angles));
  for (const VariableDesc& v : scene.variables) {
    w.Open("variable");
    w.Attr("name", v.name);
    w.Attr("value", v.value);
    w.Close();
  }
  for (const CharacterDesc& c : scene.characters) WriteCharacter(w, scene, c);
  if (!scene.obstacles.empty()) {
    w.Open("obstacles");
    for (const ObstacleDesc& o : scene.obstacles) WriteObstacle(w, o);
    w.Close();
  }
  if (scene.physics) WritePhysics(w, *scene.physics);
  if (!scene.bodies.empty()) {
    w.Open("bodies");
    for (const BodyDesc& b : scene.bodies) WriteBody(w, b);
    w.Close();
  }
  if (!scene.tasks.empty()) {
    w.Open("tasks");
    for (const TaskDesc& t : scene.tasks) {
      w.Open(TaskTag(t.kind));
      if (!t.character.empty()) w.Attr("character", t.character);
      w.Attr("hand", ArmName(t.hand));
      if (!t.body.empty()) w.Attr("body", t.body);
      if (t.kind != TaskDesc::Kind::kRelease) {
        if (t.space != TaskDesc::Space::kWorld) w.Attr("space", "character");
        w.Vec<3>("position", t.position);
      }
      if (t.orientation) {
        if (t.orientation->kind == RotationDesc::Kind::kIdentity)
          w.Vec<4>("quaternion", Eigen::Vector4d(1, 0, 0, 0));
        else
          WriteRotation(w, *t.orientation);
      }
      if (t.start != 0) w.Num("start", t.start);
      if (t.duration) w.Num("duration", *t.duration);
      if (t.hold) w.Num("hold", *t.hold);
      w.Close();
    }
    w.Close();
  }
  if (scene.camera) {
    w.Open("camera");
    w.Vec<3>("eye", scene.camera->eye);
    w.Vec<3>("target", scene.camera->target);
    w.Vec<3>("up", scene.camera->up);
    w.Num("fov", scene.camera->fov);
    w.Close();
  }
  const OutputDesc& o = scene.output;
  const OutputDesc d;
  if (o.width != d.width || o.height != d.height || o.fps != d.fps || o.duration ||
      !o.files.empty() || !o.frames.empty()) {
    w.Open("output");
    if (o.width != d.width) w.Int("width", o.width);
    if (o.height != d.height) w.Int("height", o.height);
    if (o.fps != d.fps) w.Num("fps", o.fps);
    if (o.duration) w.Num("duration", *o.duration);
    for (const FileFormat* f : FileFormats()) {
      const auto it = o.files.find(f->name);
      if (it != o.files.end()) w.Attr(f->name, it->second);
    }
    if (!o.frames.empty()) w.Attr("frames", o.frames);
    w.Close();
  }
  w.Close();
  return w.Text();
}

void SaveScene(const SceneDesc& scene, const std::string& path) {
  xml::WriteTextFile(path, WriteScene(scene));
}

std::string WriteBehavior(const BehaviorDesc& behavior) {
  Writer w;
  WriteBehaviorElement(w, behavior, nullptr, std::nullopt);
  return w.Text();
}

void SaveBehavior(const BehaviorDesc& behavior, const std::string& path) {
  xml::WriteTextFile(path, WriteBehavior(behavior));
}

}  // namespace reach
