// The roadmap cache reader (EeRoadmap::Load, the file LoadOrBuildRoadmap keeps per robot + end
// effector): any bytes give a roadmap or null with a reason (then it is rebuilt), never a
// crash or an allocation the file's size does not justify.
//
// Two checks are equalities that random bytes almost never pass and that the unit tests cover
// (test_jist.cc): the model hash, which the target takes from the input itself, and the
// trailing checksum, which the target writes over the input's last 8 bytes. So the fuzzer
// spends its time on what follows them: the sizes, the arrays and the graph's structure. The
// settings are those the seeds were built with (corpus/fuzz_roadmap/README.md).
#include <cstring>
#include <vector>

#include "common/hash.h"
#include "fuzz_input.h"
#include "jist/ee_roadmap.h"

namespace {
constexpr size_t kMagicSize = 8;
constexpr size_t kModelHashOffset = kMagicSize + sizeof(uint32_t);  // after magic and version
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  uint64_t model_hash = 0;
  if (size >= kModelHashOffset + sizeof(model_hash)) {
    std::memcpy(&model_hash, bytes.data() + kModelHashOffset, sizeof(model_hash));
  }
  if (size >= kMagicSize + sizeof(uint64_t)) {
    const size_t end = size - sizeof(uint64_t);
    const uint64_t checksum = jist::Fnv1a(bytes.data() + kMagicSize, end - kMagicSize);
    std::memcpy(bytes.data() + end, &checksum, sizeof(checksum));
  }
  const std::filesystem::path path =
      jist::fuzz::WriteInput("roadmap.bin", bytes.data(), bytes.size());
  jist::EeRoadmapSettings settings;
  settings.vertices = 100;
  std::string why;
  if (auto roadmap = jist::EeRoadmap::Load(path, model_hash, settings, &why)) {
    // Every accessor a planner uses, over the whole graph.
    double sum = 0;
    for (int v = 0; v < roadmap->num_vertices(); ++v) {
      sum += roadmap->hull(v)[roadmap->dim() - 1] + roadmap->configuration(v)[roadmap->dof() - 1];
      (void)roadmap->pose(v);
      for (int e = roadmap->edge_begin(v); e < roadmap->edge_end(v); ++e) {
        sum += roadmap->edge_cost(e) + roadmap->edge_steps(e) + roadmap->edge_target(e);
      }
    }
    (void)sum;
  }
  return 0;
}
