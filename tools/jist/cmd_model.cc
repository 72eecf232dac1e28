#include <cstdio>
#include <fstream>

#include "common/check.h"
#include "commands.h"
#include "common/files.h"
#include "model/compose.h"

namespace jist::cli {

void RegisterModel(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "model", "Compose a robot and an end effector into one standalone MJCF file");
  auto request = std::make_shared<CompositionRequest>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--robot", request->robot, "Robot: an id of `jist models`, an MJCF or URDF path, or menagerie:FOLDER[/FILE.xml] (MuJoCo Menagerie, from $MENAGERIE_ROOT or the mujoco-menagerie cache)")
      ->capture_default_str();
  cmd->add_option("--gripper", request->gripper, "End effector: an id of `jist models`, an MJCF path, or menagerie:FOLDER[/FILE.xml]")
      ->capture_default_str();
  cmd->add_option("--arm", request->arm, "Planning arm of a dual-arm robot: left|right (default "
                                         "right; single-arm robots have one)");
  cmd->add_option("--flange", request->flange,
                  "Flange site or body of a robot file written for plain MuJoCo (default: its "
                  "attachment_site, else the chain's last link)");
  cmd->add_option("--out", *out, "Output MJCF file")->required();
  cmd->callback([request, out] {
    CheckOutputPath(*out, "--out");
    const ComposedModel composed = Compose(*request);
    WriteFileReplacing(*out, composed.xml, "--out");
    std::printf("wrote %s: %s + %s on arm '%s' (%zu always-touching body pairs excluded)\n",
                out->c_str(), composed.robot_id.c_str(), composed.gripper_id.c_str(),
                composed.arm.c_str(), composed.always_touching.size());
    for (const std::string& note : composed.notes) std::printf("  note: %s\n", note.c_str());
  });
}

}  // namespace jist::cli
