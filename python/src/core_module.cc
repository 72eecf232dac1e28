// jist._core: the C++ testbed behind the Python package. Requests come in and results go out as
// JSON text (the plan file's and `jist run --json`'s documents), so the Python results carry
// exactly the figures the command line writes; the package's Python side turns them into
// numpy arrays and result objects. Planning and execution run with the GIL released, on a
// worker thread that the calling thread watches for Ctrl-C and reports on to a callback.
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/stl/function.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>
#include <nlohmann/json.hpp>

#include <mujoco/mujoco.h>

#include "commands.h"
#include "common/check.h"
#include "common/files.h"
#include "common/version.h"
#include "planning/plan_file.h"
#include "kinematics/forward.h"
#include "model/mujoco_load.h"
#include "render/renderer.h"
#include "testbed/request_json.h"
#include "testbed/saved_plan.h"
#include "testbed/trajectory_file.h"
#include "testbed/trial.h"

namespace nb = nanobind;
using nlohmann::json;

namespace jist::python {
namespace {

using Progress = std::function<void(const std::string&)>;

// What the worker is doing, for the progress callback.
struct WorkState {
  std::atomic<bool> cancel{false};
  std::atomic<uint64_t> iterations{0};
  std::atomic<int> stage{0};  // 0 scene, 1 planning, 2 execution
};

const char* StageName(int stage) {
  switch (stage) {
    case 0: return "scene";
    case 1: return "planning";
    default: return "execution";
  }
}

// Runs work(state) on a worker thread with the GIL released. Every 50 ms the calling thread
// takes the GIL back to look for a pending signal (Ctrl-C: the worker is cancelled, joined, and
// KeyboardInterrupt raised) and to call `progress` with {"stage", "elapsed", "iterations"}.
// An exception of the worker is rethrown here (InputError becomes ValueError).
std::string RunWatched(const std::function<std::string(WorkState&)>& work, const Progress& progress) {
  WorkState state;
  std::packaged_task<std::string()> task([&] { return work(state); });
  std::future<std::string> done = task.get_future();
  const auto t0 = std::chrono::steady_clock::now();
  bool interrupted = false;
  {
    nb::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      nb::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        state.cancel = true;
        break;
      }
      if (progress) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        json p = {{"stage", StageName(state.stage.load())},
                  {"elapsed", elapsed},
                  {"iterations", state.iterations.load()}};
        try {
          progress(p.dump());
        } catch (...) {
          state.cancel = true;
          nb::gil_scoped_release again;
          worker.join();
          throw;
        }
      }
    }
    worker.join();
  }
  if (interrupted) {
    try {
      done.get();
    } catch (...) {
    }
    throw nb::python_error();
  }
  return done.get();
}

TrialRequest Request(const std::string& request_json, WorkState* state) {
  TrialRequest r = TrialRequestFromJson(request_json);
  if (state != nullptr) {
    r.cancel = &state->cancel;
    r.progress_iterations = &state->iterations;
  }
  return r;
}

json ScenePart(const TrialResult& result) {
  return {{"xml", result.problem.scene.composed.xml}, {"notes", TrialJson(result)["notes"]}};
}

std::string Plan(const std::string& request_json, const Progress& progress) {
  return RunWatched(
      [&](WorkState& state) {
        TrialResult result;
        result.request = Request(request_json, &state);
        result.problem = PrepareTrial(result.request);
        state.stage = 1;
        Rng rng(result.request.seed);
        result.plan = PlanTrial(result.problem, result.request, rng, &result.timings,
                                &result.validation);
        json doc;
        doc["plan"] = PlanFileJson(MakePlanFile(result.problem, result.plan, result.request.planner,
                                                "plan.scene.xml"));
        doc["trial"] = TrialJson(result);
        doc["scene"] = ScenePart(result);
        return doc.dump();
      },
      progress);
}

std::string Run(const std::string& request_json, const std::string& plan_path,
                const Progress& progress) {
  return RunWatched(
      [&](WorkState& state) {
        TrialResult result;
        result.request = Request(request_json, &state);
        // Before planning: a bad output path fails at once.
        if (!result.request.replay.empty()) CheckOutputPath(result.request.replay, "replay");
        if (!result.request.image_sheet.empty()) {
          CheckOutputPath(result.request.image_sheet, "image_sheet");
        }
        const auto t0 = std::chrono::steady_clock::now();
        result.problem = PrepareTrial(result.request);
        result.timings.scene =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        state.stage = 1;
        if (plan_path.empty()) {
          Rng rng(result.request.seed);
          result.plan = PlanTrial(result.problem, result.request, rng, &result.timings,
                                  &result.validation);
        } else {
          UseSavedPlan(result, ReadPlanFile(plan_path), plan_path);
        }
        state.stage = 2;
        if (result.request.execute) ExecuteTrial(result);
        result.timings.total =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        json doc;
        doc["plan"] = PlanFileJson(MakePlanFile(result.problem, result.plan, result.request.planner,
                                                "plan.scene.xml"));
        doc["trial"] = TrialJson(result);
        doc["scene"] = ScenePart(result);
        json frames = json::array();
        for (const std::string& f : result.key_frames) frames.push_back(f);
        doc["key_frames"] = frames;
        return doc.dump();
      },
      progress);
}

std::string ComposeXml(const std::string& request_json) {
  TrialRequest r = Request(request_json, nullptr);
  nb::gil_scoped_release release;
  const ManipulationProblem problem = PrepareTrial(r);
  json doc = {{"xml", problem.scene.composed.xml},
              {"start_qpos", std::vector<double>(problem.start_qpos.data(),
                                                 problem.start_qpos.data() + problem.start_qpos.size())},
              {"joint_names", problem.robot->joint_names()}};
  return doc.dump();
}

// Images of the composed world at its start state from one of its cameras: RGB bytes, and
// depth (float32 metres) and segmentation (int32 geom ids) bytes when asked (else empty).
nb::tuple RenderCamera(const std::string& request_json, const std::string& camera, int width,
                       int height, bool depth, bool segmentation) {
  TrialRequest r = Request(request_json, nullptr);
  Image rgb;
  DepthImage z;
  SegmentationImage seg;
  {
    nb::gil_scoped_release release;
    const ManipulationProblem problem = PrepareTrial(r);
    const mjModel* m = problem.robot->mj();
    MjDataPtr d(mj_makeData(m));
    mju_copy(d->qpos, problem.start_qpos.data(), m->nq);
    mj_forward(m, d.get());
    Renderer renderer(m, width, height);
    renderer.SetCamera(CameraSpec{.model_camera = camera});
    renderer.Render(d.get(), rgb);
    if (depth) renderer.RenderDepth(d.get(), z);
    if (segmentation) renderer.RenderSegmentation(d.get(), seg);
  }
  return nb::make_tuple(
      nb::bytes(reinterpret_cast<const char*>(rgb.rgb.data()), rgb.rgb.size()),
      nb::bytes(reinterpret_cast<const char*>(z.metres.data()), z.metres.size() * sizeof(float)),
      nb::bytes(reinterpret_cast<const char*>(seg.geom.data()), seg.geom.size() * sizeof(int32_t)));
}

// The composed world compiled by this module's libmujoco, the one `import mujoco` runs on: the
// address of an mjModel whose ownership passes to the caller (mujoco.MjModel._from_model_ptr
// wraps it without a copy and frees it).
uintptr_t ComposeModel(const std::string& xml) {
  nb::gil_scoped_release release;
  MjModelPtr model = LoadModelFromXml(xml, "the composed world");
  return reinterpret_cast<uintptr_t>(model.release());
}

std::vector<double> TcpPoseOf(const std::string& request_json, const std::vector<double>& q) {
  TrialRequest r = Request(request_json, nullptr);
  nb::gil_scoped_release release;
  const ManipulationProblem problem = PrepareTrial(r);
  const RobotModel& robot = *problem.robot;
  if (static_cast<int>(q.size()) != robot.num_joints()) {
    throw InputError(StrCat("q has ", q.size(), " values; the planning joints are ",
                            robot.num_joints()));
  }
  Workspace ws(robot);
  mju_copy(ws.data->qpos, problem.start_qpos.data(), robot.mj()->nq);
  UpdateAllKinematics(robot, ws);
  const VecX qv = Eigen::Map<const VecX>(q.data(), static_cast<Eigen::Index>(q.size()));
  UpdateKinematics(robot, ws, qv, Frames::kTcp);
  const Transform X_WT = TcpPose(robot, ws);
  double quat[4];
  QuatWxyz(X_WT, quat);
  const Vec3 p = X_WT.translation();
  return {p.x(), p.y(), p.z(), quat[0], quat[1], quat[2], quat[3]};
}

std::string PlanTrajectory(const std::string& request_json,
                           const std::vector<std::vector<double>>& path, double rate) {
  const TrialRequest r = Request(request_json, nullptr);
  std::vector<VecX> waypoints;
  waypoints.reserve(path.size());
  for (const std::vector<double>& row : path) {
    waypoints.push_back(Eigen::Map<const VecX>(row.data(), static_cast<Eigen::Index>(row.size())));
  }
  nb::gil_scoped_release release;
  return PlanTrajectoryJson(r, waypoints, rate).dump();
}

std::string ReadPlan(const std::string& path) { return PlanFileJson(ReadPlanFile(path)).dump(); }

int Cli(const std::vector<std::string>& args, bool raise_input_errors) {
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  nb::gil_scoped_release release;
  return cli::Main(static_cast<int>(argv.size()), argv.data(), raise_input_errors);
}

}  // namespace
}  // namespace jist::python

NB_MODULE(_core, m) {
  using namespace jist::python;
  m.doc() = "The C++ core of the jist package (use the functions of `jist`, not these).";
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const jist::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("version", [] { return std::string(jist::kVersion); }, "The jist version.");
  m.def("mujoco_version", [] { return std::string(mj_versionString()); },
        "The version of the libmujoco this module runs on.");
  m.def("compose_xml", &ComposeXml, nb::arg("request_json"),
        "The composed scene of a request: JSON {xml, start_qpos, joint_names}.");
  m.def("plan", &Plan, nb::arg("request_json"), nb::arg("progress").none() = nb::none(),
        "Plans a request: JSON {plan (jist-plan/1), trial (jist-trial/1), scene}.");
  m.def("run", &Run, nb::arg("request_json"), nb::arg("plan_path") = "",
        nb::arg("progress").none() = nb::none(),
        "Plans (or reads plan_path) and executes: JSON {plan, trial, scene, key_frames}.");
  m.def("compile_model", &ComposeModel, nb::arg("xml"),
        "Compiles MJCF text; returns the mjModel address, owned by the caller.");
  m.def("tcp_pose", &TcpPoseOf, nb::arg("request_json"), nb::arg("q"),
        "The TCP pose [x y z qw qx qy qz] at planning-joint values q, from jist's kinematics.");
  m.def("plan_trajectory", &PlanTrajectory, nb::arg("request_json"), nb::arg("path"),
        nb::arg("rate"),
        "The path time-parameterised as the executor follows it: jist-trajectory/1 JSON.");
  m.def("render", &RenderCamera, nb::arg("request_json"), nb::arg("camera"), nb::arg("width"),
        nb::arg("height"), nb::arg("depth"), nb::arg("segmentation"),
        "RGB, depth and segmentation bytes of the composed world's start from a camera.");
  m.def("read_plan", &ReadPlan, nb::arg("path"), "Reads and checks a jist-plan/1 file.");
  m.def("cli", &Cli, nb::arg("argv"), nb::arg("raise_input_errors") = false,
        "Runs the jist command line; returns its exit status (bad input: ValueError when "
        "raise_input_errors).");
}
