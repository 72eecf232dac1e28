// Import of a URDF robot description (e.g. from a ROS description package) into an MJCF robot
// file that follows this project's conventions (models/README.md), so that
// `jist model --robot converted.xml` composes it with an end effector.
//
// What the conversion does, and why:
//  - one body per link, at its joint's origin: pos = xyz, euler = rpy exactly as written (the
//    output uses <compiler eulerseq="XYZ">, the same fixed-axis convention as URDF);
//  - revolute -> hinge, prismatic -> slide, continuous -> hinge with range -pi..pi (the planner
//    needs bounds), fixed -> no joint (the child stays a body of its own, so tool frames keep
//    their names); floating and planar joints are refused;
//  - mimic joints -> <equality><joint polycoef="offset multiplier 0 0 0">, no actuators;
//  - inertials -> <inertial pos fullinertia> with the URDF inertia rotated into the link frame;
//  - box, cylinder, sphere, mesh geometry -> geoms (collision: group 3, contype=conaffinity=1;
//    visual: group 2, contype=conaffinity=0, mass 0). Meshes become <mesh> assets with absolute
//    file paths, because composition copies the asset into a file written elsewhere. A visual
//    mesh MuJoCo cannot read (COLLADA, ...) becomes one OBJ per material with its colour; a
//    collision mesh that is not convex becomes its convex parts (CoACD), because MuJoCo
//    collides every mesh as its hull (mesh_assets.h);
//  - joint user data "vmax amax": vmax from <limit velocity>, amax = max_acceleration_scale *
//    vmax, an estimate (URDF has no acceleration limits);
//  - a position servo (kp = kp_per_effort * effort) and a velocity servo (kv = kv_per_effort *
//    effort) per actuated joint, forcerange = +-effort; joint armature (default 0.1) keeps the
//    composed model stable at the composer's timestep of 0.002 s;
//  - a site "<arm>_flange" on each flange link and a keyframe "home".
// Everything estimated or changed is reported in `notes` (and in the file's header comment).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/mesh_assets.h"

namespace jist {

struct UrdfImportOptions {
  std::string origin;  ///< names the input in messages (e.g. the file path); empty: "(text)"
  /// Directory of the URDF: relative and package:// mesh paths resolve against it (and its
  /// ancestors). Empty: the current directory.
  std::string base_dir;
  /// Tool links, one per arm. Empty: the single leaf link of the kinematic tree.
  std::vector<std::string> flanges;
  /// Arm names, one per flange: site "<arm>_flange". Empty: "arm" (only for one flange).
  std::vector<std::string> arms;
  /// Prefix for body, joint, actuator and asset names (names already starting with it are kept).
  /// Unset: "<robot name>_".
  std::optional<std::string> prefix;
  double max_acceleration_scale = 2.0;  ///< amax = scale * vmax (URDF has no acceleration limit)
  double default_velocity = 0;  ///< for joints with <limit velocity> 0 or missing; 0: an error
  double default_effort = 0;    ///< for joints with <limit effort> 0 or missing; 0: an error
  double armature = 0.1;        ///< joint armature (kg m^2 or kg), for a stable simulation
  double kp_per_effort = 20;    ///< position servo kp = this * effort (per rad or m)
  double kv_per_effort = 1;     ///< velocity servo kv = this * effort (per rad/s or m/s)
  /// Keyframe "home": one value per actuated joint (non-fixed, non-mimic) in tree order, as
  /// listed in the notes. Empty: zeros clamped into the joint limits.
  std::vector<double> home;
  /// Where converted meshes and convex decompositions are kept, and how meshes are decomposed.
  MeshAssetOptions meshes;
};

/// Converts URDF text into MJCF text. Appends what was estimated, changed or left out to `notes`
/// (may be null). Throws InputError naming the element for malformed or unsupported input, and
/// when MuJoCo rejects the result (checked whenever every mesh file was found).
std::string UrdfToMjcf(const std::string& urdf_text, const UrdfImportOptions& options,
                       std::vector<std::string>* notes);

/// Reads the URDF file at `path`, then UrdfToMjcf. `origin` and `base_dir` default to the path
/// and its directory. Throws InputError when the file cannot be read.
std::string UrdfFileToMjcf(const std::string& path, UrdfImportOptions options,
                           std::vector<std::string>* notes);

}  // namespace jist
