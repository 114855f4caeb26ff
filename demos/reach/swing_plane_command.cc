#include "swing_plane_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <sstream>

#include "command.h"
#include "options.h"
#include "reach/ik/math.h"
#include "reach/render/renderer.h"
#include "reach/scene/load_error.h"
#include "reach/scene/scene.h"
#include "run_command.h"
#include "scene_view.h"

namespace reach::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kUsage = R"(usage: reach swing-plane [behavior.xml | scene.xml] [options]

The paper's Figure 8 for a body behavior: on the left its swing plane (the
shoulder swing (sx, sy) of eq. 8, degrees) with the Delaunay triangulation
of the key swings, the valid swing ellipse (eq. 7), the keys (squares: the
four frame keys) and the query swing, the triangle holding it shaded and its
three keys' barycentric weights written; on the right the character in the
posture the method gives for a target in the query's direction: the blended
key posture p_B applied with u = f_weight(d), legs and arm solved.

The file is a behavior (applied to the built-in character; default:
{behavior}) or a scene (its first character with a behavior,
or --character).

Options:
  --query SX,SY      the query swing in degrees (default: the centroid of the
                     first three keys that are not frame keys)
  --arm right|left   the arm whose behavior to show (a scene; default: right,
                     or the arm that has one)
  --character NAME   the scene's character (default: the first with a behavior)
  --distance F       target distance as a fraction of the arm's reach
                     (default 0.85)
  --out FILE         the PNG (default: out/swing_plane/<behavior>_swing_plane.png)
  --size WxH         the figure's size (default 1280x640; the plot is the left
                     HxH square)
  --device D         auto (default), software or gpu
  -h, --help         show this help

Exit status: 0 when the PNG was written; 1 when the file cannot be loaded or
has no behavior, the renderer cannot start or the PNG cannot be written; 2
for a bad option.
)";

// --- 2D drawing on an Image, anti-aliased by coverage ---

void Blend(Image* image, int x, int y, uint32_t color, double alpha) {
  if (x < 0 || y < 0 || x >= image->width || y >= image->height || alpha <= 0) return;
  alpha = std::min(alpha, 1.0);
  uint8_t* p = image->pixel(x, y);
  const double c[3] = {static_cast<double>((color >> 16) & 0xff), static_cast<double>((color >> 8) & 0xff),
                       static_cast<double>(color & 0xff)};
  for (int k = 0; k < 3; ++k) {
    p[k] = static_cast<uint8_t>(std::lround((1 - alpha) * p[k] + alpha * c[k]));
  }
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

void Line(Image* image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width,
          uint32_t color, double alpha = 1) {
  const double r = 0.5 * width;
  const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x()) - r - 1));
  const int x1 = static_cast<int>(std::ceil(std::max(a.x(), b.x()) + r + 1));
  const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y()) - r - 1));
  const int y1 = static_cast<int>(std::ceil(std::max(a.y(), b.y()) + r + 1));
  for (int y = std::max(0, y0); y <= std::min(image->height - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(image->width - 1, x1); ++x) {
      const double d = SegmentDistance(Eigen::Vector2d(x + 0.5, y + 0.5), a, b);
      Blend(image, x, y, color, alpha * std::clamp(r + 0.5 - d, 0.0, 1.0));
    }
  }
}

void Disk(Image* image, const Eigen::Vector2d& c, double radius, uint32_t color) {
  Line(image, c, c, 2 * radius, color);
}

void Triangle(Image* image, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
              const Eigen::Vector2d& c, uint32_t color, double alpha) {
  const auto edge = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double area = edge(a, b, c);
  if (std::abs(area) < 1e-12) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
  const int x1 = std::min(image->width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
  const int y1 = std::min(image->height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      const double w0 = edge(b, c, p) / area, w1 = edge(c, a, p) / area, w2 = edge(a, b, p) / area;
      if (w0 >= 0 && w1 >= 0 && w2 >= 0) Blend(image, x, y, color, alpha);
    }
  }
}

void FillRect(Image* image, int x0, int y0, int w, int h, uint32_t color) {
  for (int y = std::max(0, y0); y < std::min(image->height, y0 + h); ++y) {
    for (int x = std::max(0, x0); x < std::min(image->width, x0 + w); ++x) Blend(image, x, y, color, 1);
  }
}

std::string Degrees1(double radians) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", ToDeg(radians));
  return text;
}

// Scale (px per rad) and centre of the plot square.
struct PlotFrame {
  double scale = 1;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
};
PlotFrame MakeFrame(const BodyBehavior& behavior, int x0, int y0, int size) {
  const SwingTriangulation& t = behavior.triangulation();
  const double margin = 0.12 * size;
  PlotFrame f;
  f.scale = (size - 2 * margin) / (2 * std::max(t.half_x(), t.half_y()));
  f.centre = Eigen::Vector2d(x0 + 0.5 * size, y0 + 0.5 * size);
  return f;
}

// The first element's name of an XML text ("scene", "behavior"), skipping
// the declaration and comments.
std::string RootElement(const std::string& text) {
  size_t at = 0;
  while ((at = text.find('<', at)) != std::string::npos) {
    if (text.compare(at, 4, "<!--") == 0) {
      const size_t end = text.find("-->", at);
      if (end == std::string::npos) return {};
      at = end + 3;
      continue;
    }
    if (text.compare(at, 2, "<?") == 0 || text.compare(at, 2, "<!") == 0) {
      ++at;
      continue;
    }
    size_t end = at + 1;
    while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '-')) ++end;
    return text.substr(at + 1, end - at - 1);
  }
  return {};
}

bool ParseQuery(std::string_view text, Eigen::Vector2d* query) {
  const size_t comma = text.find(',');
  if (comma == std::string_view::npos) return false;
  double sx = 0, sy = 0;
  if (!ParseFinite(text.substr(0, comma), &sx) || !ParseFinite(text.substr(comma + 1), &sy)) return false;
  *query = Eigen::Vector2d(Deg(sx), Deg(sy));
  return true;
}

}  // namespace

Eigen::Vector2d SwingToPixel(const BodyBehavior& behavior, const Eigen::Vector2d& s, int x0, int y0,
                             int size) {
  const PlotFrame f = MakeFrame(behavior, x0, y0, size);
  return f.centre + f.scale * Eigen::Vector2d(s.x(), -s.y());  // sy up
}

void DrawSwingPlot(const SwingPlot& plot, int x0, int y0, int size, Image* image) {
  const BodyBehavior& b = *plot.behavior;
  const SwingTriangulation& t = b.triangulation();
  FillRect(image, x0, y0, size, size, 0xf6f4ef);
  const auto px = [&](const Eigen::Vector2d& s) { return SwingToPixel(b, s, x0, y0, size); };
  const double unit = std::max(1.0, size / 640.0);  // line widths scale with the figure
  const int text_scale = std::max(1, static_cast<int>(std::lround(size / 320.0)));

  // Axes through (0, 0).
  Line(image, px({-t.half_x(), 0}), px({t.half_x(), 0}), unit, 0xc8c4bc);
  Line(image, px({0, -t.half_y()}), px({0, t.half_y()}), unit, 0xc8c4bc);
  // The query's triangle, shaded.
  const bool have_keys = plot.keys[0] != kNoKey && b.HasKey(plot.keys[0]) && b.HasKey(plot.keys[1]) &&
                         b.HasKey(plot.keys[2]);
  if (have_keys) {
    Triangle(image, px(b.Swing(plot.keys[0])), px(b.Swing(plot.keys[1])), px(b.Swing(plot.keys[2])),
             0xf0c040, 0.45);
  }
  // The triangulation.
  for (int i = 0; i < t.TriangleCount(); ++i) {
    const std::array<VertexId, 3> v = t.Triangle(i);
    for (int k = 0; k < 3; ++k) {
      Line(image, px(t.Position(v[static_cast<size_t>(k)])), px(t.Position(v[static_cast<size_t>((k + 1) % 3)])),
           1.4 * unit, 0x5a5a5a);
    }
  }
  // The valid swing ellipse (eq. 7).
  const SwingEllipse& e = b.valid_range();
  Eigen::Vector2d prev = px({e.rx, 0});
  for (int i = 1; i <= 180; ++i) {
    const double a = 2 * kPi * i / 180;
    const Eigen::Vector2d p = px({e.rx * std::cos(a), e.ry * std::sin(a)});
    Line(image, prev, p, 2.5 * unit, 0x2a62c8);
    prev = p;
  }
  // Keys.
  for (KeyId k : b.Keys()) {
    const Eigen::Vector2d p = px(b.Swing(k));
    if (BodyBehavior::IsFrameKey(k)) {
      const int r = static_cast<int>(std::lround(5 * unit));
      FillRect(image, static_cast<int>(p.x()) - r, static_cast<int>(p.y()) - r, 2 * r + 1, 2 * r + 1, 0x404040);
    } else {
      Disk(image, p, 6 * unit, 0x1f7a3c);
    }
    DrawText(image, static_cast<int>(p.x() + 7 * unit), static_cast<int>(p.y() - 14 * unit), std::to_string(k),
             0x1f1f1f, text_scale, false);
  }
  if (have_keys) {
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d p = px(b.Swing(plot.keys[static_cast<size_t>(i)]));
      char w[32];
      std::snprintf(w, sizeof w, "W=%.2f", plot.weights[i]);
      DrawText(image, static_cast<int>(p.x() + 7 * unit), static_cast<int>(p.y() + 4 * unit), w, 0x8a5a00,
               text_scale, false);
    }
  }
  // The query.
  const Eigen::Vector2d q = px(plot.query);
  Disk(image, q, 7 * unit, 0xffffff);
  Disk(image, q, 5.5 * unit, 0xd02020);
  Line(image, q - Eigen::Vector2d(11 * unit, 0), q + Eigen::Vector2d(11 * unit, 0), 1.5 * unit, 0xd02020);
  Line(image, q - Eigen::Vector2d(0, 11 * unit), q + Eigen::Vector2d(0, 11 * unit), 1.5 * unit, 0xd02020);

  // Labels.
  const int line = 9 * text_scale;
  DrawText(image, x0 + 6 * text_scale, y0 + 6 * text_scale, plot.title, 0x101010, text_scale, false);
  DrawText(image, x0 + 6 * text_scale, y0 + 6 * text_scale + line,
           "QUERY (" + Degrees1(plot.query.x()) + ", " + Degrees1(plot.query.y()) + ") DEG", 0xb01818, text_scale,
           false);
  const Eigen::Vector2d right = px({t.half_x(), 0}), top = px({0, t.half_y()});
  DrawText(image, static_cast<int>(right.x()) - 10 * text_scale * 6, static_cast<int>(right.y()) + 4 * text_scale,
           "SX " + Degrees1(t.half_x()), 0x303030, text_scale, false);
  DrawText(image, static_cast<int>(top.x()) + 4 * text_scale, static_cast<int>(top.y()) - line,
           "SY " + Degrees1(t.half_y()), 0x303030, text_scale, false);
  DrawText(image, x0 + 6 * text_scale, y0 + size - 2 * line,
           "BLUE: VALID SWING ELLIPSE  SQUARES: FRAME KEYS", 0x303030, text_scale, false);
  DrawText(image, x0 + 6 * text_scale, y0 + size - line, "GREEN: KEYS  RED: QUERY  YELLOW: ITS TRIANGLE",
           0x303030, text_scale, false);
}

// What the command line asks for.
struct SwingPlaneConfig {
  std::string file, out_path, character_name, device_name = "auto";
  std::optional<Eigen::Vector2d> query;  // swing, rad; default: DefaultQuery
  std::optional<Hand> arm;
  double fraction = 0.85;  // of the arm's reach
  int width = 1280, height = 640;
  bool help = false;
};

void ReadSwingPlaneOptions(OptionReader& r, SwingPlaneConfig* c) {
  std::string &file = c->file, &out_path = c->out_path, &character_name = c->character_name,
              &device_name = c->device_name;
  std::optional<Eigen::Vector2d>& query = c->query;
  std::optional<Hand>& arm = c->arm;
  double& fraction = c->fraction;
  int &width = c->width, &height = c->height;
  bool& help = c->help;
  while (r.Next() && r.error().empty()) {
    const std::string_view name = r.name();
    std::string_view v;
    if (r.positional()) {
      if (!file.empty()) {
        r.Fail("unexpected argument '" + std::string(name) + "' (one file at most)");
      } else {
        file = name;
      }
    } else if (name == "-h" || name == "--help") {
      if (r.Flag()) help = true;
    } else if (name == "--query") {
      Eigen::Vector2d q;
      if (r.Value(&v)) {
        if (ParseQuery(v, &q)) {
          query = q;
        } else {
          r.Fail("option --query: '" + std::string(v) + "' is not SX,SY in degrees (e.g. --query 30,-20)");
        }
      }
    } else if (name == "--arm") {
      if (r.Value(&v)) {
        if (v == "right") {
          arm = Hand::kRight;
        } else if (v == "left") {
          arm = Hand::kLeft;
        } else {
          r.Fail("option --arm: '" + std::string(v) + "' is not right or left");
        }
      }
    } else if (name == "--character") {
      if (r.Value(&v)) character_name = v;
    } else if (name == "--distance") {
      if (r.Value(&v) && (!ParseFinite(v, &fraction) || fraction <= 0 || fraction > 1.2)) {
        r.Fail("option --distance: '" + std::string(v) + "' is not a fraction of the reach in (0, 1.2]");
      }
    } else if (name == "--out") {
      if (r.Value(&v)) {
        if (v.empty()) {
          r.Fail("option --out: the file name is empty");
        } else {
          out_path = v;
        }
      }
    } else if (name == "--size") {
      if (r.Value(&v) && (!ParseSize(v, &width, &height) || width <= height)) {
        r.Fail("option --size: '" + std::string(v) +
               "' is not WIDTHxHEIGHT with WIDTH > HEIGHT (the plot is the left HEIGHTxHEIGHT square)");
      }
    } else if (name == "--device") {
      RenderDevice device;
      if (r.Value(&v)) {
        if (ParseRenderDevice(v, &device)) {
          device_name = v;
        } else {
          r.Fail("option --device: '" + std::string(v) + "' is not one of auto, software, gpu");
        }
      }
    } else {
      r.Fail("unknown option " + std::string(name));
    }
  }
}

// The file itself when it is a scene, else the built-in character with the
// behavior file on its arm. Throws LoadError (or what the loader throws).
std::shared_ptr<const Scene> LoadSwingPlaneScene(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw LoadError(file, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string root = RootElement(text.str());
  if (root == "scene") {
    return std::make_shared<const Scene>(LoadScene(file));
  } else if (root == "behavior") {
    const BehaviorDesc behavior = ReadBehaviorFile(file);
    SceneDesc desc;
    desc.name = behavior.name.empty() ? "swing_plane" : behavior.name;
    CharacterDesc c;
    c.name = "character";
    c.asset = kBuiltinDefaultCharacter;
    BehaviorRefDesc ref;
    ref.arm = behavior.arm;
    ref.file = fs::absolute(file).string();
    c.behaviors.push_back(ref);
    desc.characters.push_back(c);
    desc.output.duration = 1.0;
    return std::make_shared<const Scene>(BuildScene(desc, fs::absolute(file).string()));
  } else {
    throw LoadError(file, 0, "expected a <behavior> or a <scene> file, found <" + root + ">");
  }
}

// The character (by name, or the first) and the arm with a behavior, or a
// message on `err` and false.
bool FindBehaviorArm(const Scene& scene, const SwingPlaneConfig& config, int* character_out,
                     Hand* hand_out, std::ostream& err) {
  const std::string& file = config.file;
  const std::string& character_name = config.character_name;
  const std::optional<Hand>& arm = config.arm;
  int character = -1;
  Hand hand = arm.value_or(Hand::kRight);
  for (size_t c = 0; c < scene.characters.size() && character < 0; ++c) {
    const SceneCharacter& sc = scene.characters[c];
    if (!character_name.empty() && sc.name != character_name) continue;
    for (Hand h : {Hand::kRight, Hand::kLeft}) {
      if (arm && h != *arm) continue;
      if (sc.setup.behaviors[static_cast<size_t>(h)]) {
        character = static_cast<int>(c);
        hand = h;
        break;
      }
    }
    if (!character_name.empty() && character < 0) {
      err << "reach swing-plane: character '" << character_name << "' has no behavior"
          << (arm ? std::string(" on the ") + ToString(*arm) + " arm" : std::string()) << '\n';
      return false;
    }
  }
  if (character < 0) {
    err << "reach swing-plane: " << file << ": "
        << (character_name.empty() ? "no character has a behavior"
                                   : "no character is called '" + character_name + "'")
        << (arm ? std::string(" (on the ") + ToString(*arm) + " arm)" : std::string())
        << ": add <behavior arm=\"right\" file=\"...\"/> to a <character>\n";
    return false;
  }
  *character_out = character;
  *hand_out = hand;
  return true;
}

// The centroid of the first triangle with no frame key: strictly inside it,
// so all three keys get a weight.
Eigen::Vector2d DefaultQuery(const BodyBehavior& behavior) {
  const SwingTriangulation& t = behavior.triangulation();
  for (int i = 0; i < t.TriangleCount(); ++i) {
    const std::array<VertexId, 3> v = t.Triangle(i);
    if (SwingTriangulation::IsFrameVertex(v[0]) || SwingTriangulation::IsFrameVertex(v[1]) ||
        SwingTriangulation::IsFrameVertex(v[2])) {
      continue;
    }
    return (t.Position(v[0]) + t.Position(v[1]) + t.Position(v[2])) / 3;
  }
  return Eigen::Vector2d::Zero();
}

// The character and its target seen from the reaching arm's side, into
// `render`. Throws what the renderer throws.
void RenderPosture(const Scene& scene, SceneRun& run, int character, Hand hand,
                   const HandTarget& target, const RendererOptions& ro, Image* render) {
  const CharacterComponent* cc = run.world().Get<CharacterComponent>(run.entity(character));
  Renderer renderer(ro);
  SceneViewOptions vo;
  vo.trails = false;
  vo.hud = false;
  SceneView view(&renderer, scene, vo);
  Eigen::Vector3d lo, hi;
  CharacterBounds(run, character, &lo, &hi);
  lo = lo.cwiseMin(target.position_ws);
  hi = hi.cwiseMax(target.position_ws);
  const Eigen::Matrix3d axes = cc->model_to_world.rotation.toRotationMatrix() * cc->character->body_axes();
  const Eigen::Vector3d left = axes.col(0), up = axes.col(1), forward = axes.col(2);
  const Eigen::Vector3d side = hand == Hand::kRight ? -left : left;
  // From the reaching arm's side and ahead: the arm is seen across, not end-on.
  const Eigen::Vector3d view_dir = (-side - 0.8 * forward - 0.3 * up).normalized();
  const Camera camera = FrameBox(lo, hi, view_dir, static_cast<double>(ro.width) / ro.height,
                                 0.785398163397448, 1.05);
  view.Render(run, camera, render);
}

int RunSwingPlane(std::span<const std::string_view> args, std::istream&, std::ostream& out,
                  std::ostream& err) {
  const std::string default_behavior = ResourcePath("behaviors/normal.xml");
  SwingPlaneConfig config;
  OptionReader r(args);
  ReadSwingPlaneOptions(r, &config);
  if (!r.error().empty()) {
    err << "reach swing-plane: " << r.error() << "\n(see reach swing-plane --help)\n";
    return kExitUsage;
  }
  if (config.help) {
    std::string text(kUsage);
    text.replace(text.find("{behavior}"), 10, default_behavior);
    out << text;
    return out.flush() ? kExitOk : kExitFailure;
  }
  if (config.file.empty()) config.file = default_behavior;
  const std::string& file = config.file;
  const int width = config.width, height = config.height;
  const double fraction = config.fraction;

  // The scene: the file itself, or the built-in character with the behavior.
  std::shared_ptr<const Scene> scene;
  try {
    scene = LoadSwingPlaneScene(file);
  } catch (const std::exception& e) {
    err << "reach swing-plane: cannot load " << e.what() << '\n';
    return kExitFailure;
  }

  // Which character and arm.
  int character = -1;
  Hand hand = Hand::kRight;
  if (!FindBehaviorArm(*scene, config, &character, &hand, err)) return kExitFailure;
  const SceneCharacter& sc = scene->characters[static_cast<size_t>(character)];
  const BodyBehavior& behavior = *sc.setup.behaviors[hand];
  const Eigen::Vector2d query = config.query.value_or(DefaultQuery(behavior));

  // The method's posture for a target in the query's direction: the swing
  // (2D axis-angle in x-y) turns the shoulder frame's +z onto it.
  SceneRun run(scene);
  const Entity entity = run.entity(character);
  const CharacterComponent* cc = run.world().Get<CharacterComponent>(entity);
  const std::optional<ReachAnchors> anchors = GetReachAnchors(run.world(), entity);
  const LimbAdapter& limb = cc->character->limb(ArmOf(hand));
  const double angle = query.norm();
  const Eigen::Vector3d dir_bs =
      angle > 1e-12
          ? Eigen::Vector3d(Eigen::AngleAxisd(angle, Eigen::Vector3d(query.x(), query.y(), 0) / angle) *
                            Eigen::Vector3d::UnitZ())
          : Eigen::Vector3d::UnitZ();
  const double reach_length = limb.limb.upper + limb.limb.lower + limb.limb.end_offset.norm();
  HandTarget target;
  target.position_ws = anchors->shoulder_ws[hand] * (fraction * reach_length * dir_bs);
  target.has_orientation = false;
  target.animate = false;
  if (SetReachTarget(run.world(), entity, hand, target) != TargetStatus::kOk) {
    err << "reach swing-plane: the query gives no valid target\n";
    return kExitFailure;
  }
  run.Step(1.0 / 30);
  const BehaviorSample& sample = *GetBehaviorSample(run.world(), entity, hand);
  const ReachOutcome& outcome = *GetOutcome(run.world(), entity);

  // The figure.
  Image figure(width, height, 255, 255, 255);
  SwingPlot plot;
  plot.behavior = &behavior;
  plot.query = sample.swing;  // what the tick evaluated (equals the query up to rounding)
  plot.keys = sample.keys;
  plot.weights = sample.weights;
  std::string behavior_name = sc.behavior_descs[hand]
                                  ? sc.behavior_descs[hand]->name
                                  : std::string("behavior");
  plot.title = "BEHAVIOR " + behavior_name + " (" + ToString(hand) + " ARM): SWING PLANE";
  DrawSwingPlot(plot, 0, 0, height, &figure);

  RendererOptions ro;
  ro.width = width - height;
  ro.height = height;
  ParseRenderDevice(config.device_name, &ro.device);
  Image render;
  try {
    RenderPosture(*scene, run, character, hand, target, ro, &render);
  } catch (const std::exception& e) {
    err << "reach swing-plane: cannot render: " << e.what() << '\n';
    return kExitFailure;
  }
  for (int y = 0; y < height; ++y) {
    std::copy_n(render.pixel(0, y), static_cast<size_t>(ro.width) * 3, figure.pixel(height, y));
  }
  const int ts = std::max(1, static_cast<int>(std::lround(height / 480.0)));
  const LimbOutcome& arm_outcome = outcome.arms[hand];
  char caption[200];
  std::snprintf(caption, sizeof caption, "POSTURE: P_B BLENDED WITH U = %.2f (F_WEIGHT %.2f)", outcome.weight_used,
                outcome.weight);
  DrawText(&figure, height + 6 * ts, 6 * ts, caption, 0xffffff, ts);
  std::snprintf(caption, sizeof caption, "ARM %s, SWIVEL %.1f DEG, TARGET AT %.2f OF THE REACH",
                ToString(arm_outcome.status), ToDeg(arm_outcome.swivel), fraction);
  DrawText(&figure, height + 6 * ts, 16 * ts, caption, 0xffffff, ts);

  std::string out_path = config.out_path;
  if (out_path.empty()) out_path = (fs::path("out") / "swing_plane" / (behavior_name + "_swing_plane.png")).string();
  try {
    const fs::path parent = fs::path(out_path).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    WritePng(figure, out_path);
  } catch (const std::exception& e) {
    err << "reach swing-plane: " << e.what() << '\n';
    return kExitFailure;
  }
  out << "swing plane of " << behavior_name << " (" << ToString(hand) << " arm of " << sc.name
      << "): query (" << Degrees1(plot.query.x()) << ", " << Degrees1(plot.query.y()) << ") deg in the triangle of keys "
      << plot.keys[0] << ", " << plot.keys[1] << ", " << plot.keys[2] << " with weights " << plot.weights[0] << ", "
      << plot.weights[1] << ", " << plot.weights[2] << "; arm " << ToString(outcome.arms[hand].status)
      << ", u = " << outcome.weight_used << "\nwrote " << out_path << '\n';
  return out.flush() ? kExitOk : kExitFailure;
}

}  // namespace reach::cli
