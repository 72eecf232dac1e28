#include <cstdio>

#include "commands.h"
#include "common/check.h"
#include "model/catalog.h"
#include "model/compose.h"

namespace jist::cli {

void RegisterModels(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("models", "List the robots and end effectors by id");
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
  });
}

}  // namespace jist::cli
