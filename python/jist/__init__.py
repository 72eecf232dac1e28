"""jist: fast, anytime pick-and-place motion planning in clutter (the JIST planner of Kimmel,
Shome, Littlefield and Bekris) on a MuJoCo testbed.

The package runs the project's C++ core on the very libmujoco that ``import mujoco`` loads:

    import jist, mujoco

    model = jist.compose("iiwa14", "reflex", "shelf", seed=3)      # a mujoco.MjModel
    plan = jist.plan("iiwa14", "reflex", "shelf", seed=3, iterations=3000)
    print(plan.status, plan.cost, plan.path.shape)                 # waypoints x joints
    plan.save("pick.json")                                         # jist-plan/1
    run = jist.execute(plan, video="pick.mp4")                     # MuJoCo physics
    print(run.success, run.reason)

Every function raises ValueError, with the message the command line prints, for bad input;
planning and execution release the GIL, Ctrl-C (KeyboardInterrupt) cancels them, and
`progress` callbacks receive a dict {"stage", "elapsed", "iterations"} about every 50 ms.
"""

from __future__ import annotations

import json as _json
import math as _math
import os as _os
import pathlib as _pathlib
import tempfile as _tempfile
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Sequence

import mujoco  # loads libmujoco first: jist._core links the same library
import numpy as np

_DATA = _pathlib.Path(__file__).resolve().parent / "data"
if (_DATA / "models").is_dir():
    _os.environ.setdefault("JIST_DATA_DIR", str(_DATA))


def _coacd_library() -> Optional[str]:
    """lib_coacd.so of this interpreter's coacd, which decomposes non-convex collision meshes."""
    import importlib.util

    spec = importlib.util.find_spec("coacd")
    if spec is None or spec.origin is None:
        return None
    folder = _pathlib.Path(spec.origin).parent
    found = sorted(folder.glob("lib_coacd*"))
    return str(found[0]) if found else None


if "JIST_COACD_LIBRARY" not in _os.environ and (_coacd := _coacd_library()) is not None:
    _os.environ["JIST_COACD_LIBRARY"] = _coacd

from jist import _core  # noqa: E402

__version__ = _core.version()
MUJOCO_VERSION = _core.mujoco_version()

Progress = Callable[[dict], Any]

__all__ = [
    "MUJOCO_VERSION",
    "PlanResult",
    "RunResult",
    "bench",
    "compose",
    "compose_xml",
    "execute",
    "load_plan",
    "plan",
    "render",
    "run",
    "tcp_pose",
]


def _request(robot, gripper, scene, seed, arm, task, objects=None, clearance=None, **more):
    r = {"robot": str(robot), "gripper": str(gripper), "scene": str(scene), "task": str(task)}
    if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool):
        raise ValueError(f"seed {seed!r}: must be a whole number >= 0")
    r["seed"] = int(seed)
    if arm:
        r["arm"] = str(arm)
    if objects is not None:
        r["objects"] = objects
    if clearance is not None:
        r["clearance"] = clearance
    r.update({k: v for k, v in more.items() if v is not None})
    return r


def _budget(time, iterations):
    if time is None and iterations is None:
        return {"time": 10.0}
    if time is not None:
        if isinstance(time, bool) or not isinstance(time, (int, float, np.number)):
            raise ValueError(f"time {time!r}: must be a number of seconds > 0, or None")
        if _math.isnan(time):
            raise ValueError("time nan: must be a number of seconds > 0, or None")
        # JSON has no infinity; a budget beyond the clock's range plans as long as asked.
        time = min(float(time), 1e300)
    out = {"time": 0.0 if time is None else time}
    if iterations is not None:
        out["iterations"] = iterations
    return out


def _path(path):
    return None if path is None else _os.fspath(path)


def _progress(callback: Optional[Progress]):
    if callback is None:
        return None
    return lambda text: callback(_json.loads(text))


def compose_xml(robot: str, gripper: str, scene: Optional[str] = None, seed: int = 1,
                arm: Optional[str] = None, task: str = "pick",
                flange: Optional[str] = None) -> str:
    """The composed world as standalone MJCF text: robot + end effector + scene + seeded clutter,
    with the keyframe ``start`` (the full initial state; for ``task="place"`` the object held).

    robot, gripper: an id of ``jist models`` (e.g. "iiwa14", "reflex"), an MJCF path, or a
        MuJoCo Menagerie name "menagerie:FOLDER[/FILE.xml]" (from ``$MENAGERIE_ROOT`` or the
        mujoco-menagerie cache); a file written for plain MuJoCo is imported, and a robot may
        be a URDF path, converted with its meshes (models/README.md).
    scene: "table", "shelf" or a scene JSON path; None: the table.
    flange: the flange site or body of a robot file written for plain MuJoCo (as ``--flange``);
        None: its ``attachment_site``, else the chain's last link.
    """
    doc = _json.loads(_core.compose_xml(_json.dumps(
        _request(robot, gripper, scene or "table", seed, arm, task, time=1.0, flange=flange))))
    return doc["xml"]


def compose(robot: str, gripper: str, scene: Optional[str] = None, seed: int = 1,
            arm: Optional[str] = None, task: str = "pick",
            flange: Optional[str] = None) -> mujoco.MjModel:
    """The composed world (see compose_xml) compiled by MuJoCo: a ``mujoco.MjModel`` whose
    keyframe ``start`` holds the initial state, e.g. ``mujoco.mj_resetDataKeyframe(model, data,
    model.key("start").id)``."""
    xml = compose_xml(robot, gripper, scene, seed, arm, task, flange)
    # jist's libmujoco is mujoco's: the model it compiles is handed over without a copy.
    return mujoco.MjModel._from_model_ptr(_core.compile_model(xml))


def render(robot: str, gripper: str, scene: Optional[str] = None, seed: int = 1,
           camera: str = "view_main", width: int = 640, height: int = 480, depth: bool = False,
           segmentation: bool = False, arm: Optional[str] = None, task: str = "pick",
           flange: Optional[str] = None) -> dict:
    """Off-screen images (OSMesa) of the composed world at its start state, from one of its
    cameras: the scene's views ("view_main", "view_side", or the scene file's ``views``) or the
    end effector's "wrist" camera, which looks along the approach.

    Returns {"rgb": (height, width, 3) uint8} and, when asked, "depth": (height, width)
    float32 metres along the camera's view axis (inf where nothing is within the far plane)
    and "segmentation": (height, width) int32 model geom ids (-1: none), for the geoms of
    ``compose(...)``'s model. Raises ValueError for an unknown camera (listing the model's) or
    a size outside 1..4096."""
    for name, v in (("width", width), ("height", height)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise ValueError(f"{name} {v!r}: must be a whole number of pixels")
    req = _request(robot, gripper, scene or "table", seed, arm, task, time=1.0, flange=flange)
    rgb, z, seg = _core.render(_json.dumps(req), str(camera), int(width), int(height),
                               bool(depth), bool(segmentation))
    out = {"rgb": np.frombuffer(rgb, dtype=np.uint8).reshape(height, width, 3)}
    if depth:
        out["depth"] = np.frombuffer(z, dtype=np.float32).reshape(height, width)
    if segmentation:
        out["segmentation"] = np.frombuffer(seg, dtype=np.int32).reshape(height, width)
    return out


def tcp_pose(robot: str, gripper: str, q: Sequence[float], scene: Optional[str] = None,
             seed: int = 1, arm: Optional[str] = None, task: str = "pick",
             flange: Optional[str] = None) -> np.ndarray:
    """The tool centre point's world pose [x, y, z, qw, qx, qy, qz] at planning-joint values q,
    from jist's own kinematics, in the composed world of the same arguments."""
    req = _request(robot, gripper, scene or "table", seed, arm, task, time=1.0, flange=flange)
    return np.array(_core.tcp_pose(_json.dumps(req), [float(v) for v in q]))


@dataclass
class PlanResult:
    """A plan: the planner's result for one pick or place problem.

    status: "solved", "timeout", "iteration_limit", "no_goal", "invalid_start", ...
    path: (waypoints x joints) joint values of the planning joints; straight joint-space
        segments between waypoints are the motion; empty when not solved.
    joint_names: the planning joints, in column order.
    cost: DISP cost of the path (m; inf when not solved).
    time_to_first: seconds to the first solution (None when not solved).
    history: (k x 2) array of (time s, cost) of every improvement.
    goals: (g x 7) goal TCP poses [x y z qw qx qy qz] (pre-grasps or pre-placements).
    goal_index: the goal the path ends at (-1: none).
    counters: the planner's counters (iterations, configuration checks, ...).
    validation: MuJoCo's independent check of the path (valid, reason, ...).
    notes: what the scene set-up reports (clutter redrawn, goals dropped, ...).
    document: the jist-plan/1 document; scene_xml: the composed scene it was planned in.
    """

    status: str
    path: np.ndarray
    joint_names: list
    cost: float
    time_to_first: Optional[float]
    history: np.ndarray
    goals: np.ndarray
    goal_index: int
    counters: dict
    validation: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)
    document: dict = field(default_factory=dict, repr=False)
    scene_xml: str = field(default="", repr=False)

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    @classmethod
    def _from(cls, plan_doc: dict, validation: Optional[dict] = None, notes=None, scene_xml=""):
        goals = [g["pos"] + g["quat"] for g in plan_doc.get("goals", [])]
        history = [(s["time"], s["cost"]) for s in plan_doc.get("solutions", [])]
        cost = plan_doc.get("cost")
        return cls(
            status=plan_doc["status"],
            path=np.array(plan_doc["path"], dtype=float).reshape(-1, len(plan_doc["joints"])),
            joint_names=list(plan_doc["joints"]),
            cost=float("inf") if cost is None else float(cost),
            time_to_first=plan_doc.get("time_to_first"),
            history=np.array(history, dtype=float).reshape(-1, 2),
            goals=np.array(goals, dtype=float).reshape(-1, 7),
            goal_index=int(plan_doc.get("goal_index", -1)),
            counters=dict(plan_doc.get("counters", {})),
            validation=dict(validation or {}),
            notes=list(notes or []),
            document=plan_doc,
            scene_xml=scene_xml,
        )

    def save(self, path) -> None:
        """Writes the plan as jist-plan/1 JSON (what ``jist plan --out`` writes) and, when the
        plan carries its scene, the scene beside it as PATH-stem.scene.xml. An existing file is
        replaced only once the new one is complete."""
        path = _pathlib.Path(path)
        doc = dict(self.document)
        if self.scene_xml:
            scene = path.with_name(path.stem + ".scene.xml")
            _write_atomic(scene, self.scene_xml)
            doc["scene"] = scene.name
        _write_atomic(path, _json.dumps(doc, indent=1) + "\n")

    def trajectory(self, rate: float = 50.0) -> dict:
        """The path time-parameterised as the executor follows it (its transit timing, within
        the robot's joint velocity and acceleration limits), sampled ``rate`` times a second
        and at its end: a dict in the shape of ROS's trajectory_msgs/JointTrajectory
        (jist-trajectory/1, what ``jist plan --trajectory`` writes): ``joint_names`` and
        ``points``, each with ``positions``, ``velocities``, ``accelerations`` and
        ``time_from_start`` ({"sec", "nanosec"}), plus ``duration`` (s) and the timing used.
        Raises ValueError when the plan is not solved or the rate is outside [1, 1000] Hz."""
        if not self.solved:
            raise ValueError(f"trajectory: the plan is not solved (status {self.status})")
        if isinstance(rate, bool) or not isinstance(rate, (int, float, np.number)):
            raise ValueError(f"rate {rate!r}: must be a number of samples per second")
        d = self.document
        req = _request(d["robot"], d["gripper"], d["scene_name"], d["seed"], d.get("arm"),
                       d["task"], flange=d.get("flange"), time=1.0)
        return _json.loads(_core.plan_trajectory(_json.dumps(req), self.path.tolist(),
                                                 float(rate)))

    def save_trajectory(self, path, rate: float = 50.0) -> None:
        """Writes trajectory(rate) as JSON (replacing an existing file only once complete)."""
        _write_atomic(_pathlib.Path(path), _json.dumps(self.trajectory(rate), indent=1) + "\n")


def _write_atomic(path: _pathlib.Path, text: str) -> None:
    fd, tmp = _tempfile.mkstemp(dir=path.parent or ".", prefix=path.name, suffix=".partial")
    try:
        with _os.fdopen(fd, "w") as f:
            f.write(text)
        umask = _os.umask(0)
        _os.umask(umask)
        _os.chmod(tmp, 0o666 & ~umask)  # as open() would create it, not mkstemp's 0600
        _os.replace(tmp, path)
    except BaseException:
        _os.unlink(tmp)
        raise


def load_plan(path) -> PlanResult:
    """Reads a jist-plan/1 file (from ``jist plan`` or PlanResult.save); ValueError names the
    file and the field of a malformed one."""
    path = _pathlib.Path(path)
    doc = _json.loads(_core.read_plan(str(path)))
    scene = path.parent / doc.get("scene", "")
    xml = scene.read_text() if doc.get("scene") and scene.is_file() else ""
    return PlanResult._from(doc, scene_xml=xml)


def plan(robot: str, gripper: str, scene: str, task: str = "pick", seed: int = 1,
         planner: str = "jist", time: Optional[float] = None, iterations: Optional[int] = None,
         settings: Optional[dict] = None, first_solution: bool = False,
         arm: Optional[str] = None, objects: Optional[int] = None,
         clearance: Optional[float] = None, paper_goal_test: bool = False,
         cache_dir: Optional[str] = None, progress: Optional[Progress] = None,
         flange: Optional[str] = None) -> PlanResult:
    """Plans a pick (to a pre-grasp) or a place (to a pre-placement, the object held) in the
    composed scene, as ``jist plan`` does with the same arguments.

    planner: "jist", "grasp-rrt", "ik-birrt", "rrtstar" or "chomp".
    time: planning seconds (anytime planners use all of it); iterations: an iteration cap
        (deterministic); neither: 10 s.
    settings: planner settings {name: value}, as ``--set name=value``.
    first_solution: stop at the first solution instead of improving it.
    objects, clearance: clutter count and gap around the target (m); None: the scene's.
    paper_goal_test: the paper's goal test (without the collision-free approach and lift).
    progress: called with {"stage", "elapsed", "iterations"} while it runs.
    flange: an imported robot's flange site or body, as for compose_xml().
    """
    req = _request(robot, gripper, scene, seed, arm, task, objects, clearance, planner=planner,
                   settings=settings or None, first_solution=first_solution,
                   paper_goal_test=paper_goal_test, cache_dir=cache_dir, flange=flange,
                   **_budget(time, iterations))
    doc = _json.loads(_core.plan(_json.dumps(req), _progress(progress)))
    return PlanResult._from(doc["plan"], doc["trial"]["plan"].get("validation"),
                            doc["scene"]["notes"], doc["scene"]["xml"])


@dataclass
class RunResult:
    """A run: a plan executed in MuJoCo physics, with the verdict.

    success: the plan was solved and the pick (or place) really happened.
    reason: the verdict in words (or why it failed).
    plan: the PlanResult executed.
    figures: every figure of ``jist run --json`` (format jist-trial/1): the request, the plan,
        the execution report (tracking errors, lift, slip, placement errors, clutter pushed,
        phases), the image check and the timings.
    key_frames: PNG files written (frames_dir); video: the MP4 written, if any; replay: the
        HTML replay page written, if any; image_sheet: the image check's contact sheet PNG, if
        any.
    """

    success: bool
    reason: str
    plan: PlanResult
    figures: dict
    key_frames: list = field(default_factory=list)
    video: Optional[str] = None
    replay: Optional[str] = None
    image_sheet: Optional[str] = None

    @property
    def execution(self) -> dict:
        """The physics verdict and its figures (``figures["execution"]``)."""
        return self.figures.get("execution", {})

    @property
    def image_check(self) -> Optional[dict]:
        """The verdict from images alone (``figures["image_check"]``), None when not checked:
        verdict ("success", "failure", "not_visible"), success, agrees (with the physics
        verdict), reason, and the evidence: pixel counts, centroids and heights per camera
        image, the rise (pick) or the placement error, tilt and gripper distance (place), and
        which clutter the cameras saw move."""
        return self.figures.get("image_check")


def _run(req: dict, plan_path: str, progress):
    doc = _json.loads(_core.run(_json.dumps(req), plan_path, _progress(progress)))
    trial = doc["trial"]
    plan_result = PlanResult._from(doc["plan"], trial["plan"].get("validation"),
                                   doc["scene"]["notes"], doc["scene"]["xml"])
    return RunResult(success=bool(trial["success"]), reason=trial["summary"], plan=plan_result,
                     figures=trial, key_frames=list(doc["key_frames"]),
                     video=req.get("video") or None, replay=req.get("replay") or None,
                     image_sheet=req.get("image_sheet") or None)


def run(robot: str, gripper: str, scene: str, task: str = "pick", seed: int = 1,
        planner: str = "jist", time: Optional[float] = None, iterations: Optional[int] = None,
        settings: Optional[dict] = None, first_solution: bool = False,
        arm: Optional[str] = None, objects: Optional[int] = None,
        clearance: Optional[float] = None, video: Optional[str] = None,
        frames_dir: Optional[str] = None, size: Sequence[int] = (640, 480),
        cache_dir: Optional[str] = None, progress: Optional[Progress] = None,
        flange: Optional[str] = None, replay: Optional[str] = None, image_check: bool = True,
        image_sheet: Optional[str] = None) -> RunResult:
    """Plans (as plan()) and executes in MuJoCo physics, as ``jist run``: approach, close, lift
    10 cm and hold (a pick), or lower, release and retreat (a place); the verdict says whether
    the object was really picked or placed. video: an MP4 path; frames_dir: key-frame PNGs;
    replay: an HTML path, one self-contained page that plays the run in 3-D in a browser
    (offline: the motion, the phases, the planned TCP path, the goals, the verdict).
    image_check: also judge from images alone (the scene's views and the wrist camera,
    rendered off-screen after the hold or the rest; RunResult.image_check); image_sheet: a PNG
    contact sheet of those images (RGB, depth, mask).
    flange: an imported robot's flange site or body, as for compose_xml()."""
    req = _request(robot, gripper, scene, seed, arm, task, objects, clearance, planner=planner,
                   settings=settings or None, first_solution=first_solution, cache_dir=cache_dir,
                   flange=flange, video=video, frames_dir=frames_dir, replay=_path(replay),
                   image_check=bool(image_check), image_sheet=_path(image_sheet),
                   width=int(size[0]), height=int(size[1]), **_budget(time, iterations))
    return _run(req, "", progress)


def execute(plan: PlanResult | str | _os.PathLike, objects: Optional[int] = None,
            clearance: Optional[float] = None, video: Optional[str] = None,
            frames_dir: Optional[str] = None, size: Sequence[int] = (640, 480),
            progress: Optional[Progress] = None, replay: Optional[str] = None,
            image_check: bool = True, image_sheet: Optional[str] = None) -> RunResult:
    """Executes a given plan (a PlanResult or a jist-plan/1 file) in MuJoCo physics, as
    ``jist run --plan``: its scene is composed again from the plan's robot, gripper, arm,
    flange, scene, seed and task (objects and clearance as it was planned with). video,
    frames_dir, replay, image_check and image_sheet as for run()."""
    with _tempfile.TemporaryDirectory() as tmp:
        if isinstance(plan, PlanResult):
            path = _pathlib.Path(tmp) / "plan.json"
            path.write_text(_json.dumps(plan.document))
        else:
            path = _pathlib.Path(plan)
        doc = _json.loads(_core.read_plan(str(path)))
        req = _request(doc["robot"], doc["gripper"], doc["scene_name"], doc["seed"], doc["arm"],
                       doc["task"], objects, clearance, planner=doc["planner"],
                       flange=doc.get("flange"), video=video, frames_dir=frames_dir,
                       replay=_path(replay), image_check=bool(image_check),
                       image_sheet=_path(image_sheet), width=int(size[0]), height=int(size[1]),
                       time=1.0)
        return _run(req, str(path), progress)


def bench(suite: str, planners: Sequence[str] = ("jist",), trials: int = 5,
          time: Optional[float] = None, out: Optional[str] = None,
          args: Sequence[str] = ()) -> list:
    """Runs ``jist bench`` (the planning benchmark) and returns its records, one dict per
    trial (setup, planner, seed, success and cost at each checkpoint, counters). out: the
    output folder (records.json, CSV, OMPL logs, plots); None: a temporary one. args: further
    ``jist bench`` options, e.g. ["--threads", "2"]. Raises ValueError for bad options."""
    with _tempfile.TemporaryDirectory() as tmp:
        folder = out or str(_pathlib.Path(tmp) / "bench")
        argv = ["jist", "bench", "--suite", suite, "--planners", ",".join(planners),
                "--trials", str(int(trials)), "--out", folder, *map(str, args)]
        if time is not None:
            argv += ["--time", repr(float(time))]
        status = _core.cli(argv, True)
        records = _pathlib.Path(folder) / "records.json"
        if status != 0 or not records.is_file():
            raise RuntimeError(f"jist bench failed with exit status {status}")
        doc = _json.loads(records.read_text())
        return list(doc["records"] if isinstance(doc, dict) else doc)
