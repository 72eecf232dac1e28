#include "jist/ee_roadmap.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>

#include <unistd.h>

#include "collision/checks.h"
#include "common/check.h"
#include "common/hash.h"
#include "common/parallel.h"
#include "common/rng.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "model/catalog.h"
#include "planning/kdtree.h"

namespace jist {
namespace {

constexpr char kMagic[8] = {'J', 'I', 'S', 'T', 'R', 'E', 'E', '1'};
constexpr uint32_t kFormatVersion = 1;

uint64_t SettingsHash(const EeRoadmapSettings& s) {
  uint64_t h = Fnv1a(&s.vertices, sizeof(s.vertices));
  h = Fnv1a(&s.neighbors, sizeof(s.neighbors), h);
  h = Fnv1a(&s.pose_resolution, sizeof(s.pose_resolution), h);
  return Fnv1a(&s.seed, sizeof(s.seed), h);
}

int NeighbourCount(const EeRoadmapSettings& s) {
  return s.neighbors > 0 ? s.neighbors
                         : std::max(1, static_cast<int>(std::ceil(std::log(double(s.vertices)))));
}

// Binary writing and reading of plain arrays, with a running checksum.
class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  template <class T>
  void Put(const T* data, size_t count) {
    out_.write(reinterpret_cast<const char*>(data), sizeof(T) * count);
    checksum_ = Fnv1a(data, sizeof(T) * count, checksum_);
  }
  template <class T>
  void Put(const T& value) { Put(&value, 1); }
  uint64_t checksum() const { return checksum_; }

 private:
  std::ofstream& out_;
  uint64_t checksum_ = 0xcbf29ce484222325ULL;
};

class Reader {
 public:
  explicit Reader(std::ifstream& in) : in_(in) {}
  template <class T>
  bool Get(T* data, size_t count) {
    in_.read(reinterpret_cast<char*>(data), sizeof(T) * count);
    if (!in_) return false;
    checksum_ = Fnv1a(data, sizeof(T) * count, checksum_);
    return true;
  }
  template <class T>
  bool Get(T& value) { return Get(&value, 1); }
  uint64_t checksum() const { return checksum_; }

 private:
  std::ifstream& in_;
  uint64_t checksum_ = 0xcbf29ce484222325ULL;
};

}  // namespace

Transform EeRoadmap::pose(int v) const {
  const double* p = pose_.data() + 7 * static_cast<size_t>(v);
  return TransformFromPosQuat(p, p + 3);
}

uint64_t EeRoadmap::ModelHash(const ComposedModel& robot) {
  return Fnv1a(robot.arm, Fnv1a(robot.xml));
}

std::shared_ptr<const EeRoadmap> EeRoadmap::Build(
    const ComposedModel& composed, const EeRoadmapSettings& settings,
    const std::function<void(const char*, int, int)>& progress) {
  if (settings.vertices < 2 || settings.vertices > kMaxRoadmapVertices) {
    throw InputError(StrCat("roadmap vertices: ", settings.vertices, " must be in 2 .. ",
                            kMaxRoadmapVertices));
  }
  if (!(settings.pose_resolution > 0)) {
    throw InputError(StrCat("roadmap pose resolution: ", settings.pose_resolution,
                            " must be positive (m)"));
  }
  const RobotModelPtr robot = RobotModel::FromComposition(composed);
  const CollisionModel collision(robot, CollisionSetup{});  // self-collision at home
  auto roadmap = std::make_shared<EeRoadmap>();
  EeRoadmap& r = *roadmap;
  r.n_ = settings.vertices;
  r.k_ = static_cast<int>(robot->hull_points_tcp().cols());
  r.dof_ = robot->num_joints();
  r.settings_ = settings;
  r.model_hash_ = ModelHash(composed);
  const int n = r.n_, dim = r.dim();
  r.hull_.resize(static_cast<size_t>(n) * dim);
  r.pose_.resize(static_cast<size_t>(n) * 7);
  r.q_.resize(static_cast<size_t>(n) * r.dof_);
  const int threads = ThreadCount(settings.threads);
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  auto report = [&](const char* stage, int total) {
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(stage, done.load(), total);
  };

  // 1. Vertices: the i-th vertex is drawn from its own random stream until its configuration
  // is free of self-collision, so the roadmap does not depend on the thread count.
  const Rng base(settings.seed);
  ParallelFor(n, threads, [&](int begin, int end, int thread) {
    CollisionWorkspace ws(collision);
    for (int i = begin; i < end; ++i) {
      Rng rng = base.Stream(static_cast<uint64_t>(i));
      VecX q = RandomConfiguration(*robot, rng);
      for (int attempt = 0; !ConfigurationFree(collision, ws, q); ++attempt) {
        if (attempt == 100000) {
          throw InputError(StrCat("roadmap: ", robot->robot_id(), " + ", robot->gripper_id(),
                                  " collides with itself in nearly every random configuration"));
        }
        q = RandomConfiguration(*robot, rng);
      }
      const Transform X = TcpPoseAt(*robot, ws.kin, q);
      StackHullPoints(robot->hull_points_tcp(), X, r.hull_.data() + static_cast<size_t>(i) * dim);
      double* pose = r.pose_.data() + 7 * static_cast<size_t>(i);
      pose[0] = X.translation().x();
      pose[1] = X.translation().y();
      pose[2] = X.translation().z();
      QuatWxyz(X, pose + 3);
      std::copy(q.data(), q.data() + r.dof_, r.q_.data() + static_cast<size_t>(i) * r.dof_);
      const int d = ++done;
      if (thread == 0 && d % 500 == 0) report("vertices", n);
    }
  });
  report("vertices", n);

  // 2. Edges: each vertex to its nearest by DISP (k-d tree over the stacked hull points).
  const int k = std::min(NeighbourCount(settings), n - 1);
  r.index_ = KdTree<BlockMaxMetric>(dim);
  r.index_.Build(r.hull_.data(), n);
  const KdTree<BlockMaxMetric>& tree = r.index_;
  std::vector<int> nearest(static_cast<size_t>(n) * k);
  done = 0;
  ParallelFor(n, threads, [&](int begin, int end, int thread) {
    std::vector<int> ids(k + 1);
    std::vector<double> dists(k + 1);
    for (int i = begin; i < end; ++i) {
      const int found = tree.Nearest(r.hull(i), k + 1, ids.data(), dists.data());
      int written = 0;
      for (int j = 0; j < found && written < k; ++j) {
        if (ids[j] != i) nearest[static_cast<size_t>(i) * k + written++] = ids[j];
      }
      for (; written < k; ++written) nearest[static_cast<size_t>(i) * k + written] = -1;
      const int d = ++done;
      if (thread == 0 && d % 1000 == 0) report("neighbours", n);
    }
  });
  report("neighbours", n);
  // Undirected union, as sorted adjacency lists.
  std::vector<std::vector<int>> adjacency(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < k; ++j) {
      const int v = nearest[static_cast<size_t>(i) * k + j];
      if (v < 0) continue;
      adjacency[i].push_back(v);
      adjacency[v].push_back(i);
    }
  }
  r.offsets_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    std::sort(adjacency[i].begin(), adjacency[i].end());
    adjacency[i].erase(std::unique(adjacency[i].begin(), adjacency[i].end()), adjacency[i].end());
    r.offsets_[i + 1] = r.offsets_[i] + static_cast<int>(adjacency[i].size());
  }
  r.targets_.resize(r.offsets_[n]);
  for (int i = 0; i < n; ++i) {
    std::copy(adjacency[i].begin(), adjacency[i].end(), r.targets_.begin() + r.offsets_[i]);
  }

  // 3. Edge discretisation: steps so consecutive poses differ by at most the resolution, and
  // the DISP summed along them (the edge's cost, eq. 2).
  r.cost_.resize(r.targets_.size());
  r.steps_.resize(r.targets_.size());
  const Eigen::Matrix3Xd& hull = robot->hull_points_tcp();
  ParallelFor(n, threads, [&](int begin, int end, int) {
    for (int u = begin; u < end; ++u) {
      const Transform Xu = r.pose(u);
      for (int e = r.offsets_[u]; e < r.offsets_[u + 1]; ++e) {
        const Transform Xv = r.pose(r.targets_[e]);
        const double direct = Disp(hull, Xu, Xv);
        const int steps = std::max(1, static_cast<int>(std::ceil(direct / settings.pose_resolution)));
        const PoseInterpolation edge_poses(Xu, Xv);
        double cost = 0;
        Transform previous = Xu;
        for (int s = 1; s <= steps; ++s) {
          const Transform X = edge_poses.At(double(s) / steps);
          cost += Disp(hull, previous, X);
          previous = X;
        }
        r.cost_[e] = cost;
        r.steps_[e] = steps;
      }
    }
  });
  return roadmap;
}

void EeRoadmap::Save(const std::filesystem::path& path) const {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) {
    throw InputError(StrCat("cannot make the cache folder '", path.parent_path().string(), "': ",
                            ec.message()));
  }
  // A name of its own per process: two processes building the same roadmap (parallel tests,
  // cluster jobs) must not write into one file; the last rename wins, both files are whole.
  const std::filesystem::path partial = StrCat(path.string(), ".partial.", getpid());
  {
    std::ofstream out(partial, std::ios::binary);
    if (!out) throw InputError(StrCat("cannot write the roadmap cache '", partial.string(), "'"));
    out.write(kMagic, sizeof(kMagic));
    Writer w(out);
    w.Put(kFormatVersion);
    w.Put(model_hash_);
    const uint64_t settings_hash = SettingsHash(settings_);
    w.Put(settings_hash);
    w.Put(n_);
    w.Put(k_);
    w.Put(dof_);
    const int edges = num_edges();
    w.Put(edges);
    w.Put(hull_.data(), hull_.size());
    w.Put(pose_.data(), pose_.size());
    w.Put(q_.data(), q_.size());
    w.Put(offsets_.data(), offsets_.size());
    w.Put(targets_.data(), targets_.size());
    w.Put(cost_.data(), cost_.size());
    w.Put(steps_.data(), steps_.size());
    const uint64_t checksum = w.checksum();
    out.write(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(partial, ec);
      throw InputError(StrCat("cannot write the roadmap cache '", partial.string(), "'"));
    }
  }
  std::filesystem::rename(partial, path, ec);  // readers never see a half-written file
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw InputError(StrCat("cannot write the roadmap cache '", path.string(), "': ",
                            ec.message()));
  }
}

std::shared_ptr<const EeRoadmap> EeRoadmap::Load(const std::filesystem::path& path,
                                                 uint64_t model_hash,
                                                 const EeRoadmapSettings& settings,
                                                 std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "no cached roadmap";
    return nullptr;
  }
  char magic[8];
  in.read(magic, sizeof(magic));
  if (!in || std::memcmp(magic, kMagic, sizeof(magic)) != 0) {
    *why = "the cache file is not a jist roadmap (corrupt)";
    return nullptr;
  }
  Reader rd(in);
  uint32_t version = 0;
  uint64_t file_model = 0, file_settings = 0;
  auto roadmap = std::make_shared<EeRoadmap>();
  EeRoadmap& r = *roadmap;
  int edges = 0;
  if (!rd.Get(version) || version != kFormatVersion) {
    *why = StrCat("the cache file has format version ", version, ", this build reads ",
                  kFormatVersion);
    return nullptr;
  }
  if (!rd.Get(file_model) || !rd.Get(file_settings) || !rd.Get(r.n_) || !rd.Get(r.k_) ||
      !rd.Get(r.dof_) || !rd.Get(edges)) {
    *why = "the cache file is truncated (corrupt)";
    return nullptr;
  }
  if (file_model != model_hash) {
    *why = "the cache was built for another version of the model (stale)";
    return nullptr;
  }
  if (file_settings != SettingsHash(settings)) {
    *why = "the cache was built with other roadmap settings (stale)";
    return nullptr;
  }
  const int n = r.n_;
  if (n <= 0 || r.k_ <= 0 || r.dof_ <= 0 || edges < 0 || n > 100000000 || edges > 2000000000) {
    *why = "the cache file has impossible sizes (corrupt)";
    return nullptr;
  }
  // The arrays the header announces must be exactly what the file holds, before anything is
  // allocated: a damaged count must not ask for gigabytes. Every factor is below 2^31, so no
  // product or sum below overflows 64 bits.
  const uint64_t un = static_cast<uint64_t>(n), ue = static_cast<uint64_t>(edges);
  const uint64_t doubles = un * 3 * static_cast<uint64_t>(r.k_) + un * 7 +
                           un * static_cast<uint64_t>(r.dof_) + ue;  // hull, pose, q, cost
  const uint64_t ints = (un + 1) + 2 * ue;                          // offsets, targets, steps
  const uint64_t payload = doubles * sizeof(double) + ints * sizeof(int) + sizeof(uint64_t);
  const std::streamoff header_end = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff file_end = in.tellg();
  in.seekg(header_end);
  if (header_end < 0 || file_end < header_end ||
      static_cast<uint64_t>(file_end - header_end) != payload) {
    *why = StrCat("the cache file's size does not match its header (corrupt): ", n,
                  " vertices of ", r.k_, " hull points and ", r.dof_, " joints and ", edges,
                  " edges take ", payload, " bytes after the header, the file has ",
                  file_end - header_end);
    return nullptr;
  }
  r.settings_ = settings;
  r.model_hash_ = file_model;
  r.hull_.resize(static_cast<size_t>(n) * 3 * r.k_);
  r.pose_.resize(static_cast<size_t>(n) * 7);
  r.q_.resize(static_cast<size_t>(n) * r.dof_);
  r.offsets_.resize(n + 1);
  r.targets_.resize(edges);
  r.cost_.resize(edges);
  r.steps_.resize(edges);
  const bool complete = rd.Get(r.hull_.data(), r.hull_.size()) &&
                        rd.Get(r.pose_.data(), r.pose_.size()) &&
                        rd.Get(r.q_.data(), r.q_.size()) &&
                        rd.Get(r.offsets_.data(), r.offsets_.size()) &&
                        rd.Get(r.targets_.data(), r.targets_.size()) &&
                        rd.Get(r.cost_.data(), r.cost_.size()) &&
                        rd.Get(r.steps_.data(), r.steps_.size());
  uint64_t checksum = 0;
  const uint64_t computed = rd.checksum();
  in.read(reinterpret_cast<char*>(&checksum), sizeof(checksum));
  if (!complete || !in || checksum != computed) {
    *why = "the cache file is truncated or its checksum does not match (corrupt)";
    return nullptr;
  }
  // Structural checks, so a damaged file can never index out of bounds.
  bool ok = r.offsets_[0] == 0 && r.offsets_[n] == edges;
  for (int i = 0; ok && i < n; ++i) ok = r.offsets_[i] <= r.offsets_[i + 1];
  for (int e = 0; ok && e < edges; ++e) {
    ok = r.targets_[e] >= 0 && r.targets_[e] < n && r.steps_[e] > 0 && std::isfinite(r.cost_[e]) &&
         r.cost_[e] >= 0;
  }
  if (!ok) {
    *why = "the cache file's graph is inconsistent (corrupt)";
    return nullptr;
  }
  r.index_ = KdTree<BlockMaxMetric>(3 * r.k_);
  r.index_.Build(r.hull_.data(), n);
  return roadmap;
}

// Cache files are named after the models' ids, which for a user's file is its stem. Files are
// told apart by their paths too, so that two `robot.xml` of different folders (robosuite's
// arms) keep a cache each instead of rebuilding over each other; the shipped models keep plain
// names.
std::string SourceTag(const CompositionRequest& r) {
  auto is_file = [](const std::string& s) { return s.find_first_of("/:.") != std::string::npos; };
  if (!is_file(r.robot) && !is_file(r.gripper)) return "";
  const std::string key = StrCat(std::filesystem::absolute(ResolveRobot(r.robot, r.flange).mjcf).string(),
                                 "\n", std::filesystem::absolute(ResolveGripper(r.gripper).mjcf).string(),
                                 "\n", r.flange);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(Fnv1a(key)));
  return StrCat("_", std::string(hex, 8));
}

EeRoadmapPtr LoadOrBuildRoadmap(const CompositionRequest& robot, const EeRoadmapSettings& settings,
                                const std::filesystem::path& cache_dir, bool verbose) {
  CompositionRequest alone = robot;
  alone.parts.clear();
  alone.keyframes.clear();
  alone.add_floor = false;
  alone.X_WB = Transform::Identity();
  alone.model_name.clear();
  const ComposedModel composed = Compose(alone);
  const uint64_t hash = EeRoadmap::ModelHash(composed);
  const std::filesystem::path file =
      cache_dir / StrCat("roadmap_", composed.robot_id, "_", composed.gripper_id, "_",
                         composed.arm, "_v", settings.vertices, SourceTag(robot), ".bin");
  std::string why;
  if (auto roadmap = EeRoadmap::Load(file, hash, settings, &why)) return roadmap;
  if (verbose) {
    std::fprintf(stderr, "jist: building the end-effector roadmap for %s + %s (arm %s, %d "
                 "vertices): %s\n", composed.robot_id.c_str(), composed.gripper_id.c_str(),
                 composed.arm.c_str(), settings.vertices, why.c_str());
  }
  auto progress = [verbose](const char* stage, int done, int total) {
    if (!verbose) return;
    std::fprintf(stderr, "\r  %-10s %6d / %d", stage, done, total);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
  EeRoadmapPtr roadmap = EeRoadmap::Build(composed, settings, progress);
  try {
    roadmap->Save(file);
    if (verbose) std::fprintf(stderr, "  cached in %s\n", file.string().c_str());
  } catch (const InputError& e) {
    // An unwritable cache only costs time next run; say so, quiet or not.
    std::fprintf(stderr, "jist: warning: the roadmap is not cached (%s); it is built again next "
                 "time\n", e.what());
  }
  return roadmap;
}

}  // namespace jist
