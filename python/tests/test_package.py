"""The Python package against the command line and against MuJoCo itself."""
import json
import os
import signal
import threading
import time

import mujoco
import numpy as np
import pytest

import jist

# A quick, deterministic problem: an iteration cap, no deadline.
PICK = dict(robot="iiwa14", gripper="parallel", scene="table", seed=2)
ITERATIONS = 300


def test_the_package_runs_on_the_mujoco_that_python_imports():
    assert jist.MUJOCO_VERSION == mujoco.mj_versionString()
    assert mujoco.__version__ == "4.2.0"  # the pin of requirements.txt and pyproject.toml


def test_a_python_plan_equals_the_command_line_plan(tmp_path, run_cli, cache_dir):
    p = jist.plan(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    assert p.solved, p.status
    out = tmp_path / "cli.json"
    r = run_cli("plan", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
                "--seed", "2", "--iterations", str(ITERATIONS), "--time", "0", "--out", str(out))
    assert r.returncode == 0, r.stderr
    cli = jist.load_plan(out)
    assert cli.cost == p.cost  # the same search: the same cost to the last digit
    assert cli.joint_names == p.joint_names
    np.testing.assert_array_equal(cli.path, p.path)
    # Goal poses pass through a rotation matrix when a file is read: equal to 1e-15.
    np.testing.assert_allclose(cli.goals, p.goals, rtol=0, atol=1e-15)
    assert cli.counters["iterations"] == p.counters["iterations"]


def test_the_trajectory_is_the_command_lines_and_starts_and_ends_on_the_path(
        tmp_path, run_cli, cache_dir):
    p = jist.plan(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    assert p.solved, p.status
    traj = tmp_path / "traj.json"
    r = run_cli("plan", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
                "--seed", "2", "--iterations", str(ITERATIONS), "--time", "0",
                "--out", str(tmp_path / "cli.json"), "--trajectory", str(traj),
                "--trajectory-rate", "100")
    assert r.returncode == 0, r.stderr
    mine = p.trajectory(rate=100)
    assert mine == json.loads(traj.read_text())
    assert mine["format"] == "jist-trajectory/1"
    assert mine["joint_names"] == p.joint_names
    points = mine["points"]
    np.testing.assert_allclose(points[0]["positions"], p.path[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(points[-1]["positions"], p.path[-1], rtol=0, atol=1e-12)
    times = [t["time_from_start"]["sec"] + 1e-9 * t["time_from_start"]["nanosec"] for t in points]
    assert times[0] == 0 and all(b > a for a, b in zip(times, times[1:]))
    assert times[-1] == pytest.approx(mine["duration"], abs=1e-9)
    p.save_trajectory(tmp_path / "saved.json", rate=100)
    assert json.loads((tmp_path / "saved.json").read_text()) == mine
    with pytest.raises(ValueError, match="rate"):
        p.trajectory(rate=0)


@pytest.mark.parametrize("camera", ["view_main", "view_side", "wrist"])
def test_render_gives_depth_and_segmentation_that_agree_with_the_model(camera):
    images = jist.render("iiwa14", "parallel", "table", seed=1, camera=camera, width=320,
                         height=240, depth=True, segmentation=True)
    assert images["rgb"].shape == (240, 320, 3) and images["rgb"].dtype == np.uint8
    depth, seg = images["depth"], images["segmentation"]
    assert depth.shape == seg.shape == (240, 320)
    model = jist.compose("iiwa14", "parallel", "table", seed=1)
    assert seg.min() >= -1 and seg.max() < model.ngeom
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("start").id)
    mujoco.mj_forward(model, data)
    cam = model.camera(camera).id
    eye, axis = data.cam_xpos[cam], -data.cam_xmat[cam].reshape(3, 3)[:, 2]
    # Every pixel of a geom lies within that geom's bounding sphere, along the view axis.
    seen = [g for g in np.unique(seg) if g >= 0]
    assert len(seen) >= 3
    for g in seen:
        z = depth[seg == g]
        centre = np.dot(data.geom_xpos[g] - eye, axis)
        radius = model.geom_rbound[g]
        if radius > 0:  # planes have none
            assert np.all(z > centre - radius - 1e-3) and np.all(z < centre + radius + 1e-3), g
    assert np.isfinite(depth[seg >= 0]).all()
    with pytest.raises(ValueError, match="camera 'nope' is not in the model"):
        jist.render("iiwa14", "parallel", "table", camera="nope")


def test_the_composed_model_puts_the_tcp_where_jist_kinematics_does(cache_dir):
    p = jist.plan(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    model = jist.compose(PICK["robot"], PICK["gripper"], PICK["scene"], seed=PICK["seed"])
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("start").id)
    for q in (p.path[0], p.path[len(p.path) // 2], p.path[-1]):
        for name, value in zip(p.joint_names, q):
            data.qpos[model.joint(name).qposadr[0]] = value
        mujoco.mj_forward(model, data)
        pose = jist.tcp_pose(PICK["robot"], PICK["gripper"], q, PICK["scene"], PICK["seed"])
        np.testing.assert_allclose(data.site("tcp").xpos, pose[:3], atol=1e-9)
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, data.site("tcp").xmat)
        assert abs(abs(np.dot(quat, pose[3:])) - 1) < 1e-9
    # The plan ends at its goal: the pre-grasp pose the goal set lists.
    np.testing.assert_allclose(data.site("tcp").xpos, p.goals[p.goal_index][:3], atol=0.01)


def test_the_start_keyframe_is_the_composed_start_state():
    model = jist.compose("iiwa14", "vacuum", "shelf", seed=3)
    assert model.key("start").qpos.shape == (model.nq,)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("start").id)
    mujoco.mj_forward(model, data)
    assert data.body("target").xpos[2] > 0  # the target stands in the scene
    assert "<mujoco" in jist.compose_xml("iiwa14", "vacuum", "shelf", seed=3)


@pytest.mark.parametrize("call, words", [
    (lambda: jist.plan("no_such_robot", "reflex", "table", iterations=10), "no_such_robot"),
    (lambda: jist.plan("iiwa14", "no_such_gripper", "table", iterations=10), "no_such_gripper"),
    (lambda: jist.plan("iiwa14", "reflex", "no_such_scene", iterations=10), "no_such_scene"),
    (lambda: jist.plan("iiwa14", "reflex", "table", planner="nope", iterations=10), "nope"),
    (lambda: jist.plan("iiwa14", "reflex", "table", task="juggle", iterations=10), "juggle"),
    (lambda: jist.plan("iiwa14", "reflex", "table", seed=-1, iterations=10), "seed"),
    (lambda: jist.plan("iiwa14", "reflex", "table", time=-1), "time"),
    (lambda: jist.plan("iiwa14", "reflex", "table", time=float("nan")), "time"),
    (lambda: jist.plan("iiwa14", "reflex", "table", objects=-5, iterations=10), "objects"),
    (lambda: jist.plan("iiwa14", "reflex", "table", settings={"kapa": 2}, iterations=10), "kapa"),
    (lambda: jist.compose("iiwa14", "reflex", "table", arm="middle"), "middle"),
    (lambda: jist.load_plan("/nonexistent/plan.json"), "/nonexistent/plan.json"),
    (lambda: jist.bench("no_such_suite", trials=1), "no_such_suite"),
    (lambda: jist.bench("tiny", trials=0), "trials"),
])
def test_bad_input_raises_value_error_with_the_message(call, words):
    with pytest.raises(ValueError, match=words.replace(".", r"\.")):
        call()


def test_the_value_error_is_the_command_line_message(run_cli, tmp_path):
    with pytest.raises(ValueError) as error:
        jist.plan("no_such_robot", "reflex", "table", iterations=10)
    r = run_cli("plan", "--robot", "no_such_robot", "--iterations", "10",
                "--out", str(tmp_path / "x.json"))
    assert r.returncode == 2
    assert r.stderr.strip() == f"jist: error: {error.value}"


def test_ctrl_c_cancels_a_plan_within_a_second(cache_dir):
    sent = []

    def progress(p):
        if p["stage"] == "planning" and p["iterations"] > 0 and not sent:
            sent.append(time.monotonic())
            os.kill(os.getpid(), signal.SIGINT)

    # A process started in the background inherits SIGINT ignored; Ctrl-C is Python's default.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with pytest.raises(KeyboardInterrupt):
            jist.plan("iiwa14", "reflex", "shelf", seed=1, time=600, cache_dir=cache_dir,
                      progress=progress)
    finally:
        signal.signal(signal.SIGINT, previous)
    assert sent, "the plan never reported planning progress"
    assert time.monotonic() - sent[0] < 1.0


def test_progress_reports_the_stages_and_iterations(cache_dir):
    seen = []
    jist.plan("iiwa14", "reflex", "shelf", seed=1, time=0.5, cache_dir=cache_dir,
              progress=seen.append)
    assert {p["stage"] for p in seen} >= {"planning"}
    assert max(p["iterations"] for p in seen) > 0


def test_the_gil_is_released_while_planning(cache_dir):
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    jist.plan("iiwa14", "reflex", "shelf", seed=1, time=0.5, cache_dir=cache_dir)
    stop.set()
    t.join()
    assert len(ticks) > 50  # the other thread ran during the 0.5 s of planning


def test_a_run_gives_the_verdict_and_figures_of_jist_run_json(tmp_path, run_cli, cache_dir):
    r = jist.run(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    out = tmp_path / "run.json"
    cli = run_cli("run", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
                  "--seed", "2", "--iterations", str(ITERATIONS), "--time", "0",
                  "--json", str(out))
    assert cli.returncode == (0 if r.success else 1), cli.stderr
    doc = json.loads(out.read_text())
    assert r.success == doc["success"]
    assert r.reason == doc["summary"]
    assert r.figures["execution"] == doc["execution"]
    assert r.figures["plan"]["cost"] == doc["plan"]["cost"]
    assert r.success, r.reason


def test_a_saved_plan_loads_and_executes(tmp_path, cache_dir):
    p = jist.plan(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    path = tmp_path / "pick.json"
    p.save(path)
    assert (tmp_path / "pick.scene.xml").is_file()
    loaded = jist.load_plan(path)
    np.testing.assert_array_equal(loaded.path, p.path)
    assert loaded.cost == p.cost
    mujoco.MjModel.from_xml_path(str(tmp_path / "pick.scene.xml"))  # plain MuJoCo loads it
    r = jist.execute(path)
    assert r.success, r.reason
    assert r.plan.cost == p.cost


def test_a_plan_of_another_scene_is_refused(tmp_path, cache_dir):
    p = jist.plan(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    doc = dict(p.document)
    doc["seed"] = 3
    path = tmp_path / "other.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match="goals"):
        jist.execute(path)


def test_help_documents_the_api():
    for f in (jist.compose, jist.compose_xml, jist.plan, jist.run, jist.execute, jist.bench,
              jist.load_plan, jist.tcp_pose):
        assert f.__doc__ and len(f.__doc__) > 80, f.__name__


def test_bench_returns_the_records_of_jist_bench(tmp_path, cache_dir):
    out = tmp_path / "bench"
    records = jist.bench("tiny", planners=["jist"], trials=1, out=str(out),
                         args=["--no-plots", "--quiet", "--cache-dir", cache_dir])
    assert len(records) == 2  # the tiny suite's two setups, one trial each
    assert {r["planner"] for r in records} == {"jist"}
    assert all(r["iterations"] > 0 for r in records)
    on_disk = json.loads((out / "records.json").read_text())["records"]
    assert [r["cost"] for r in on_disk] == [r["cost"] for r in records]


def test_compose_hands_over_the_model_jist_compiled():
    model = jist.compose("iiwa14", "reflex", "table", seed=1)
    again = mujoco.MjModel.from_xml_string(jist.compose_xml("iiwa14", "reflex", "table", seed=1))
    assert (model.nq, model.ngeom, model.nbody) == (again.nq, again.ngeom, again.nbody)
    np.testing.assert_array_equal(model.key("start").qpos, again.key("start").qpos)
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data)  # a working model of the running libmujoco


def test_jist_run_executes_a_plan_saved_by_jist_plan(tmp_path, run_cli):
    plan = tmp_path / "pick.json"
    r = run_cli("plan", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
                "--seed", "2", "--iterations", str(ITERATIONS), "--time", "0", "--out", str(plan))
    assert r.returncode == 0, r.stderr
    out = tmp_path / "run.json"
    r = run_cli("run", "--plan", str(plan), "--json", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    doc = json.loads(out.read_text())
    assert doc["success"]
    assert doc["plan"]["cost"] == jist.load_plan(plan).cost
    assert doc["timings"]["scene"] > 0 and doc["timings"]["total"] >= doc["timings"]["scene"]
    assert oct(plan.stat().st_mode & 0o777) == oct(0o666 & ~_umask())


def test_a_saved_plan_file_is_readable_by_others(tmp_path, cache_dir):
    p = jist.plan(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    p.save(tmp_path / "pick.json")
    assert oct((tmp_path / "pick.json").stat().st_mode & 0o777) == oct(0o666 & ~_umask())


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_the_command_prints_its_version_and_mujoco(jist_command):
    import subprocess
    r = subprocess.run([jist_command, "--version"], capture_output=True, text=True)
    assert r.returncode == 0
    assert r.stdout.strip() == f"jist {jist.__version__} (MuJoCo {mujoco.mj_versionString()})"


@pytest.mark.parametrize("args", [["plan", "--no-such-flag"], ["run", "--seed", "abc"],
                                  ["no-such-command"], []])
def test_command_line_errors_exit_2(jist_command, args):
    import subprocess
    r = subprocess.run([jist_command, *args], capture_output=True, text=True)
    assert r.returncode == 2, (args, r.returncode, r.stderr)


@pytest.mark.parametrize("args, words", [
    (["--seed", "-1"], ["--seed", "-1", "0 .. 18446744073709551615"]),
    (["--seed", "18446744073709551616"], ["--seed", "18446744073709551616"]),
    (["--seed", "1.5"], ["--seed", "1.5"]),
    (["--objects", "-5"], ["--objects: '-5'", "0 .. 64"]),
    (["--objects", "100000"], ["--objects: '100000'", "0 .. 64"]),
    (["--objects", "-1"], ["--objects: '-1'", "leave --objects out for the scene's own"]),
    (["--clearance", "nan"], ["--clearance: 'nan'", "0 .. 0.5"]),
    (["--clearance", "-0.5"], ["--clearance: '-0.5'", "0 .. 0.5"]),
    (["--clearance", "-1"], ["--clearance: '-1'", "leave --clearance out for the scene's own"]),
])
def test_scene_values_out_of_range_exit_2_naming_them(run_cli, tmp_path, args, words):
    out = tmp_path / "never.json"
    r = run_cli("plan", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
                "--iterations", "10", "--out", str(out), *args)
    assert r.returncode == 2, r.stdout + r.stderr
    for w in words:
        assert w in r.stderr, r.stderr
    assert not out.exists()
