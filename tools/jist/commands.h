// Each subcommand registers itself on the top-level app and runs when selected.
#pragma once

#include <CLI/CLI.hpp>

#include "scene/scene_builder.h"

namespace jist::cli {

void RegisterModels(CLI::App& app);
void RegisterModel(CLI::App& app);
void RegisterRender(CLI::App& app);
void RegisterUrdf2Mjcf(CLI::App& app);
void RegisterScene(CLI::App& app);
void RegisterGrasps(CLI::App& app);
void RegisterDemo(CLI::App& app);

/// The options that choose a scene (--robot --gripper --arm --scene --seed --objects
/// --clearance), shared by scene, grasps, plan and run.
void AddSceneOptions(CLI::App* cmd, SceneRequest& request);

}  // namespace jist::cli
