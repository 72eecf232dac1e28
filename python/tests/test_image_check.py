"""The image verdict of jist.run / jist.execute: beside the physics verdict, from images alone."""
import json
import struct

import pytest

import jist

PICK = dict(robot="iiwa14", gripper="parallel", scene="table", seed=2)
ITERATIONS = 300


def _png_size(path):
    data = open(path, "rb").read(24)
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return struct.unpack(">II", data[16:24])


def test_a_run_carries_the_image_verdict_and_its_evidence(cache_dir, tmp_path):
    sheet = tmp_path / "sheet.png"
    r = jist.run(**PICK, iterations=ITERATIONS, cache_dir=cache_dir, image_sheet=sheet)
    assert r.success, r.reason
    c = r.image_check
    assert c is not None and c["checked"]
    assert c["verdict"] == "success", c["reason"]
    assert c["agrees"] and c["physics_success"]
    # The rise seen agrees with the physics' lift to a centimetre.
    assert abs(c["rise"] - r.execution["lift"]) < 0.01, c
    assert c["wrist_pixels"] >= 30
    moments = {(e["camera"], e["moment"]) for e in c["cameras"]}
    assert {("wrist", "grasp"), ("wrist", "end"), ("view_main", "start"),
            ("view_main", "end")} <= moments
    assert [o["name"] for o in c["clutter"]] == [o["name"] for o in r.execution["clutter"]]
    # A row of three half-size (320 x 240) images per camera image, 4-pixel gaps.
    assert _png_size(sheet) == (3 * 320 + 16, len(c["cameras"]) * 244 + 4)
    assert r.image_sheet == str(sheet)
    # The figures are those of `jist run --json`.
    assert json.loads(json.dumps(r.figures))["image_check"]["verdict"] == "success"


def test_execute_without_the_image_check_has_none(cache_dir):
    p = jist.plan(**PICK, iterations=ITERATIONS, cache_dir=cache_dir)
    r = jist.execute(p, image_check=False)
    assert r.success, r.reason
    assert r.image_check is None
    assert "image_check" not in r.figures


def test_a_contact_sheet_that_would_replace_a_folder_is_refused(cache_dir, tmp_path):
    folder = tmp_path / "a_folder"
    folder.mkdir()
    with pytest.raises(ValueError, match="image_sheet"):
        jist.run(**PICK, iterations=ITERATIONS, cache_dir=cache_dir, image_sheet=folder)
    assert folder.is_dir()


def test_the_cli_prints_and_writes_the_image_verdict(run_cli, tmp_path):
    out = tmp_path / "run.json"
    r = run_cli("run", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
                "--seed", "2", "--iterations", str(ITERATIONS), "--json", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "image check: success (agrees with the physics verdict)" in r.stdout
    assert json.loads(out.read_text())["image_check"]["agrees"] is True
    # Off, there is none; a contact sheet of a check that does not run is refused.
    r = run_cli("run", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
                "--seed", "2", "--iterations", str(ITERATIONS), "--no-image-check",
                "--json", str(out))
    assert r.returncode == 0 and "image check" not in r.stdout
    assert "image_check" not in json.loads(out.read_text())
    r = run_cli("run", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
                "--iterations", str(ITERATIONS), "--no-image-check",
                "--image-sheet", str(tmp_path / "s.png"))
    assert r.returncode == 2 and "--image-sheet" in r.stderr, r.stderr
