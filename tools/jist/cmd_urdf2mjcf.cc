// `jist urdf2mjcf`: converts a URDF robot description (e.g. from a ROS description package) into
// an MJCF robot file that `jist model --robot FILE.xml` composes with an end effector.
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "common/files.h"
#include "common/check.h"
#include "model/mujoco_load.h"
#include "model/urdf_import.h"

namespace jist::cli {
namespace {

constexpr const char* kFooter = R"(
What the conversion does (models/README.md lists the conventions of robot files):
  - one body per link at its joint origin: pos = xyz, euler = rpy (compiler eulerseq="XYZ");
    revolute -> hinge, prismatic -> slide, continuous -> hinge with range -pi..pi (planning
    needs bounds), fixed -> a body without a joint; floating and planar joints are refused
  - mimic joints -> <equality><joint polycoef="offset multiplier 0 0 0">, without actuators
  - inertials -> <inertial pos mass fullinertia>, the inertia rotated into the link frame
  - box, cylinder, sphere -> geoms. Collision: group 3, contype=conaffinity=1; visual: group 2,
    contype=conaffinity=0, mass 0
  - meshes -> <mesh> assets with absolute paths (package:// is looked up in the folders above
    the URDF and in ROS_PACKAGE_PATH; a name not found is kept and reported). A visual mesh
    MuJoCo cannot read (COLLADA, PLY, glTF, ...) becomes one OBJ per material in its colour;
    a collision mesh that is not convex becomes its convex parts (CoACD), since MuJoCo
    collides every mesh as its hull. Converted files are kept in the cache folder
    ($JIST_CACHE_DIR/meshes, else ~/.cache/jist/meshes) and referred to there
  - joint user data "vmax amax": vmax = <limit velocity>. URDF has no acceleration limits, so
    amax = --max-acceleration-scale x vmax, an estimate (reported)
  - per actuated joint a <position> servo (kp = --kp-per-effort x effort) and a <velocity>
    servo (kv = --kv-per-effort x effort), forcerange = +-effort (estimates)
  - joint armature --armature (default 0.1), so the composed model is stable at the
    composer's timestep of 0.002 s
  - a site <arm>_flange on each flange link (its z axis = the tool axis) and a keyframe "home":
    --home, else zeros clamped into the limits, else (when zeros self-collide) the nearest
    collision-free pose of a seeded search
A joint whose velocity or effort limit is 0 or missing is an error unless --default-velocity
or --default-effort is given. The written file is loaded with MuJoCo as a check (exit status 2
when it does not load, e.g. mesh files not found); notes on everything estimated or left out
are printed and kept in the file's header comment.

Example:
  jist urdf2mjcf ur5.urdf --flange tool0 --out ur5.xml
  jist model --robot ur5.xml --gripper vacuum --out ur5_vacuum.xml)";

struct Urdf2MjcfArgs {
  std::string urdf, out, prefix, home;
  UrdfImportOptions options;
};

// "v1 v2 ..." (or comma-separated) into numbers.
std::vector<double> ParseHome(const std::string& text) {
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(spaced);
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  if (!in.eof() || values.empty()) {
    throw InputError(StrCat("--home '", text, "': expected numbers separated by spaces"));
  }
  return values;
}

}  // namespace

void RegisterUrdf2Mjcf(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "urdf2mjcf", "Convert a URDF robot description into an MJCF robot file for `jist model`");
  cmd->footer(kFooter);
  auto args = std::make_shared<Urdf2MjcfArgs>();
  UrdfImportOptions& o = args->options;
  cmd->add_option("urdf", args->urdf, "URDF file (e.g. from a ROS description package)")
      ->required();
  cmd->add_option("--out", args->out, "Output MJCF file")->required();
  cmd->add_option("--flange", o.flanges,
                  "Tool link of each arm, comma-separated: LINK[,LINK2] (default: the only leaf "
                  "link of the kinematic tree)")
      ->delimiter(',');
  cmd->add_option("--arms", o.arms,
                  "Arm name of each flange, comma-separated: the site is <arm>_flange (default "
                  "\"arm\" for one flange; two flanges need names, e.g. left,right)")
      ->delimiter(',');
  CLI::Option* prefix = cmd->add_option(
      "--prefix", args->prefix,
      "Prefix for body, joint, actuator and mesh names, so they stay unique next to the end "
      "effector and the scene (default \"<robot name>_\"; \"\" keeps the URDF names)");
  cmd->add_option("--max-acceleration-scale", o.max_acceleration_scale,
                  "Max acceleration = S x max velocity for every joint (URDF has none)")
      ->capture_default_str();
  cmd->add_option("--default-velocity", o.default_velocity,
                  "Velocity limit (rad/s or m/s) for joints whose <limit velocity> is 0 or "
                  "missing (default: such joints are an error)");
  cmd->add_option("--default-effort", o.default_effort,
                  "Effort limit (N m or N) for joints whose <limit effort> is 0 or missing "
                  "(default: such joints are an error)");
  cmd->add_option("--armature", o.armature,
                  "Joint armature (kg m^2 or kg); keeps the composed model stable at 0.002 s")
      ->capture_default_str();
  cmd->add_option("--kp-per-effort", o.kp_per_effort, "Position servo kp = K x effort")
      ->capture_default_str();
  cmd->add_option("--kv-per-effort", o.kv_per_effort, "Velocity servo kv = K x effort")
      ->capture_default_str();
  cmd->add_option("--home", args->home,
                  "Keyframe \"home\": \"v1 v2 ...\", one value per actuated joint in the order "
                  "the notes list (default: zeros clamped into the joint limits)");
  cmd->callback([args, prefix] {
    if (prefix->count() > 0) args->options.prefix = args->prefix;
    if (!args->home.empty()) args->options.home = ParseHome(args->home);
    std::vector<std::string> notes;
    CheckOutputPath(args->out, "--out");
    const std::string xml = UrdfFileToMjcf(args->urdf, args->options, &notes);
    WriteFileReplacing(args->out, xml, "--out");
    std::printf("wrote %s (converted from %s)\nnotes:\n", args->out.c_str(), args->urdf.c_str());
    for (const std::string& note : notes) std::printf("  - %s\n", note.c_str());
    std::fflush(stdout);
    // The library compiles the result whenever every mesh was found; this also covers the case
    // where some were not, from the file's own location.
    try {
      LoadModelFromFile(args->out);
    } catch (const InputError& e) {
      throw InputError(StrCat("wrote ", args->out, ", but it does not load yet (see the notes "
                              "above): ", e.what()));
    }
    std::printf("compose it with: jist model --robot %s --gripper vacuum --out composed.xml\n",
                args->out.c_str());
  });
}

}  // namespace jist::cli
