#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "common/check.h"
#include "model/catalog.h"
#include "model/compose.h"
#include "model/robot_model.h"
#include "render/image.h"
#include "render/renderer.h"

namespace jist::cli {

void RegisterDemo(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "demo", "The main job: render every robot + end effector model to renders/");
  auto out_dir = std::make_shared<std::string>("renders");
  cmd->add_option("--out-dir", *out_dir, "Where the PNGs go")->capture_default_str();
  cmd->callback([out_dir] {
    std::filesystem::create_directories(*out_dir);
    const auto robots = RobotCatalog();
    const auto grippers = GripperCatalog();
    int done = 0;
    const int total = static_cast<int>(robots.size() * grippers.size());
    for (const CatalogEntry& r : robots) {
      for (const CatalogEntry& g : grippers) {
        CompositionRequest request;
        request.robot = r.id;
        request.gripper = g.id;
        const RobotModelPtr model = RobotModel::FromComposition(Compose(request));
        MjDataPtr d(mj_makeData(model->mj()));
        mj_resetDataKeyframe(model->mj(), d.get(), mj_name2id(model->mj(), mjOBJ_KEY, "home"));
        mj_forward(model->mj(), d.get());
        Renderer renderer(model->mj(), 480, 360);
        renderer.FrameModel(d.get());
        const std::string path = StrCat(*out_dir, "/", r.id, "_", g.id, ".png");
        WritePng(renderer.Render(d.get()), path);
        std::printf("[%d/%d] %s\n", ++done, total, path.c_str());
      }
    }
  });
}

}  // namespace jist::cli
