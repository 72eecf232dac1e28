#include <cstdio>
#include <fstream>

#include "common/check.h"
#include "commands.h"
#include "model/compose.h"

namespace jist::cli {

void RegisterModel(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "model", "Compose a robot and an end effector into one standalone MJCF file");
  auto request = std::make_shared<CompositionRequest>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--robot", request->robot, "Robot id (see `jist models`) or MJCF path")
      ->capture_default_str();
  cmd->add_option("--gripper", request->gripper, "End-effector id or MJCF path")
      ->capture_default_str();
  cmd->add_option("--arm", request->arm, "Planning arm of a dual-arm robot: left|right (default "
                                         "right; single-arm robots have one)");
  cmd->add_option("--out", *out, "Output MJCF file")->required();
  cmd->callback([request, out] {
    const ComposedModel composed = Compose(*request);
    std::ofstream file(*out);
    if (!file) throw InputError(StrCat("--out: cannot write '", *out, "'"));
    file << composed.xml;
    std::printf("wrote %s: %s + %s on arm '%s' (%zu always-touching body pairs excluded)\n",
                out->c_str(), composed.robot_id.c_str(), composed.gripper_id.c_str(),
                composed.arm.c_str(), composed.always_touching.size());
  });
}

}  // namespace jist::cli
