"""A URDF robot description package used as it is, by path: COLLADA visuals converted per
material (the arm renders in its colours), a non-convex collision mesh decomposed into convex
parts, and `jist run` on the table planning with JIST, executing and picking the target."""
import json

import mujoco
import pytest

import jist

import urdf_package


@pytest.fixture(scope="module")
def urdf(tmp_path_factory):
    return str(urdf_package.write(tmp_path_factory.mktemp("description")))


def test_the_urdf_composes_with_its_meshes_converted_and_decomposed(urdf):
    model = jist.compose(urdf, "parallel", "table", seed=1)
    assert isinstance(model, mujoco.MjModel)
    upper = model.body("ur5e_like_upper_arm_link").id
    visual = [g for g in range(model.ngeom) if model.geom_bodyid[g] == upper
              and model.geom_contype[g] == 0 and model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    collision = [g for g in range(model.ngeom) if model.geom_bodyid[g] == upper
                 and model.geom_contype[g] != 0]
    # Two materials in the COLLADA file: two visual geoms in their colours.
    assert len(visual) == 2
    colours = {tuple(round(float(c), 3) for c in model.geom_rgba[g]) for g in visual}
    assert colours == {(0.7, 0.7, 0.72, 1.0), (0.2, 0.5, 0.8, 1.0)}
    # The L-shaped collision mesh is convex parts, not its hull.
    assert len(collision) >= 2
    assert all(model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH for g in collision)


def test_jist_run_picks_with_the_urdf_arm_and_renders_it(urdf, tmp_path, run_cli):
    out, frame = tmp_path / "run.json", tmp_path / "frames"
    result = run_cli("run", "--robot", urdf, "--gripper", "parallel", "--scene", "table",
                     "--seed", "1", "--time", "5", "--roadmap-vertices", "5000",
                     "--json", str(out), "--frames", str(frame))
    assert result.returncode == 0, result.stdout + result.stderr
    report = json.loads(out.read_text())
    assert report["request"]["planner"] == "jist"
    assert report["plan"]["status"] == "solved"
    assert report["success"], report["summary"]
    assert any("convex part" in n and "upper_arm.stl" in n for n in report["notes"]), report["notes"]
    assert any("visual mesh" in n and "base_link.dae" in n for n in report["notes"])
    pngs = sorted(frame.glob("*.png"))
    assert pngs, "no frame written"
