"""The bad-input corpus: inputs a user can hand the `jist` program that are wrong, each with the
exit code and the words its message must contain.

A case runs `jist ARGS` in a fresh folder `{d}` holding its `files`. It passes when the program
exits with `code` (2 for bad input) within the runner's time limit, stderr contains every phrase
of `expect`, every file of `keep` is byte for byte what it was, and no file of `absent` exists.
`{repo}` is the source tree. A tuple in `expect` asks for any one of its phrases. Bases of the
edited inputs are the project's own files.
"""

import copy
import json
import pathlib
import re
from dataclasses import dataclass, field

REPO = pathlib.Path(__file__).resolve().parents[2]


@dataclass
class Case:
    name: str
    args: list
    expect: list
    files: dict = field(default_factory=dict)
    code: int = 2
    keep: list = field(default_factory=list)
    absent: list = field(default_factory=list)


def _text(path):
    return (REPO / path).read_text()


def _scene_json(base):
    return json.loads(_text(f"scenes/{base}.json"))


def scene_case(name, edit, expect, base="table", robot="iiwa14", raw=None):
    """`jist scene` on a copy of scenes/BASE.json with `edit(doc)` applied (or the text `raw`)."""
    doc = _scene_json(base)
    if raw is None:
        doc = copy.deepcopy(doc)
        edit(doc)
        text = json.dumps(doc, indent=1)
    else:
        text = raw
    files = {"s.json": text, f"{base}.xml": _text(f"scenes/{base}.xml")}
    return Case(f"scene/{name}",
                ["scene", "--robot", robot, "--gripper", "parallel", "--scene", "{d}/s.json",
                 "--out", "{d}/out.xml"],
                expect, files, absent=["out.xml"])


def _set(path, value):
    def edit(doc):
        node = doc
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
    return edit


def _delete(path):
    def edit(doc):
        node = doc
        for key in path[:-1]:
            node = node[key]
        del node[path[-1]]
    return edit


def _scene_cases():
    s = scene_case
    cases = [
        s("not-json", None, ["is not valid JSON"], raw="{\"format\": "),
        s("empty-file", None, ["is not valid JSON"], raw=""),
        s("array-document", None, ["must be a JSON object"], raw="[1, 2]"),
        s("deep-nesting", None, ["nests arrays and objects more than 64 deep"],
          raw="[" * 200000 + "]" * 200000),
        s("deep-objects", None, ["nests arrays and objects more than 64 deep"],
          raw='{"a":' * 100 + "1" + "}" * 100),
        s("format-missing", _delete(["format"]), ["format is missing"]),
        s("format-other", _set(["format"], "jist-scene/2"), ["reads \"jist-scene/1\""]),
        s("format-number", _set(["format"], 1), ["format must be a string, got 1"]),
        s("mjcf-missing-file", _set(["mjcf"], "nowhere.xml"), ["mjcf names", "does not exist"]),
        s("mjcf-number", _set(["mjcf"], 7), ["mjcf must be a string, got 7"]),
        s("unknown-top-field", _set(["plaice"], {}),
          ["plaice is not a field of a scene (did you mean 'place'?)"]),
        s("misspelt-camera", _set(["camra"], {}), ["camra is not a field of a scene (did you mean 'camera'?)"]),
        s("surfaces-empty", _set(["surfaces"], {}), ["surfaces must be a non-empty object"]),
        s("surfaces-array", _set(["surfaces"], [1]), ["surfaces must be a non-empty object"]),
        s("surface-z-string", _set(["surfaces", "table_top", "z"], "high"),
          ["surfaces.table_top.z must be a finite number, got \"high\""]),
        s("surface-z-huge", _set(["surfaces", "table_top", "z"], 1e6),
          ["surfaces.table_top.z is 1e+06; it must be in -100 .. 100 m"]),
        s("surface-z-1e999", None, ["is not valid JSON"],
          raw=_text("scenes/table.json").replace('"z": 0.75', '"z": 1e999')),
        s("surface-half-size-negative", _set(["surfaces", "table_top", "half_size"], [-0.3, 0.5]),
          ["surfaces.table_top.half_size must be positive"]),
        s("surface-half-size-1e300", _set(["surfaces", "table_top", "half_size"], [1e300, 0.5]),
          ["surfaces.table_top.half_size has 1e+300", "within +-100 m"]),
        s("surface-max-height-zero", _set(["surfaces", "table_top", "max_height"], 0),
          ["surfaces.table_top.max_height is 0; it must be in (0, 100] m"]),
        s("surface-unknown-field", _set(["surfaces", "table_top", "heigth"], 1),
          ["surfaces.table_top.heigth is not a field of surfaces.table_top"]),
        s("target-missing", _delete(["target"]), ["target is missing"]),
        s("target-centre-short", _set(["target", "centre"], [0.1]),
          ["target.centre must be an array of 2 numbers, got [0.1]"]),
        s("target-centre-null", _set(["target", "centre"], [None, 0]),
          ["target.centre must be an array of 2 numbers"]),
        s("target-surface-unknown", _set(["target", "surface"], "table_tp"),
          ["target.surface names surface 'table_tp', which is not defined (did you mean 'table_top'?)"]),
        s("target-yaw-negative", _set(["target", "yaw"], -1), ["target.yaw must be in [0, pi]"]),
        s("target-yaw-misspelt", _set(["target", "yaww"], 0.1),
          ["target.yaww is not a field of target (did you mean 'yaw'?)"]),
        s("target-shapes-empty", _set(["target", "shapes"], []),
          ["target.shapes must be a non-empty array"]),
        s("target-shape-type", _set(["target", "shapes"], [{"type": "sphere", "size": [0.1, 0.1, 0.1]}]),
          ["target.shapes[0].type", "sphere"]),
        s("target-shape-size-zero", _set(["target", "shapes"], [{"type": "box", "size": [0.05, 0, 0.1]}]),
          ["target.shapes[0].size must be positive"]),
        s("target-shape-too-big", _set(["target", "shapes"], [{"type": "box", "size": [3, 0.05, 0.1]}]),
          ["target.shapes[0].size is [3, 0.05, 0.1]; objects measure 5 mm to 2 m"]),
        s("target-shape-too-small", _set(["target", "shapes"], [{"type": "box", "size": [0.001, 0.001, 0.002]}]),
          ["target.shapes[0].size is [0.001, 0.001, 0.002]; objects measure 5 mm to 2 m"]),
        s("target-shape-cylinder-oval", _set(["target", "shapes"], [{"type": "cylinder", "size": [0.05, 0.06, 0.1]}]),
          ["target.shapes[0].size is [0.05, 0.06, 0.1]; a cylinder's size is [diameter, diameter, height]"]),
        s("target-shape-mass-zero", _set(["target", "shapes"], [{"type": "box", "size": [0.05, 0.05, 0.1], "mass": 0}]),
          ["target.shapes[0].mass is 0; it must be in (0, 100] kg"]),
        s("target-shape-mass-huge", _set(["target", "shapes"], [{"type": "box", "size": [0.05, 0.05, 0.1], "mass": 1e9}]),
          ["target.shapes[0].mass is 1e+09; it must be in (0, 100] kg"]),
        s("target-shape-unknown-field", _set(["target", "shapes"], [{"type": "box", "size": [0.05, 0.05, 0.1], "colour": "red"}]),
          ["target.shapes[0].colour is not a field of target.shapes[0]"]),
        s("target-shape-mesh-missing", _set(["target", "shapes"], [{"type": "mesh", "file": "nowhere.obj"}]),
          ["target.shapes[0].file", "nowhere.obj"]),
        s("target-shape-mesh-with-size", _set(["target", "shapes"], [{"type": "mesh", "file": "a.obj", "size": [1, 1, 1]}]),
          ["target.shapes[0].size is for boxes and cylinders"]),
        s("target-shape-box-with-file", _set(["target", "shapes"], [{"type": "box", "file": "a.obj", "size": [0.05, 0.05, 0.1]}]),
          ["target.shapes[0].file is for type \"mesh\""]),
        s("target-shape-scale-negative", _set(["target", "shapes"], [{"type": "mesh", "file": "a.obj", "scale": -1}]),
          ["target.shapes[0].scale is -1; it must be in (0, 10000]"]),
        s("target-shape-taller-than-surface",
          lambda d: (_set(["surfaces", "table_top", "max_height"], 0.2)(d),
                     _set(["target", "shapes"], [{"type": "box", "size": [0.05, 0.05, 0.3]}])(d)),
          ["target.shapes[0] is a", "taller than the 0.2 m that surface 'table_top' holds"]),
        s("clutter-missing", _delete(["clutter"]), ["clutter is missing"]),
        s("clutter-count-fraction", _set(["clutter", "count"], 1.7),
          ["clutter.count 1.7: must be a whole number in 0 .. 64"]),
        s("clutter-count-negative", _set(["clutter", "count"], -1),
          ["clutter.count -1: must be a whole number in 0 .. 64"]),
        s("clutter-count-2e9", _set(["clutter", "count"], 2e9),
          ["clutter.count 2e+09: must be a whole number in 0 .. 64"]),
        s("clutter-count-1e10", _set(["clutter", "count"], 1e10),
          ["clutter.count 1e+10: must be a whole number in 0 .. 64"]),
        s("clutter-count-string", _set(["clutter", "count"], "12"),
          ["clutter.count must be a finite number, got \"12\""]),
        s("clutter-count-misspelt", _set(["clutter", "cuont"], 3),
          ["clutter.cuont is not a field of clutter (did you mean 'count'?)"]),
        s("clutter-clearance-1e6", _set(["clutter", "clearance"], 1e6),
          ["clutter.clearance 1e+06: must be in 0 .. 0.5 m"]),
        s("clutter-clearance-negative", _set(["clutter", "clearance"], -0.01),
          ["clutter.clearance -0.01: must be in 0 .. 0.5 m"]),
        s("clutter-front-zero", _set(["clutter", "front"], [0, 0]),
          ["clutter.front must be a non-zero direction"]),
        s("clutter-corridor-negative", _set(["clutter", "corridor_half_width"], -0.1),
          ["clutter.corridor_half_width is -0.1; it must be in 0 .. 100 m"]),
        s("clutter-corridor-beyond-negative", _set(["clutter", "corridor_beyond"], -1),
          ["clutter.corridor_beyond is -1; it must be in 0 .. 100 m"]),
        s("clutter-yaw-too-big", _set(["clutter", "yaw"], 7),
          ["clutter.yaw is 7; it must be negative (any yaw) or a jitter in [0, pi]"]),
        s("clutter-shapes-object", _set(["clutter", "shapes"], {"type": "box"}),
          ["clutter.shapes must be a non-empty array"]),
        s("place-missing", _delete(["place"]), ["place is missing"]),
        s("place-yaw-not-a-field", _set(["place", "yaw"], 0.2), ["place.yaw is not a field of place"]),
        s("place-half-size-zero", _set(["place", "half_size"], [0, 0.1]), ["place.half_size must be positive"]),
        s("robots-array", _set(["robots"], []), ["robots must be an object of robot id: placement"]),
        s("robot-base-short", _set(["robots", "iiwa14", "base"], [0, 0]),
          ["robots.iiwa14.base must be an array of 3 numbers"]),
        s("robot-base-far", _set(["robots", "iiwa14", "base"], [1e9, 0, 0]),
          ["robots.iiwa14.base has 1e+09"]),
        s("robot-yaw-huge", _set(["robots", "iiwa14", "yaw"], 100),
          ["robots.iiwa14.yaw is 100; it must be in -6.28"]),
        s("robot-pedestal-negative", _set(["robots", "iiwa14", "pedestal_height"], -1),
          ["robots.iiwa14.pedestal_height is -1; it must be in 0 .. 100 m"]),
        s("robot-pedestal-footprint-zero", _set(["robots", "iiwa14", "pedestal_half_size"], [0, 0.1]),
          ["robots.iiwa14.pedestal_half_size must be positive"]),
        s("robot-misspelt-field", _set(["robots", "iiwa14", "bsae"], [0, 0, 0]),
          ["robots.iiwa14.bsae is not a field of robots.iiwa14 (did you mean 'base'?)"]),
        s("robot-start-not-object", _set(["robots", "iiwa14", "start"], [0, 1]),
          ["robots.iiwa14.start must be an object of joint: value"]),
        s("robot-base-inside-table", _set(["robots", "sda10f", "base"], [0, 0, 0]),
          ["the robot is placed inside the environment"], robot="sda10f"),
        s("start-joint-out-of-range", _set(["robots", "iiwa14", "start", "iiwa_joint_1"], 100),
          ["robots.iiwa14.start: joint 'iiwa_joint_1' = 100 is outside its range"], base="shelf"),
        s("start-joint-unknown", _set(["robots", "iiwa14", "start", "iiwa_joint_9"], 0),
          ["robots.iiwa14.start names joint 'iiwa_joint_9', which the composed model does not have"],
          base="shelf"),
        s("start-joint-string", _set(["robots", "iiwa14", "start", "iiwa_joint_1"], "zero"),
          ["robots.iiwa14.start.iiwa_joint_1 must be a finite number, got \"zero\""], base="shelf"),
        s("objects-not-array", _set(["objects"], {}), ["objects must be an array"]),
        s("object-surface-unknown", _set(["objects"], [{"type": "box", "size": [0.05, 0.05, 0.1], "surface": "floor", "position": [0.2, 0.4]}]),
          ["objects[0].surface names unknown surface 'floor'"]),
        s("object-position-missing", _set(["objects"], [{"type": "box", "size": [0.05, 0.05, 0.1], "surface": "table_top"}]),
          ["objects[0].position is missing"]),
        s("object-unknown-field", _set(["objects"], [{"type": "box", "size": [0.05, 0.05, 0.1], "surface": "table_top", "position": [0.2, 0.4], "color": 1}]),
          ["objects[0].color is not a field of objects[0]"]),
        s("object-inside-object", _set(["objects"], [
            {"name": "a", "type": "box", "size": [0.1, 0.1, 0.1], "surface": "table_top", "position": [0.2, 0.4]},
            {"name": "b", "type": "box", "size": [0.1, 0.1, 0.1], "surface": "table_top", "position": [0.22, 0.4]}]),
          ["objects[1] ('b') is placed inside object 'a'"]),
        s("object-mass-negative", _set(["objects"], [{"type": "box", "size": [0.05, 0.05, 0.1], "surface": "table_top", "position": [0.2, 0.4], "mass": -2}]),
          ["objects[0].mass is -2; it must be in (0, 100] kg"]),
        s("camera-distance-negative", _set(["camera", "distance"], -2.6),
          ["camera.distance is -2.6; it must be in (0, 100] m"]),
        s("camera-elevation-90", _set(["camera", "elevation"], 90),
          ["camera.elevation is 90; it must be within (-90, 90) degrees"]),
        s("camera-azimuth-huge", _set(["camera", "azimuth"], 1e5),
          ["camera.azimuth is 100000; it must be in -360 .. 360 degrees"]),
        s("camera-field-missing", _delete(["camera", "lookat"]), ["camera.lookat is missing"]),
        s("camera-misspelt", _set(["camera", "distnce"], 2),
          ["camera.distnce is not a field of camera (did you mean 'distance'?)"]),
        s("views-empty", _set(["views"], []), ["views must be a non-empty array of views"]),
        s("view-name-wrist", _set(["views"], [{"name": "wrist", "lookat": [0, 0, 1], "distance": 1, "azimuth": 0, "elevation": -10}]),
          ["views[0].name 'wrist' must be letters, digits and _"]),
        s("view-name-taken", _set(["views"], [{"name": "a", "lookat": [0, 0, 1], "distance": 1, "azimuth": 0, "elevation": -10}] * 2),
          ["views[1].name 'a' is taken"]),
        s("view-unknown-field", _set(["views"], [{"name": "a", "lookat": [0, 0, 1], "distance": 1, "azimuth": 0, "elevation": -10, "fov": 45}]),
          ["views[0].fov is not a field of views[0]"]),
        s("title-number", _set(["title"], 3), ["title must be a string, got 3"]),
        s("long-unknown-key", _set(["k" * 5000], 1), ["kkkkkkkk...", "is not a field of a scene"]),
    ]
    return cases


def _cli_cases():
    cases = []
    plan = ["plan", "--out", "{d}/p.json"]
    whole = {
        "--seed": ("plan", "expected a whole number in 0 .. 18446744073709551615"),
        "--iterations": ("plan", "expected a whole number in 0 .. 18446744073709551615"),
        "--objects": ("plan", "expected a whole number in 0 .. 64 clutter objects"),
    }
    for option, (command, words) in whole.items():
        for value in ["-1", "1.5", "abc", "1e3", "18446744073709551616", "", "0x10"]:
            if option == "--objects" and value == "-1":
                words_here = words + " (leave --objects out for the scene's own)"
            else:
                words_here = words
            cases.append(Case(f"cli/plan{option}={value or 'empty'}", plan + [option, value],
                              [option, f"'{value}'", words_here], absent=["p.json"]))
    for value in ["65", "100000"]:
        cases.append(Case(f"cli/plan--objects={value}", plan + ["--objects", value],
                          ["--objects", f"'{value}'", "0 .. 64"], absent=["p.json"]))
    for value in ["-1", "nan", "1e6", "0.51", "abc", "inf"]:
        cases.append(Case(f"cli/plan--clearance={value}", plan + ["--clearance", value],
                          ["--clearance", f"'{value}'", "expected a gap in 0 .. 0.5 m"],
                          absent=["p.json"]))
    for value in ["-1", "nan", "0", "-inf"]:
        cases.append(Case(f"cli/plan--time={value}", plan + ["--time", value],
                          [f"--time {value}", "give a positive time or --iterations"],
                          absent=["p.json"]))
    for value in ["abc", "1s"]:
        cases.append(Case(f"cli/plan--time={value}", plan + ["--time", value],
                          ["--time", value], absent=["p.json"]))
    for value in ["1", "-5", "99", "1000001", "2000000000"]:
        cases.append(Case(f"cli/plan--roadmap-vertices={value}", plan + ["--roadmap-vertices", value],
                          [f"roadmap_vertices {value}: must be in 100 .. 1000000"], absent=["p.json"]))
    for value in ["5", "2000000000"]:
        cases.append(Case(f"cli/bench--roadmap-vertices={value}",
                          ["bench", "--suite", "tiny", "--roadmap-vertices", value, "--out", "{d}/o"],
                          [f"--roadmap-vertices {value}: expected 10 .. 1000000"], absent=["o"]))
    names = [
        ("--robot", "foo", "unknown robot 'foo'; valid ids: baxter, iiwa14, sda10f"),
        ("--gripper", "foo", "unknown gripper 'foo'; valid ids: parallel, reflex, vacuum"),
        ("--scene", "kitchen", "unknown scene 'kitchen'; valid scenes: shelf, table"),
        ("--scene", "family:nope", "unknown scene family 'nope'; valid families: bookshelf"),
        ("--scene", "{d}/none.json", "cannot read it"),
        ("--robot", "{d}/none.xml", "is not a readable file"),
        ("--gripper", "{d}/none.xml", "is not a readable file"),
        ("--task", "fly", "unknown task 'fly'; valid tasks: pick, place"),
        ("--planner", "foo", "unknown planner 'foo'; valid planners: jist"),
        ("--arm", "left", "robot 'iiwa14' has no arm 'left'; valid arms: arm"),
        ("--set", "kapa=3", "jist has no setting 'kapa'"),
        ("--set", "kappa", "kappa"),
        ("--set", "kappa=abc", "kappa"),
        ("--set", "kappa=-1", "kappa"),
    ]
    for option, value, words in names:
        cases.append(Case(f"cli/plan{option}={value.replace('{d}/', '')}", plan + [option, value],
                          [words], absent=["p.json"]))
    cases += [
        Case("cli/unknown-option", plan + ["--speed", "3"], ["--speed"]),
        Case("cli/unknown-command", ["fly"], ["unknown command 'fly'; the commands: demo"]),
        Case("cli/misspelt-command", ["pln", "--out", "{d}/p.json"],
             ["unknown command 'pln' (did you mean 'plan'?)"]),
        Case("cli/missing-value", ["plan", "--seed"], ["--seed"]),
        Case("cli/plan-without-out", ["plan"], ["--out is required"]),
        Case("cli/plan-out-folder-missing", ["plan", "--out", "{d}/no/such/p.json"],
             ["--out: cannot write", "no/such/p.json", "its folder does not exist"]),
        # A cache folder that cannot be made only costs time: the run goes on, with a warning.
        Case("cli/plan-cache-dir-unwritable",
             ["plan", "--robot", "iiwa14", "--gripper", "parallel", "--iterations", "300",
              "--roadmap-vertices", "100", "--cache-dir", "/proc/jist-cache", "--out", "{d}/p.json"],
             ["jist: warning: the roadmap is not cached", "it is built again next time"], code=0),
        Case("cli/plan-out-is-folder", ["plan", "--out", "{d}"], ["--out"]),
        Case("cli/plan-out-trailing-slash", ["plan", "--out", "{d}/"],
             ["--out: cannot write '{d}/' (it is a folder)"], absent=[".scene.xml"]),
        Case("cli/plan-out-beside-a-users-scene-xml", ["plan", "--out", "{d}/notes.json"],
             ["'{d}/notes.scene.xml', where the plan's scene goes, exists and was not written by jist"],
             {"notes.scene.xml": "<mine/>\n"}, keep=["notes.scene.xml"], absent=["notes.json"]),
        # Not solved in one iteration: exit 1, and the earlier plan stays.
        Case("cli/plan-unsolved-keeps-the-earlier-plan",
             ["plan", "--robot", "iiwa14", "--gripper", "parallel", "--planner", "grasp-rrt",
              "--iterations", "1", "--out", "{d}/p.json"],
             [], {"p.json": "an earlier plan\n", "p.scene.xml": "<!-- composed by jist -->\n"},
             code=1, keep=["p.json", "p.scene.xml"]),
        Case("cli/scene-out-folder-missing",
             ["scene", "--robot", "iiwa14", "--gripper", "parallel", "--out", "{d}/no/x.xml"],
             ["--out: cannot write"]),
        Case("cli/model-out-folder-missing",
             ["model", "--robot", "iiwa14", "--gripper", "parallel", "--out", "{d}/no/m.xml"],
             ["--out"]),
        Case("cli/run-image-sheet-folder-missing",
             ["run", "--robot", "iiwa14", "--gripper", "parallel", "--scene", "table",
              "--image-sheet", "{d}/no/a.png"],
             ["--image-sheet: cannot write", "its folder does not exist"]),
        Case("cli/render-width-zero", ["render", "--width", "0", "--out", "{d}/a.png"], ["--width"]),
        Case("cli/render-width-huge", ["render", "--width", "100000", "--out", "{d}/a.png"],
             ["--width"]),
        Case("cli/bench-trials-zero", ["bench", "--trials", "0", "--out", "{d}/b"],
             ["--trials 0: expected 1 .. 1000000"]),
        Case("cli/bench-trials-negative", ["bench", "--trials", "-1", "--out", "{d}/b"],
             ["--trials -1: expected 1 .. 1000000"]),
        Case("cli/bench-shard-bad", ["bench", "--shard", "3/2", "--out", "{d}/b"],
             ["--shard '3/2': expected I/N with 0 <= I < N"]),
        Case("cli/bench-shard-text", ["bench", "--shard", "x", "--out", "{d}/b"],
             ["--shard 'x'"]),
        Case("cli/bench-suite-unknown", ["bench", "--suite", "huge", "--out", "{d}/b"],
             ["huge"]),
        Case("cli/bench-iterations-negative", ["bench", "--iterations", "-1", "--out", "{d}/b"],
             ["--iterations -1: expected >= 0"]),
        Case("cli/bench-set-unknown-planner", ["bench", "--suite", "tiny", "--set", "foo.kappa=3", "--out", "{d}/b"],
             ["foo"]),
        Case("cli/bench-merge-nothing", ["bench-merge", "{d}/none", "--out", "{d}/m"],
             ["none"]),
        Case("cli/urdf2mjcf-missing", ["urdf2mjcf", "{d}/none.urdf", "--out", "{d}/r.xml"],
             ["none.urdf"]),
        Case("cli/run-plan-missing", ["run", "--plan", "{d}/none.json"], ["none.json"]),
    ]
    return cases


_ARM_URDF = """<?xml version="1.0"?>
<robot name="testarm">
  <link name="base">
    <inertial><mass value="3"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="1.5"/>
  </joint>
  <link name="l1">
    <inertial><mass value="2"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><box size="0.1 0.12 0.3"/></geometry></collision>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="tool"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="50" velocity="1"/>
  </joint>
  <link name="tool">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>
  </link>
</robot>
"""


def _chain_urdf(n):
    """A serial chain of n links: far more than any robot, and deeper than MJCF nests."""
    inertial = ('<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" '
                'iyz="0" izz="0.01"/></inertial>')
    links = "".join(f'<link name="l{i}">{inertial}</link>' for i in range(n))
    joints = "".join(
        f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
        f'<origin xyz="0 0 0.01"/><axis xyz="0 0 1"/>'
        f'<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>' for i in range(1, n))
    return f'<robot name="chain">{links}{joints}</robot>'


def _urdf_cases():
    def u(name, text, expect):
        return Case(f"urdf/{name}", ["urdf2mjcf", "{d}/r.urdf", "--out", "{d}/r.xml"], expect,
                    {"r.urdf": text}, absent=["r.xml"])
    a = _ARM_URDF
    return [
        u("not-xml", "<robot name=\"x\"><link name=\"a\"></robot>", ["not XML"]),
        u("empty", "", ["not XML"]),
        u("sdf-root", "<sdf version=\"1.6\"/>", ["the root element is <sdf>, not <robot>"]),
        u("missing-parent", a.replace('<parent link="l1"/>', ""), ["<joint name=\"j2\"> has no <parent link=...>"]),
        u("unknown-child", a.replace('<child link="tool"/>', '<child link="t9"/>'),
          ["joint 'j2' names child link 't9', which does not exist"]),
        u("no-limit", a.replace('<limit lower="-1" upper="1" effort="50" velocity="1"/>', ""),
          ["<joint name=\"j2\"> is revolute but has no <limit"]),
        u("empty-range", a.replace('lower="-1" upper="1"', 'lower="1" upper="-1"'), ["lower must be below upper"]),
        u("floating", a.replace('name="j2" type="revolute"', 'name="j2" type="floating"'), ["<joint name=\"j2\"> is floating"]),
        u("ball", a.replace('name="j2" type="revolute"', 'name="j2" type="ball"'), ["<joint name=\"j2\"> has type=\"ball\""]),
        u("self-joint", a.replace('<child link="tool"/>', '<child link="l1"/>'), ["connects link 'l1' to itself"]),
        u("loose-link", a.replace("</robot>", "<link name=\"loose\"/></robot>"), ["2 separate trees"]),
        u("duplicate-link", a.replace('<link name="tool">', '<link name="l1">'), ["two <link name=\"l1\"> elements"]),
        u("xyz-short", a.replace('xyz="0 0 0.3"', 'xyz="0 0"'), ["xyz=\"0 0\" is not 3 numbers"]),
        u("mass-text", a.replace('<mass value="2"/>', '<mass value="heavy"/>'), ["value=\"heavy\" is not a number"]),
        u("negative-radius", a.replace('radius="0.08"', 'radius="-0.08"'), ["radius must be positive"]),
        u("inertia-negative", a.replace('izz="0.01"/></inertial>\n    <collision><origin', 'izz="-0.01"/></inertial>\n    <collision><origin'), ["l1"]),
        # The MJCF is written for the user to supply the mesh; it says it does not load yet.
        Case("urdf/mesh-missing", ["urdf2mjcf", "{d}/r.urdf", "--out", "{d}/r.xml"],
             ["does not load yet", "m.stl"],
             {"r.urdf": a.replace('<box size="0.04 0.04 0.02"/>', '<mesh filename="package://none/m.stl"/>')}),
        # Mesh files that cannot be used name the link, the mesh and the file.
        Case("urdf/mesh-unreadable-collada", ["urdf2mjcf", "{d}/r.urdf", "--out", "{d}/r.xml"],
             ["link 'tool' collision mesh 'm.dae'", "m.dae' cannot be read"],
             {"r.urdf": a.replace('<box size="0.04 0.04 0.02"/>', '<mesh filename="m.dae"/>'),
              "m.dae": "<COLLADA><library_geometries>"}, absent=["r.xml"]),
        Case("urdf/mesh-stl-without-triangles", ["urdf2mjcf", "{d}/r.urdf", "--out", "{d}/r.xml"],
             ["link 'tool' collision mesh 'm.stl'", ("holds no triangle", "cannot be read")],
             {"r.urdf": a.replace('<box size="0.04 0.04 0.02"/>', '<mesh filename="m.stl"/>'),
              "m.stl": bytes(80) + bytes(4)}, absent=["r.xml"]),
        Case("urdf/robot-by-path-with-unreadable-mesh",
             ["scene", "--robot", "{d}/r.urdf", "--gripper", "parallel", "--scene", "table",
              "--out", "{d}/o.xml"],
             ["link 'tool' collision mesh 'v.ply'", "v.ply' cannot be read"],
             {"r.urdf": a.replace('<box size="0.04 0.04 0.02"/>', '<mesh filename="v.ply"/>'),
              "v.ply": "ply\nformat ascii 1.0\nelement vertex 3\n"}, absent=["o.xml"]),
        u("velocity-zero", a.replace('velocity="1.5"', 'velocity="0"'), ["velocity"]),
        u("effort-nan", a.replace('effort="100"', 'effort="nan"'), ["effort"]),
        u("20000-link-chain", _chain_urdf(20000),
          ["has more than 1000 links; robots have tens"]),
        u("chain-deeper-than-mjcf-nests", _chain_urdf(600),
          ["link 'l401' hangs more than 400 joints below the root"]),
        u("axis-zero", a.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>'), ["axis"]),
    ]


def _mjcf_cases():
    iiwa = _text("models/robots/iiwa14.xml")
    parallel = _text("models/grippers/parallel.xml")

    def robot(name, text, expect):
        return Case(f"robot/{name}", ["model", "--robot", "{d}/r.xml", "--gripper", "parallel",
                                      "--out", "{d}/m.xml"], expect, {"r.xml": text},
                    absent=["m.xml"])

    def gripper(name, text, expect):
        return Case(f"gripper/{name}", ["model", "--robot", "iiwa14", "--gripper", "{d}/g.xml",
                                        "--out", "{d}/m.xml"], expect, {"g.xml": text},
                    absent=["m.xml"])
    cases = [
        robot("not-xml", "<mujoco><worldbody>", ["r.xml"]),
        robot("empty", "", ["r.xml"]),
        robot("no-mujoco-root", "<robot/>", ["r.xml"]),
        robot("no-joints", "<mujoco><worldbody><body name=\"b\"><geom size=\"0.1\"/></body></worldbody></mujoco>", ["r.xml"]),
        robot("unknown-element", iiwa.replace("<worldbody>", "<worldbody><blob/>", 1), ["blob"]),
        robot("bad-number", iiwa.replace("<worldbody>", "<worldbody><geom type=\"box\" size=\"a b c\"/>", 1), ["r.xml"]),
        robot("missing-mesh", iiwa.replace("<worldbody>", "<asset><mesh name=\"m\" file=\"none.stl\"/></asset><worldbody>", 1), ["none.stl"]),
        robot("missing-include", iiwa.replace("<worldbody>", "<include file=\"none.xml\"/><worldbody>", 1), ["none.xml"]),
        robot("pos-1e300", iiwa.replace('pos="0 0 0.1575"', 'pos="1e300 0 0.1575"', 1),
              ["body 'iiwa_link_1' has pos 1e+300; a model's values stay within +-1000 m"]),
        robot("pos-inf", iiwa.replace('pos="0 0 0.1575"', 'pos="inf 0 0.1575"', 1),
              ["body 'iiwa_link_1' has pos inf"]),
        robot("pos-nan", iiwa.replace('pos="0 0 0.1575"', 'pos="nan 0 0.1575"', 1),
              ["XML contains a 'NaN'"]),
        robot("size-1e300", iiwa.replace('size="0.085"', 'size="1e300"', 1),
              ["has size 1e+300; a model's values stay within +-1000 m"]),
        robot("range-1e300", iiwa.replace('range="-2.96706 2.96706"', 'range="-1e300 1e300"', 1),
              ["joint 'iiwa_joint_1' has range -1e+300"]),
        robot("mass-zero", iiwa.replace('mass="5.76"', 'mass="0"', 1),
              ["mass and inertia of moving bodies must be larger than mjMINVAL"]),
        gripper("size-1e300", re.sub(r'size="[0-9.]+ [0-9.]+ [0-9.]+"', 'size="1e300 1 1"', parallel, count=1),
                ["has size 1e+300"]),
        gripper("not-xml", "<mujoco>", ["g.xml"]),
        gripper("empty", "", ["g.xml"]),
        gripper("no-mujoco-root", "<gripper/>", ["g.xml"]),
        gripper("unknown-element", parallel.replace("<worldbody>", "<worldbody><blob/>", 1), ["blob"]),
        gripper("hull-on-a-line", re.sub(r'(name="hull_\d" pos=")[-0-9.]+ [-0-9.]+ ', r'\g<1>0 0 ', parallel),
                ["hull_<i> sites lie on a line", "DISP needs hull sites spanning"]),
        gripper("hull-in-a-plane", re.sub(r'(name="hull_\d" pos="[-0-9.]+ [-0-9.]+ )[-0-9.]+', r'\g<1>0', parallel),
                ["hull_<i> sites lie in a plane"]),
        gripper("hull-three-sites", re.sub(r'<site name="hull_[3-7]"[^>]*/>', "", parallel),
                ["has 3 sites named hull_<i>; DISP needs at least 4"]),
        gripper("missing-mesh", parallel.replace("<worldbody>", "<asset><mesh name=\"m\" file=\"none.stl\"/></asset><worldbody>", 1), ["none.stl"]),
        gripper("actuator-name-with-space", parallel.replace('name="parallel_jaw"', 'name="parallel jaw"', 1),
                ["('parallel jaw') needs a name without spaces"]),
        robot("two-chains-unsided", """<mujoco><compiler angle="radian"/><worldbody><body name="t"><geom size="0.1"/>
  <body name="a" pos="0 0.3 0.5"><joint name="ja" axis="0 0 1"/><geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03"/></body>
  <body name="b" pos="0 -0.3 0.5"><joint name="jb" axis="0 0 1"/><geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03"/></body>
  </body></worldbody></mujoco>""", ["its chain ends in 2 links (a, b), which are not one left and one right arm"]),
    ]
    return cases


def _plan_file_cases():
    def p(name, text, expect):
        return Case(f"plan-file/{name}", ["run", "--plan", "{d}/p.json"], expect, {"p.json": text})

    # plan.json: `jist plan --robot iiwa14 --gripper parallel --scene table --seed 1
    # --iterations 3000 --roadmap-vertices 4000`.
    base = json.loads(_text("tests/bad_input/plan.json"))

    def edited(name, edit, expect):
        doc = copy.deepcopy(base)
        edit(doc)
        return p(name, json.dumps(doc), expect)
    joints = ", ".join(base["joints"])
    return [
        edited("waypoint-short", lambda d: d["path"][3].__delitem__(slice(5, None)),
               ["path has a waypoint of 5 values for 7 joints"]),
        edited("waypoint-past-limit", lambda d: d["path"][3].__setitem__(0, 100.0),
               ["path[3] has iiwa_joint_1 = 100, outside its limits"]),
        edited("waypoint-string", lambda d: d["path"].__setitem__(2, "here"),
               ["field 'path' has the wrong type"]),
        edited("path-empty", _set(["path"], []), ["path has fewer than two waypoints"]),
        edited("path-start-moved", lambda d: d["path"][0].__setitem__(1, 0.3),
               ["path[0] is not the problem's start configuration"]),
        edited("joint-renamed", lambda d: d["joints"].__setitem__(0, "nope"),
               [f"joints are nope, iiwa_joint_2", f"the robot plans with {joints}"]),
        edited("robot-unknown", _set(["robot"], "robby"), ["unknown robot 'robby'"]),
        # The plan's robot, gripper and scene compose the world again; another one's goals differ.
        edited("gripper-other", _set(["gripper"], "reflex"),
               ["goals has 54 poses, this scene", "(another scene, --objects or --clearance?)"]),
        edited("task-unknown", _set(["task"], "fly"), ["unknown task 'fly'"]),
        edited("status-unsolved", _set(["status"], "unsolved"),
               ["status is 'unsolved': only a solved plan can be executed"]),
        edited("seed-negative", _set(["seed"], -1),
               ["seed is -1; it must be a whole number from 0 to 18446744073709551615"]),
        edited("seed-fraction", _set(["seed"], 1.5), ["seed is 1.5"]),
        edited("seed-other", _set(["seed"], 2), ["goals"]),
        edited("goal-malformed", lambda d: d["goals"].__setitem__(0, {"pos": [0, 0]}),
               ["goals[0] must be {\"pos\": [x, y, z], \"quat\": [w, x, y, z]}"]),
        # The goal count is checked first; a build whose floating point differs (clang's, for
        # the sanitizers) may draw another number of goals for this scene.
        edited("goal-moved", lambda d: d["goals"][0]["pos"].__setitem__(0, 5.0),
               [("goals[0] is not this scene's goal pose", "goals has 54 poses, this scene")]),
        edited("goal-index-past-end", _set(["goal_index"], 10 ** 6), ["goal_index is 1000000; it must be -1 (none) or the index of one of the 54 goals"]),
        edited("planner-unknown", _set(["planner"], "nope"), ["unknown planner 'nope'"]),
        edited("tcp-site-other", _set(["tcp_site"], "wrist"), ["tcp_site is 'wrist'"]),
        edited("cost-string", _set(["cost"], "cheap"), ["field 'cost' has the wrong type"]),
        edited("solutions-not-array", _set(["solutions"], [{"time": "x"}]),
               ["field 'solutions' has the wrong type"]),
        edited("format-missing", _delete(["format"]), ["format"]),
        edited("unknown-field", _set(["costs"], 1),
               ["costs is not a field of jist-plan/1 (did you mean 'cost'?)"]),
        edited("scene-name-other", _set(["scene_name"], "shelf"),
               ["path[0] is not the problem's start configuration"]),
        p("not-json", "{", ["plan file", "is not valid JSON"]),
        p("empty", "", ["plan file", "is not valid JSON"]),
        p("array", "[]", ["must be a JSON object"]),
        p("deep", "[" * 100000 + "]" * 100000, ["nests arrays and objects more than 64 deep"]),
        p("format-missing-empty-object", "{}", ["format"]),
        p("format-other", json.dumps({"format": "jist-plan/9"}), ["reads \"jist-plan/1\""]),
        p("fields-missing", json.dumps({"format": "jist-plan/1"}), ["scene"]),
        p("scene-number", json.dumps({"format": "jist-plan/1", "scene": 3}),
          ["field 'scene' has the wrong type: type must be string, but is number"]),
    ]


def _bench_cases():
    # records.json: `jist bench --suite tiny --trials 1 --no-plots`.
    records_text = _text("tests/bad_input/records.json")
    base = json.loads(records_text)

    def merge(name, text, expect, extra=()):
        return Case(f"bench-merge/{name}", ["bench-merge", "{d}/a", *extra, "--out", "{d}/m",
                                           "--no-plots"],
                    expect, {"a/records.json": text}, absent=["m"])

    def edited(name, edit, expect):
        doc = copy.deepcopy(base)
        edit(doc)
        return merge(name, json.dumps(doc), expect)
    tiny = ["bench", "--suite", "tiny", "--trials", "1", "--no-plots"]
    return [
        Case("bench/out-is-a-file", tiny + ["--out", "{d}/afile"],
             ["--out '{d}/afile' is a file"], {"afile": "mine\n"}, keep=["afile"]),
        Case("bench/out-holds-other-files", tiny + ["--out", "{d}/o"],
             ["--out '{d}/o' holds 'notes.txt', which jist bench did not write"],
             {"o/notes.txt": "mine\n"}, keep=["o/notes.txt"]),
        Case("bench/out-under-missing-folder", tiny + ["--out", "{d}/no/such/o"],
             ["the folder '{d}/no/such' it would be made in does not exist"]),
        Case("bench/threads-negative", tiny + ["--threads", "-1", "--out", "{d}/o"],
             ["--threads -1: expected >= 0"], absent=["o"]),
        Case("bench/image-sheets-without-execute", tiny + ["--image-sheets", "{d}", "--out", "{d}/o"],
             ["--image-sheets needs --execute"], absent=["o"]),
        Case("bench/robots-unknown", tiny + ["--robots", "nosuch+parallel", "--out", "{d}/o"],
             ["--robots 'nosuch+parallel': unknown robot 'nosuch'"], absent=["o"]),
        Case("bench/robots-without-gripper", tiny + ["--robots", "iiwa14", "--out", "{d}/o"],
             ["--robots 'iiwa14': expected ROBOT+GRIPPER"], absent=["o"]),
        Case("bench/robots-gripper-unknown", tiny + ["--robots", "iiwa14+claw", "--out", "{d}/o"],
             ["--robots 'iiwa14+claw': unknown gripper 'claw'"], absent=["o"]),
        Case("bench-merge/no-records", ["bench-merge", "{d}/none", "--out", "{d}/m"],
             ["cannot read it (a benchmark output folder holds records.json)"]),
        merge("not-json", "{", ["is not valid JSON"]),
        merge("empty", "", ["is not valid JSON"]),
        merge("deep", "[" * 100000 + "]" * 100000, ["nests arrays and objects more than 64 deep"]),
        merge("array", "[]", ["missing field 'format'"]),
        edited("format-other", _set(["format"], "jist-bench/0"), ["field 'format'"]),
        edited("fingerprint-edited", _set(["fingerprint"], "0000000000000000"),
               ["does not match its suite", "the file was edited"]),
        edited("suite-edited", lambda d: d["suite"].__setitem__("trials", 7),
               ["does not match its suite"]),
        edited("runs-missing", _delete(["runs"]), ["missing field 'runs'"]),
        edited("run-shard-text", lambda d: d["runs"][0].__setitem__("shard", "zero"),
               ["runs[0]: field 'shard' = \"zero\": expected an integer"]),
        edited("record-cost-text", lambda d: d["records"][0].__setitem__("cost", "low"),
               ["records[0]: field 'cost' = \"low\": expected a number or null"]),
        edited("record-missing-field", lambda d: d["records"][1].pop("planner"),
               ["records[1]: missing field 'planner'"]),
        edited("record-unknown-field", lambda d: d["records"][1].__setitem__("planer", "jist"),
               ["records[1]: \"planer\" is not a field of a trial record (did you mean 'planner'?)"]),
        edited("record-history-unknown-field",
               lambda d: d["records"][0]["history"][0].__setitem__("cots", 1.0),
               ["history[0]: \"cots\" is not a field of a history entry (did you mean 'cost'?)"]),
        edited("record-duplicated", lambda d: d["records"].append(d["records"][0]),
               ["trial 0 of setup 'pick_iiwa14_reflex_table' with planner 'jist' is in both"]),
        edited("record-removed", lambda d: d["records"].pop(),
               ["1 of 10 trials are missing", "merge every shard, or pass --allow-partial"]),
        Case("bench-merge/out-is-a-file", ["bench-merge", "{d}/a", "--out", "{d}/afile", "--no-plots"],
             ["--out '{d}/afile' is a file"], {"a/records.json": records_text, "afile": "mine\n"},
             keep=["afile"]),
        Case("bench-merge/out-holds-other-files",
             ["bench-merge", "{d}/a", "--out", "{d}/o", "--no-plots"],
             ["--out '{d}/o' holds 'notes.txt'"],
             {"a/records.json": records_text, "o/notes.txt": "mine\n", "o/records.json": "{}"},
             keep=["o/notes.txt", "o/records.json"]),
    ]


def cases():
    every = (_scene_cases() + _cli_cases() + _urdf_cases() + _mjcf_cases() + _plan_file_cases()
             + _bench_cases())
    names = [c.name for c in every]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    assert not duplicates, duplicates
    return every
