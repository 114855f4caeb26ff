// reach_scene_limits: scene files of at most 1 MiB built to cost the most
// (the most obstacles, meshes, characters, keys, tasks, variables, hull
// points, nesting, attributes, pixels and frames a megabyte can ask for,
// within the limits and past them) are each given to `reach run`, which is
// timed and measured until its first frame is written (or until it exits,
// when the scene is refused). A case passes when that takes at most
// --seconds (60) and --memory-mib (2048) of peak resident memory, and the
// scene is played or refused as the case expects (a refusal with its
// message). A tool, not a unit test; ctest runs every case with no other
// test beside it (RUN_SERIAL), since it measures time and memory.
//
//   reach_scene_limits --reach PATH [--dir DIR] [--only NAME[,NAME...]]
//                      [--seconds S] [--memory-mib M] [--list]
//
// Prints one row per case: bytes, outcome, seconds, peak MiB, the first
// line reach wrote to stderr. Exit status 1 when a case failed, 2 for bad
// options.
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#ifndef REACH_RESOURCES_DIR
#define REACH_RESOURCES_DIR "resources"
#endif

namespace {

namespace fs = std::filesystem;
constexpr size_t kMaxBytes = 1 << 20;

struct Case {
  std::string name;
  std::string what;
  // Empty: the scene must play (its first frame written); else reach must
  // refuse it with this in its message.
  std::string refusal;
  std::function<std::string()> scene;
  bool either = false;  // played, or refused with `refusal`: both are right
};

// Lines `make(i)` for i = 0, 1, ... while head + lines + tail stay within
// the budget, or `count` lines if given.
std::string Fill(const std::string& head, const std::string& tail, const std::function<std::string(int)>& make,
                 int count = -1, size_t budget = kMaxBytes) {
  std::string out = head;
  for (int i = 0; count < 0 || i < count; ++i) {
    const std::string line = make(i);
    if (out.size() + line.size() + tail.size() > budget) break;
    out += line;
  }
  return out + tail;
}

const std::string kHead = "<scene version=\"1\" name=\"case\">\n";
const std::string kHero = "  <character name=\"hero\" asset=\"builtin:default\"/>\n";
const std::string kReach = "  <tasks><reach hand=\"right\" position=\"0.3 1.2 0.4\" duration=\"0.5\"/></tasks>\n";
const std::string kRoom = std::string(REACH_RESOURCES_DIR) + "/meshes/environment.obj";
const std::string kBcn = "${assimp_models}/X/BCN_Epileptic.X";

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The assimp-testmodels files that load as meshes, slowest to read first
// (each read alone through `reach run` on the CI machine kind).
const char* const kSlowModels[] = {
    "BLEND/SuzanneSubdiv_252.blend", "BLEND/yxa_1.blend", "AC/sample_subdiv.ac", "IFC/AC14-FZK-Haus.ifc",
    "BLEND/plane_2_textures_2_texcoords_279.blend", "FBX/phong_cube.fbx", "AC/SphereWithLightUvScaling4X.ac",
    "Collada/sphere.dae", "Collada/human.zae", "ASE/CameraRollAnim.ase", "Collada/cube_UTF8BOM.dae",
    "FBX/embedded_ascii/box_embedded_texture_fragmented.fbx", "Collada/teapot_instancenodes.DAE",
    "Collada/regr01.dae", "BLEND/box.blend", "NFF/NFF/positionTest.nff", "AMF/test_with_mat.amf",
    "glTF2/draco/2CylinderEngine.gltf", "FBX/global_settings.fbx", "BLEND/test_279.blend",
    "ASE/TestUVTransform/UVTransform_ScaleUV2x_Rotate45.ASE", "COB/spider_6_6_ascii.cob", "COB/spider_4_3_ascii.cob",
    "Collada/duck.dae", "FBX/maxPbrMaterial_metalRough.fbx", "Collada/cube_triangulate.dae",
    "Collada/box_nested_animation.dae", "Collada/duck.zae", "COB/dwarf.cob", "ASE/TestUVTransform/UVTransform_ScaleUV2x.ASE",
    "glTF2/ClearCoat-glTF/ClearCoatTest.gltf", "Collada/sphere_triangulate.dae", "Collada/duck_nomanifest.zae",
    "FBX/huesitos.fbx", "Collada/COLLADA_triangulate.dae", "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
    "Collada/teapots.DAE", "COB/spider_6_6.cob", "FBX/maxPbrMaterial_specGloss.fbx", "Collada/cube_emptyTags.dae",
    "Collada/COLLADA.dae", "COB/molecule.cob", "AMF/test8.amf", "FBX/embedded_ascii/box.FBX", "ASE/TestFormatDetection",
    "ASE/MotionCaptureROM.ase", "B3D/WusonBlitz.b3d", "COB/spider_4_3.cob", "DXF/lineTest", "DXF/issue_2229.dxf",
    "ASE/TestUVTransform/UVTransform_ScaleUV1-2_OffsetUV0-0.9_Rotate-72_mirrorU.ase",
    "FBX/close_to_identity_transforms.fbx", "ASE/CameraRollAnimWithChildObject.ase", "Collada/AsXML.xml",
    "ASE/anim2.ASE", "Collada/Cinema4D.dae", "BLEND/HUMAN.blend", "BLEND/blender_269_regress1.blend",
    "ASE/ThreeCubesGreen.ASE", "FBX/animation_with_skeleton.fbx"};

// Obstacles: boxes, and the room mesh up to the triangle limit and one past it.
void ObstacleCases(std::vector<Case>* cases) {
  cases->push_back({"boxes", "as many box obstacles as 1 MiB holds", "", [] {
    return Fill(kHead + kHero + "  <obstacles>\n", "  </obstacles>\n" + kReach + "</scene>\n", [](int i) {
      return "    <box name=\"b" + std::to_string(i) + "\" position=\"" + Num(2 + i % 100 * 0.3) + " " +
             Num(i / 100 % 100 * 0.1) + " 4\" half-extents=\"0.1 0.05 0.1\"/>\n";
    });
  }});
  cases->push_back({"room-meshes", "the 13,584-triangle room as often as the triangle limit allows (294)", "", [] {
    return Fill(kHead + kHero + "  <obstacles>\n", "  </obstacles>\n" + kReach + "</scene>\n", [](int i) {
      return "    <mesh name=\"m" + std::to_string(i) + "\" file=\"" + kRoom + "\" position=\"" + Num(10.0 * (i % 20)) +
             " 0 " + Num(10.0 * (i / 20)) + "\"/>\n";
    }, 294);
  }});
  cases->push_back({"room-meshes-distinct", "294 rooms, each with its own scale (no import is shared)", "", [] {
    return Fill(kHead + kHero + "  <obstacles>\n", "  </obstacles>\n" + kReach + "</scene>\n", [](int i) {
      return "    <mesh name=\"m" + std::to_string(i) + "\" file=\"" + kRoom + "\" scale=\"" + Num(1 + 1e-5 * i) +
             "\" position=\"" + Num(10.0 * (i % 20)) + " 0 " + Num(10.0 * (i / 20)) + "\"/>\n";
    }, 294);
  }});
  cases->push_back({"room-meshes-past-the-limit", "one room more than the triangle limit", "triangles with this one", [] {
    return Fill(kHead + kHero + "  <obstacles>\n", "  </obstacles>\n</scene>\n", [](int i) {
      return "    <mesh name=\"m" + std::to_string(i) + "\" file=\"" + kRoom + "\"/>\n";
    }, 295);
  }});
}

// Characters: up to the limit of 256, built in and imported, and past it.
void CharacterCases(std::vector<Case>* cases) {
  cases->push_back({"characters", "256 built-in characters, each reaching", "", [] {
    std::string tasks = "  <tasks>\n";
    for (int i = 0; i < 256; ++i)
      tasks += "    <reach character=\"c" + std::to_string(i) + "\" hand=\"right\" position=\"" + Num(i % 16 + 0.3) +
               " 1.2 " + Num(i / 16 + 0.4) + "\"/>\n";
    return Fill(kHead, tasks + "  </tasks>\n</scene>\n", [](int i) {
      return "  <character name=\"c" + std::to_string(i) + "\" asset=\"builtin:default\"><placement position=\"" +
             Num(i % 16) + " 0 " + Num(i / 16) + "\"/></character>\n";
    }, 256);
  }});
  cases->push_back({"characters-bcn-mesh-fit", "256 BCN_Epileptic characters with parts fitted to their skin", "", [] {
    return Fill(kHead, "</scene>\n", [](int i) {
      return "  <character name=\"c" + std::to_string(i) + "\" asset=\"" + kBcn + "\" ground=\"true\">" +
             "<placement position=\"" + Num(i % 16) + " 0 " + Num(i / 16) + "\"/><body-parts fit=\"mesh\"/></character>\n";
    }, 256);
  }});
  cases->push_back({"characters-bcn-distinct", "256 BCN_Epileptic characters, each with its own scale", "", [] {
    return Fill(kHead, "</scene>\n", [](int i) {
      return "  <character name=\"c" + std::to_string(i) + "\" asset=\"" + kBcn + "\" scale=\"" + Num(1 + 1e-5 * i) +
             "\"><placement position=\"" + Num(i % 16) + " 0 " + Num(i / 16) + "\"/></character>\n";
    }, 256);
  }});
  cases->push_back({"characters-past-the-limit", "as many characters as 1 MiB holds", "at most 256 characters", [] {
    return Fill(kHead, "</scene>\n", [](int i) {
      return "  <character name=\"c" + std::to_string(i) + "\" asset=\"builtin:default\"/>\n";
    });
  }});
}

// What the characters do: behavior keys, tasks, and a recording past its limit.
void MotionCases(std::vector<Case>* cases) {
  cases->push_back({"behavior-keys", "one behavior with as many keys as 1 MiB holds", "", [] {
    const std::string head = kHead + "  <character name=\"hero\" asset=\"builtin:default\">\n    <behavior arm=\"right\">\n"
                             "      <layout><joint name=\"spine_01\" type=\"ball\"/></layout>\n";
    return Fill(head, "    </behavior>\n  </character>\n" + kReach + "</scene>\n", [](int i) {
      // A spiral of distinct swings inside the default frame.
      const double r = 100.0 * std::sqrt((i + 0.5) / 20000.0), a = 2.399963 * i;
      return "      <key swing=\"" + Num(r * std::cos(a)) + " " + Num(r * std::sin(a)) +
             "\"><joint name=\"spine_01\" values=\"0 " + Num(i % 10) + " 0\"/></key>\n";
    });
  }});
  cases->push_back({"tasks", "one character, as many reaches as 1 MiB holds, over 600 s", "", [] {
    return Fill(kHead + kHero + "  <tasks>\n", "  </tasks>\n</scene>\n", [](int i) {
      return "    <reach hand=\"" + std::string(i % 2 ? "left" : "right") + "\" position=\"" + Num(0.3 - 0.6 * (i % 2)) +
             " " + Num(1 + 0.01 * (i % 30)) + " 0.4\" start=\"" + Num(0.03 * i) + "\"/>\n";
    });
  }});
  cases->push_back({"run-past-the-recording-limit", "a run whose recording passes 2^24 joint transforms",
                   "would record", [] {
    return kHead + kHero + "  <output fps=\"30\" duration=\"30000\"/>\n</scene>\n";
  }});
}

// The document itself: variables, hull points, nesting, attributes, long values, ignored pairs.
void DocumentCases(std::vector<Case>* cases) {
  cases->push_back({"variable-bomb", "variables each twice the one before", "expands to more than 4096", [] {
    return Fill(kHead + "  <variable name=\"v0\" value=\"xy\"/>\n", kHero + "</scene>\n", [](int i) {
      return "  <variable name=\"v" + std::to_string(i + 1) + "\" value=\"${v" + std::to_string(i) + "}${v" +
             std::to_string(i) + "}\"/>\n";
    }, 40);
  }});
  cases->push_back({"variables-wide", "as many 4000-character variables as 1 MiB holds", "", [] {
    return Fill(kHead + "  <variable name=\"big\" value=\"" + std::string(4000, 'x') + "\"/>\n", kHero + kReach + "</scene>\n",
                [](int i) { return "  <variable name=\"v" + std::to_string(i) + "\" value=\"${big}\"/>\n"; });
  }});
  cases->push_back({"hull-points", "a body part hull of as many points as 1 MiB holds", "", [] {
    std::string points;
    for (int i = 0; points.size() < kMaxBytes - 1000; ++i)
      points += Num(0.05 * std::cos(i * 0.37) * std::sin(i * 0.11)) + " " + Num(0.05 * std::sin(i * 0.37)) + " " +
                Num(0.05 * std::cos(i * 0.11)) + " ";
    return kHead + "  <character name=\"hero\" asset=\"builtin:default\"><body-parts><hull name=\"h\" bone=\"head\" points=\"" +
           points + "\"/></body-parts></character>\n" + kReach + "</scene>\n";
  }});
  cases->push_back({"nesting", "elements nested as deep as 1 MiB holds", "malformed XML", [] {
    std::string s = kHead + kHero;
    while (s.size() < kMaxBytes / 2 - 10) s += "<a>";
    while (s.size() < kMaxBytes - 20) s += "</a>";
    return s + "</scene>\n";
  }});
  cases->push_back({"attributes", "one element with as many attributes as 1 MiB holds", "an element takes at most 256", [] {
    return Fill("<scene version=\"1\" name=\"case\">\n  <character name=\"hero\" asset=\"builtin:default\"", "/>\n</scene>\n",
                [](int i) { return " a" + std::to_string(i) + "=\"1\""; });
  }});
  cases->push_back({"long-value", "a 1 MiB vector", "expected 3 numbers", [] {
    std::string v;
    while (v.size() < kMaxBytes - 200) v += "1 ";
    return kHead + kHero + "  <obstacles><sphere name=\"s\" radius=\"1\" position=\"" + v + "\"/></obstacles>\n</scene>\n";
  }});
  cases->push_back({"ignored-pairs", "64 listed parts and every pair of them ignored", "", [] {
    std::string parts = "    <body-parts fit=\"none\">\n";
    for (int i = 0; i < 64; ++i)
      parts += "      <capsule name=\"p" + std::to_string(i) + "\" bone=\"spine_01\" a=\"0 " + Num(0.01 * i) +
               " 0\" radius=\"0.01\"/>\n";
    for (int i = 0; i < 64; ++i)
      for (int j = i + 1; j < 64; ++j)
        parts += "      <ignore a=\"p" + std::to_string(i) + "\" b=\"p" + std::to_string(j) + "\"/>\n";
    return kHead + "  <character name=\"hero\" asset=\"builtin:default\">\n" + parts + "    </body-parts>\n  </character>\n" +
           kReach + "</scene>\n";
  }});
}

// Assets that cost the most to read, and the largest image.
void AssetAndOutputCases(std::vector<Case>* cases) {
  cases->push_back({"asset-asking-for-terabytes", "a mesh whose header claims 353,535,235,358 vertices",
                   "std::bad_alloc", [] {
    return kHead + kHero + "  <obstacles><mesh name=\"m\" file=\"${assimp_models}/invalid/OutOfMemory.off\"/></obstacles>\n" +
           "</scene>\n";
  }});
  cases->push_back({"slowest-assets", "the 60 assimp test models slowest to read, as meshes",
                   "the load stops at 40 s", [] {
    std::string meshes;
    int i = 0;
    for (const char* file : kSlowModels)
      meshes += "    <mesh name=\"m" + std::to_string(i++) + "\" file=\"${assimp_models}/" + file + "\"/>\n";
    return kHead + kHero + "  <obstacles>\n" + meshes + "  </obstacles>\n</scene>\n";
  }, true});
  cases->push_back({"largest-image", "the largest image the format allows (8192 x 4050)", "", [] {
    return kHead + kHero + "  <output width=\"8192\" height=\"4050\" duration=\"0.1\"/>\n</scene>\n";
  }});
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  ObstacleCases(&cases);
  CharacterCases(&cases);
  MotionCases(&cases);
  DocumentCases(&cases);
  AssetAndOutputCases(&cases);
  return cases;
}

struct Result {
  std::string outcome;  // "played", "refused", "timeout", "signal N", "exit N"
  double seconds = 0;
  double peak_mib = 0;
  std::string message;
};

double PeakMib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0;
}

// Runs reach on the scene until its first frame's PNG exists (then stops
// it) or it exits.
Result Measure(const std::string& reach, const std::string& scene, const std::string& out, double seconds) {
  fs::remove_all(out);
  const std::string err_file = out + ".stderr";
  const std::string frame = out + "/frames/case_0000.png";
  const auto t0 = std::chrono::steady_clock::now();
  std::fflush(stdout);  // else the child inherits what is buffered and prints it again
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(err_file.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    execl(reach.c_str(), reach.c_str(), "run", scene.c_str(), "--out", out.c_str(), "--frames", "all", "--sheet", "0",
          "--no-video", "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  Result r;
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (done == pid) {
      r.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
      if (WIFSIGNALED(status)) r.outcome = "signal " + std::to_string(WTERMSIG(status));
      else if (WEXITSTATUS(status) == 1) r.outcome = "refused";
      else r.outcome = "exit " + std::to_string(WEXITSTATUS(status));
      break;
    }
    struct stat st{};
    if (::stat(frame.c_str(), &st) == 0 && st.st_size > 0) {
      r.peak_mib = PeakMib(pid);
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      r.outcome = "played";
      break;
    }
    if (r.seconds > seconds) {
      r.peak_mib = PeakMib(pid);
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      r.outcome = "timeout";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::ifstream err(err_file);
  std::string line;
  while (std::getline(err, line))
    if (line.find("warning") == std::string::npos) {
      r.message = line;
      break;
    }
  return r;
}

int Usage(const char* why) {
  std::fprintf(stderr, "reach_scene_limits: %s\nusage: reach_scene_limits --reach PATH [--dir DIR] [--only NAMES] "
                       "[--seconds S] [--memory-mib M] [--list]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string reach, dir = (fs::temp_directory_path() / "reach_scene_limits").string();
  std::set<std::string> only;
  double seconds = 60, memory = 2048;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--reach") reach = value();
    else if (a == "--dir") dir = value();
    else if (a == "--seconds") seconds = std::atof(value().c_str());
    else if (a == "--memory-mib") memory = std::atof(value().c_str());
    else if (a == "--list") list = true;
    else if (a == "--only") {
      std::stringstream names(value());
      for (std::string n; std::getline(names, n, ',');) only.insert(n);
    } else return Usage(("unknown option " + std::string(a)).c_str());
  }
  const std::vector<Case> cases = Cases();
  if (list) {
    for (const Case& c : cases) std::printf("%-28s %s\n", c.name.c_str(), c.what.c_str());
    return 0;
  }
  if (reach.empty()) return Usage("--reach is required");
  if (!(seconds > 0) || !(memory > 0)) return Usage("--seconds and --memory-mib must be > 0");
  fs::create_directories(dir);
  std::printf("%-28s %8s %-8s %8s %9s  %s\n", "case", "bytes", "outcome", "seconds", "peak MiB", "message");
  int failed = 0, ran = 0;
  for (const Case& c : cases) {
    if (!only.empty() && only.count(c.name) == 0) continue;
    ++ran;
    const std::string text = c.scene();
    const std::string scene = dir + "/" + c.name + ".xml";
    std::ofstream(scene, std::ios::binary) << text;
    const Result r = Measure(reach, scene, dir + "/" + c.name, seconds);
    std::string why;
    if (text.size() > kMaxBytes) why = "the scene is over 1 MiB";
    else if (c.either && r.outcome == "played") why = "";
    else if (r.outcome != (c.refusal.empty() ? "played" : "refused")) why = "expected it " + std::string(c.refusal.empty() ? "played" : "refused");
    else if (!c.refusal.empty() && r.message.find(c.refusal) == std::string::npos) why = "expected '" + c.refusal + "'";
    else if (r.seconds > seconds) why = "over the time";
    else if (r.peak_mib > memory) why = "over the memory";
    std::printf("%-28s %8zu %-8s %8.2f %9.0f  %s%s\n", c.name.c_str(), text.size(), r.outcome.c_str(), r.seconds,
                r.peak_mib, r.message.substr(0, 100).c_str(), why.empty() ? "" : ("  FAIL: " + why).c_str());
    std::fflush(stdout);
    if (!why.empty()) ++failed;
  }
  if (ran == 0) return Usage("no case of that name (see --list)");
  std::printf("%d of %d cases within %.0f s and %.0f MiB before the first frame\n", ran - failed, ran, seconds, memory);
  return failed == 0 ? 0 : 1;
}
