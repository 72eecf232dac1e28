// jist: pick-and-place motion planning in clutter (the JIST planner) on a MuJoCo testbed.
// The whole command line, for the `jist` program and for the Python package's `jist` command.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <mujoco/mujoco.h>

#include "common/check.h"
#include "common/version.h"
#include "commands.h"

namespace jist::cli {

int Main(int argc, const char* const* argv, bool throw_input_errors) {
  CLI::App app{
      "jist: fast, anytime motion planning for pick-and-place in clutter (the JIST planner of\n"
      "Kimmel et al. 2018) on a MuJoCo testbed: models, scenes, planning, simulated execution,\n"
      "renders and benchmarks.",
      "jist"};
  app.set_version_flag("--version", StrCat("jist ", kVersion, " (MuJoCo ", mj_versionString(), ")"));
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
    // CLI11 says only "A subcommand is required" for a word that names none.
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (argc > 1 && argv[1][0] != '-' &&
        std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      throw InputError(StrCat("unknown command '", argv[1], "'", DidYouMean(argv[1], names),
                              "; the commands: ", JoinNames(names)));
    }
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (throw_input_errors && e.get_exit_code() != 0) throw InputError(e.what());
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  } catch (const jist::cli::PlanNotSolved&) {
    return 1;
  } catch (const jist::InputError& e) {
    if (throw_input_errors) throw;
    std::fprintf(stderr, "jist: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jist: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace jist::cli
