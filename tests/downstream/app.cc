// Plans and executes a pick through the installed library; exits 0 when the target was lifted.
#include <cstdio>

#include <jist/jist.h>

int main() {
  jist::TrialRequest request;
  request.robot = "iiwa14";
  request.gripper = "parallel";
  request.scene = "table";
  request.iterations = 3000;
  request.roadmap_vertices = 2000;
  const jist::TrialResult result = jist::RunTrial(request);
  std::printf("jist %s: %s\n", jist::kVersion, result.summary.c_str());
  return result.success ? 0 : 1;
}
