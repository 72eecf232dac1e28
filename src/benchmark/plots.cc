#include "benchmark/plots.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "common/check.h"
#include "common/data_dir.h"

namespace jist::bench {
namespace {

constexpr const char* kInstallHint =
    "the plots need Debian's python3 with matplotlib (apt-get install python3-matplotlib, as "
    "tools/install-deps.sh does); pass --no-plots to skip them";

// Runs argv[0] with the arguments and returns its exit status (127 when it cannot start).
int Run(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::string PlotPython(const PlotOptions& options) {
  if (!options.python.empty()) return options.python;
  if (const char* env = std::getenv("JIST_PYTHON"); env != nullptr && *env) return env;
  return "/usr/bin/python3";
}

std::filesystem::path PlotScript(const PlotOptions& options) {
  if (!options.script.empty()) return options.script;
  if (const char* env = std::getenv("JIST_BENCH_PLOTS"); env != nullptr && *env) return env;
  return DataDir() / "tools" / "bench_plots.py";
}

void MakePlots(const std::filesystem::path& dir, const PlotOptions& options) {
  const std::string python = PlotPython(options);
  if (access(python.c_str(), X_OK) != 0) {
    throw std::runtime_error(StrCat("plots: no Python interpreter at '", python, "': ",
                                    kInstallHint));
  }
  const std::filesystem::path script = PlotScript(options);
  if (!std::filesystem::is_regular_file(script)) {
    throw std::runtime_error(StrCat("plots: the plot script '", script.string(),
                                    "' is missing (set JIST_BENCH_PLOTS to tools/bench_plots.py)"));
  }
  if (Run({python, "-c", "import matplotlib"}) != 0) {
    throw std::runtime_error(StrCat("plots: '", python, "' cannot import matplotlib: ",
                                    kInstallHint));
  }
  const int status = Run({python, script.string(), dir.string()});
  if (status != 0) {
    throw std::runtime_error(StrCat("plots: '", python, " ", script.string(), " ", dir.string(),
                                    "' failed with exit status ", status));
  }
}

}  // namespace jist::bench
