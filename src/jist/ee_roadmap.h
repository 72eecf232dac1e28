// R_ee, the end-effector reachability roadmap (Section IV-A): built offline without any scene
// from random arm configurations; its vertices are the TCP poses those reach, each joined to
// its ceil(log |V|) nearest by DISP, its edges SE(3) interpolations discretised at a pose
// resolution. All poses are in the robot's base frame, so one roadmap serves every scene the
// robot stands in (DISP does not change under a rigid motion of both poses).
//
// Built in parallel, cached on disk per robot + end effector + arm (a versioned binary file
// keyed by a hash of the composed model and the settings); a corrupt or stale file is
// detected, reported and rebuilt.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/pose.h"
#include "model/compose.h"
#include "model/robot_model.h"
#include "planning/kdtree.h"

namespace jist {

/// The largest R_ee built: forty times the paper's, a few hundred MB; more is a typing error.
inline constexpr int kMaxRoadmapVertices = 1000000;

struct EeRoadmapSettings {
  int vertices = 25000;          ///< |V_ee| (the paper's size)
  int neighbors = 0;             ///< per vertex; 0: ceil(log |V|)
  double pose_resolution = 0.02; ///< DISP between consecutive poses along an edge (m)
  uint64_t seed = 1;
  int threads = 0;               ///< 0: all cores
};

class EeRoadmap {
 public:
  int num_vertices() const { return n_; }
  int num_edges() const { return static_cast<int>(targets_.size()); }  ///< directed (2x undirected)
  int hull_points() const { return k_; }
  int dim() const { return 3 * k_; }           ///< stacked hull points per vertex
  int dof() const { return dof_; }
  uint64_t model_hash() const { return model_hash_; }
  const EeRoadmapSettings& settings() const { return settings_; }

  /// Stacked hull points (3k, base frame) of vertex v.
  const double* hull(int v) const { return hull_.data() + static_cast<size_t>(v) * dim(); }
  /// TCP pose of vertex v in the base frame.
  Transform pose(int v) const;
  /// The arm configuration that reached vertex v (n values).
  const double* configuration(int v) const { return q_.data() + static_cast<size_t>(v) * dof_; }

  /// Edges of u: indices [edge_begin(u), edge_end(u)) into edge_target/cost/steps.
  int edge_begin(int u) const { return offsets_[u]; }
  int edge_end(int u) const { return offsets_[u + 1]; }
  int edge_target(int e) const { return targets_[e]; }
  double edge_cost(int e) const { return cost_[e]; }   ///< DISP summed along its poses (m)
  int edge_steps(int e) const { return steps_[e]; }    ///< interpolation steps

  /// Nearest-neighbour index over the vertices' stacked hull points (DISP).
  const KdTree<BlockMaxMetric>& index() const { return index_; }

  /// Builds the roadmap for the composed robot + end effector (no scene), reporting progress
  /// (done, total) from the calling thread.
  static std::shared_ptr<const EeRoadmap> Build(
      const ComposedModel& robot, const EeRoadmapSettings& settings,
      const std::function<void(const char* stage, int done, int total)>& progress = {});

  /// Writes the cache file. Throws InputError if it cannot be written.
  void Save(const std::filesystem::path& path) const;
  /// Reads a cache file; returns null with `why` set when the file is missing, corrupt, of
  /// another format version, or built for another model or settings.
  static std::shared_ptr<const EeRoadmap> Load(const std::filesystem::path& path,
                                               uint64_t model_hash,
                                               const EeRoadmapSettings& settings,
                                               std::string* why);

  /// The hash that keys a roadmap: the composed model's text and the settings.
  static uint64_t ModelHash(const ComposedModel& robot);

 private:
  int n_ = 0, k_ = 0, dof_ = 0;
  uint64_t model_hash_ = 0;
  EeRoadmapSettings settings_;
  std::vector<double> hull_;   // n * 3k
  std::vector<double> pose_;   // n * 7: position, quaternion w x y z
  std::vector<double> q_;      // n * dof
  std::vector<int> offsets_;   // n + 1
  std::vector<int> targets_;
  std::vector<double> cost_;
  std::vector<int> steps_;
  KdTree<BlockMaxMetric> index_{3};
};

using EeRoadmapPtr = std::shared_ptr<const EeRoadmap>;

/// The roadmap of a robot + end effector + arm: loaded from `cache_dir` when a valid file is
/// there, else built (with a progress line on stderr when `verbose`) and saved. The composition
/// is that of robot and end effector alone (the request's parts and keyframes are ignored).
EeRoadmapPtr LoadOrBuildRoadmap(const CompositionRequest& robot, const EeRoadmapSettings& settings,
                                const std::filesystem::path& cache_dir, bool verbose = true);

}  // namespace jist
