// jist: pick-and-place motion planning in clutter (the JIST planner) on a MuJoCo testbed.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "common/check.h"
#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "jist: fast, anytime motion planning for pick-and-place in clutter (the JIST planner of\n"
      "Kimmel et al. 2018) on a MuJoCo testbed: models, scenes, planning, simulated execution,\n"
      "renders and benchmarks.",
      "jist"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  jist::cli::RegisterDemo(app);
  jist::cli::RegisterModels(app);
  jist::cli::RegisterModel(app);
  jist::cli::RegisterRender(app);
  jist::cli::RegisterUrdf2Mjcf(app);
  jist::cli::RegisterScene(app);
  jist::cli::RegisterGrasps(app);
  jist::cli::RegisterPlan(app);
  jist::cli::RegisterRun(app);
  jist::cli::RegisterBench(app);
  jist::cli::RegisterBenchMerge(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const jist::cli::PlanNotSolved&) {
    return 1;
  } catch (const jist::InputError& e) {
    std::fprintf(stderr, "jist: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jist: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
