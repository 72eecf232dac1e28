#include "benchmark/runner.h"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <ctime>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "benchmark/progress.h"
#include "common/check.h"
#include "common/data_dir.h"
#include "common/parallel.h"
#include "planners/registry.h"

namespace jist::bench {
namespace {

std::string HostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf[0] ? buf : "unknown";
}

std::string CpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 2);
      break;
    }
  }
  return StrCat(model, " x ", std::thread::hardware_concurrency());
}

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

}  // namespace

std::vector<TrialKey> ShardTrials(const BenchSuite& suite, const Shard& shard) {
  JIST_DEMAND(shard.count >= 1 && shard.index >= 0 && shard.index < shard.count, "bad shard ",
              shard.index, "/", shard.count);
  std::vector<TrialKey> keys;
  int64_t unit = 0;  // (setup, trial): one seed's problem, every planner on it
  for (int s = 0; s < static_cast<int>(suite.setups.size()); ++s) {
    for (int t = 0; t < suite.trials; ++t, ++unit) {
      if (unit % shard.count != shard.index) continue;
      for (int p = 0; p < static_cast<int>(suite.planners.size()); ++p) keys.push_back({s, t, p});
    }
  }
  return keys;
}

std::vector<EeRoadmapPtr> PrepareRoadmaps(const BenchSuite& suite,
                                          const std::vector<TrialKey>& trials,
                                          const std::filesystem::path& cache_dir, int threads,
                                          bool verbose) {
  std::vector<bool> needed(suite.setups.size(), false);
  for (const TrialKey& k : trials) {
    if (FindPlanner(suite.planners.at(k.planner_index)).needs_roadmap) {
      needed[k.setup_index] = true;
    }
  }
  std::vector<EeRoadmapPtr> roadmaps(suite.setups.size());
  std::map<std::tuple<std::string, std::string, std::string>, EeRoadmapPtr> built;
  for (size_t s = 0; s < suite.setups.size(); ++s) {
    if (!needed[s]) continue;
    const BenchSetup& setup = suite.setups[s];
    const auto key = std::make_tuple(setup.robot, setup.gripper, setup.arm);
    EeRoadmapPtr& roadmap = built[key];
    if (roadmap == nullptr) {
      CompositionRequest robot;
      robot.robot = setup.robot;
      robot.gripper = setup.gripper;
      robot.arm = setup.arm;
      EeRoadmapSettings settings;
      settings.vertices = suite.roadmap_vertices;
      settings.threads = threads;
      roadmap = LoadOrBuildRoadmap(robot, settings, cache_dir.empty() ? CacheDir() : cache_dir,
                                   verbose);
    }
    roadmaps[s] = roadmap;
  }
  return roadmaps;
}

BenchRecords RunBenchmark(const BenchSuite& suite, const RunOptions& options) {
  ValidateSuite(suite);
  if (options.shard.count < 1 || options.shard.index < 0 ||
      options.shard.index >= options.shard.count) {
    throw InputError(StrCat("--shard ", options.shard.index, "/", options.shard.count,
                            ": expected I/N with 0 <= I < N"));
  }
  BenchRecords out;
  out.suite = suite;
  out.fingerprint = SuiteFingerprint(suite);
  const std::vector<TrialKey> keys = ShardTrials(suite, options.shard);

  // 1. The roadmaps, once, before any trial (immutable, shared by the workers).
  std::atomic<bool> cancel{false};
  TrialContext context;
  context.suite = &out.suite;
  context.roadmaps =
      PrepareRoadmaps(suite, keys, options.cache_dir, options.threads, options.progress);
  context.cancel = &cancel;
  context.execute = options.execute;

  // 2. The trials on a pool of workers; each writes its own slot.
  RunInfo run;
  run.shard_index = options.shard.index;
  run.shard_count = options.shard.count;
  run.host = HostName();
  run.cpu = CpuInfo();
  run.started = UtcNow();
  const int n = static_cast<int>(keys.size());
  // Work units: the keys of one (setup, trial), consecutive in canonical order.
  std::vector<int> unit_begin;
  for (int i = 0; i < n; ++i) {
    if (i == 0 || keys[i].setup_index != keys[i - 1].setup_index ||
        keys[i].trial != keys[i - 1].trial) {
      unit_begin.push_back(i);
    }
  }
  const int units = static_cast<int>(unit_begin.size());
  unit_begin.push_back(n);
  const int workers = std::max(1, std::min(ThreadCount(options.threads), units));
  run.threads = workers;
  out.records.resize(keys.size());
  std::atomic<int> next{0};
  std::mutex mutex;
  std::condition_variable finished;
  int done = 0;
  std::exception_ptr error;
  const auto t0 = std::chrono::steady_clock::now();
  if (options.progress) {
    std::fprintf(stderr, "bench: suite %s, %zu setups x %d trials x %zu planners; %d trials in "
                 "shard %d/%d on %d threads\n",
                 suite.name.c_str(), suite.setups.size(), suite.trials, suite.planners.size(), n,
                 options.shard.index, options.shard.count, workers);
  }
  ProgressLine progress(n, options.progress);
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (int u = next++; u < units && !cancel.load(); u = next++) {
        try {
          const TrialKey& first = keys[unit_begin[u]];
          const TrialProblem problem = MakeTrialProblem(
              suite.setups[first.setup_index], suite.seed_base + uint64_t(first.trial),
              suite.follow_up);
          for (int i = unit_begin[u]; i < unit_begin[u + 1] && !cancel.load(); ++i) {
            out.records[i] = RunBenchTrial(context, problem, keys[i].setup_index, keys[i].trial,
                                      keys[i].planner_index);
            std::lock_guard<std::mutex> lock(mutex);
            ++done;
            finished.notify_one();
          }
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!error) error = std::current_exception();
          cancel = true;
          finished.notify_one();
        }
      }
    });
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (done < n && !error) {
      finished.wait_for(lock, std::chrono::seconds(1));
      const int d = done;
      lock.unlock();
      progress.Update(d);
      lock.lock();
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  progress.Finish(done);
  run.duration = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.runs.push_back(run);
  SortCanonically(out.records);
  return out;
}

}  // namespace jist::bench
