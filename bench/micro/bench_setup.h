// What the micro-benchmarks share: every figure is taken on the shelf scene (seed 1) with the
// ReFlex hand, and each robot's set-up is built once per program.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "scene/scene_builder.h"

namespace jist::bench {

inline SceneRequest ShelfWithReflex(const std::string& robot) {
  SceneRequest request;
  request.robot = robot;
  request.gripper = "reflex";
  request.scene = "shelf";
  request.seed = 1;
  return request;
}

/// The set-up of `robot`, made by make(robot, T&) on first use.
template <class T, class Make>
const T& OncePerRobot(const std::string& robot, Make&& make) {
  static std::map<std::string, std::unique_ptr<T>> cache;
  auto& slot = cache[robot];
  if (!slot) {
    slot = std::make_unique<T>();
    make(robot, *slot);
  }
  return *slot;
}

}  // namespace jist::bench
