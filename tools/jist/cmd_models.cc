#include <cstdio>

#include "commands.h"
#include "common/check.h"
#include "model/catalog.h"
#include "model/compose.h"
#include "model/menagerie.h"

namespace jist::cli {

void RegisterModels(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("models", "List the robots and end effectors by id, and the MuJoCo Menagerie folders found");
  cmd->callback([] {
    std::printf("robots:\n");
    for (const CatalogEntry& e : RobotCatalog()) {
      std::printf("  %-10s arms: %-12s %s\n", e.id.c_str(),
                  JoinNames(RobotArms(e.mjcf.string()), ",").c_str(), e.description.c_str());
    }
    std::printf("end effectors (grippers):\n");
    for (const CatalogEntry& e : GripperCatalog()) {
      std::printf("  %-10s %s\n", e.id.c_str(), e.description.c_str());
    }
    // Menagerie folders name robots and end effectors alike (models/README.md says which
    // kinds import).
    std::vector<std::string> searched;
    for (const auto& dir : MenagerieSearchPath()) searched.push_back(dir.string());
    const std::vector<std::string> folders = MenagerieFolders();
    std::printf("MuJoCo Menagerie (menagerie:FOLDER; searched %s):\n",
                searched.empty() ? "nothing" : JoinNames(searched).c_str());
    if (folders.empty()) {
      std::printf("  none on this machine: set MENAGERIE_ROOT to a Menagerie checkout, or run "
                  "`python -m mujoco_menagerie prefetch FOLDER` where the network allows\n");
    }
    for (const std::string& f : folders) std::printf("  menagerie:%s\n", f.c_str());
  });
}

}  // namespace jist::cli
