// The seeded clutter generator: a target object and clutter around and in front of it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/rng.h"
#include "scene/scene_spec.h"

namespace jist {

struct ClutterSettings {
  int count = 10;            ///< clutter objects to place
  double clearance = 0.05;   ///< smallest gap between the target and any clutter object (m)
  double gap = 0.005;        ///< smallest gap between two clutter objects (m)
  /// Fraction of the clutter drawn in the band between the target and the robot.
  double front_fraction = 0.6;
  int attempts_per_object = 400;
  /// Rejects objects that would touch something the generator does not know about (the
  /// robot at its start); empty: accept all.
  std::function<bool(const SceneObject&)> accept;
};

struct ClutterResult {
  std::vector<SceneObject> objects;  ///< the target first, then fixed objects, then clutter
  int requested = 0;
  int placed = 0;
};

/// Draws the target in spec.target and `settings.count` clutter objects in spec.clutter, all
/// upright on their surface, not overlapping, within the surface and below its max height,
/// at least the clearance away from the target and from the approach corridor toward the
/// robot (spec.front, spec.corridor_half_width).
/// Objects the region cannot hold are reported (placed < requested), never dropped silently.
ClutterResult GenerateClutter(const SceneSpec& spec, const ClutterSettings& settings, Rng& rng);

/// Distance from an object's footprint to the corridor: the half-strip of the given
/// half-width that starts at `origin` and runs along `direction` (0 when they overlap).
double CorridorGap(const SceneObject& o, const Eigen::Vector2d& origin,
                   const Eigen::Vector2d& direction, double half_width);

}  // namespace jist
