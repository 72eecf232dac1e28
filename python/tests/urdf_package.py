"""Writes a ROS-style robot description package for the tests: a six-joint arm with the UR5e's
kinematics (the joint origins, limits and masses of Universal Robots' published description),
COLLADA visual meshes with two materials per link, cylinder collision shapes, and one
non-convex collision mesh (the upper arm as an L: the tube and the elbow's boss), all
referred to by package:// paths, as a description package is laid out:

    <root>/ur5e_like_description/urdf/ur5e_like.urdf
    <root>/ur5e_like_description/meshes/visual/*.dae
    <root>/ur5e_like_description/meshes/collision/upper_arm.stl
"""
from __future__ import annotations

import math
import pathlib
import struct

PACKAGE = "ur5e_like_description"
PI = math.pi

# name, parent, child, xyz, rpy, lower, upper, effort, velocity
JOINTS = [
    ("shoulder_pan_joint", "base_link", "shoulder_link", (0, 0, 0.1625), (0, 0, 0), -2 * PI, 2 * PI, 150, PI),
    ("shoulder_lift_joint", "shoulder_link", "upper_arm_link", (0, 0, 0), (PI / 2, 0, 0), -2 * PI, 2 * PI, 150, PI),
    ("elbow_joint", "upper_arm_link", "forearm_link", (-0.425, 0, 0), (0, 0, 0), -PI, PI, 150, PI),
    ("wrist_1_joint", "forearm_link", "wrist_1_link", (-0.3922, 0, 0.1333), (0, 0, 0), -2 * PI, 2 * PI, 28, PI),
    ("wrist_2_joint", "wrist_1_link", "wrist_2_link", (0, -0.0997, 0), (PI / 2, 0, 0), -2 * PI, 2 * PI, 28, PI),
    ("wrist_3_joint", "wrist_2_link", "wrist_3_link", (0, 0.0996, 0), (PI / 2, PI, PI), -2 * PI, 2 * PI, 28, PI),
]
MASSES = {"base_link": 4.0, "shoulder_link": 3.761, "upper_arm_link": 8.058,
          "forearm_link": 2.846, "wrist_1_link": 1.37, "wrist_2_link": 1.3, "wrist_3_link": 0.365}

# The links' shapes: a cylinder (radius, length) along an axis, centred at a point of the link.
# (radius, half length, axis, centre)
SHAPES = {
    "base_link": (0.075, 0.045, "z", (0, 0, 0.045)),
    "shoulder_link": (0.06, 0.075, "z", (0, 0, 0)),
    "upper_arm_link": (0.054, 0.2125, "x", (-0.2125, 0, 0.13)),
    "forearm_link": (0.04, 0.196, "x", (-0.196, 0, 0.03)),
    "wrist_1_link": (0.04, 0.05, "y", (0, 0, 0)),
    "wrist_2_link": (0.04, 0.05, "y", (0, 0, 0)),
    "wrist_3_link": (0.035, 0.02, "z", (0, 0, -0.02)),
}


def cylinder(radius, half, axis, centre, sides=24):
    """Vertices and counter-clockwise triangles of a closed cylinder along `axis`."""
    def point(a, b, c):  # (across 1, across 2, along) into xyz
        if axis == "z":
            p = (a, b, c)
        elif axis == "x":
            p = (c, a, b)
        else:
            p = (b, c, a)
        return tuple(p[i] + centre[i] for i in range(3))

    vertices = []
    for k in range(sides):
        t = 2 * PI * k / sides
        vertices.append(point(radius * math.cos(t), radius * math.sin(t), -half))
        vertices.append(point(radius * math.cos(t), radius * math.sin(t), half))
    bottom, top = len(vertices), len(vertices) + 1
    vertices += [point(0, 0, -half), point(0, 0, half)]
    sides_tris, caps = [], []
    for k in range(sides):
        a0, a1 = 2 * k, 2 * k + 1
        b0, b1 = 2 * ((k + 1) % sides), 2 * ((k + 1) % sides) + 1
        sides_tris += [(a0, b0, b1), (a0, b1, a1)]
        caps += [(bottom, b0, a0), (top, a1, b1)]
    return vertices, sides_tris, caps


def collada(vertices, groups):
    """A COLLADA file in metres with one <triangles> per (material name, rgba, triangles)."""
    positions = " ".join(f"{c:.6f}" for v in vertices for c in v)
    effects = "".join(
        f'<effect id="{name}-fx"><profile_COMMON><technique sid="c"><phong><diffuse><color>'
        f'{" ".join(str(x) for x in rgba)}</color></diffuse></phong></technique></profile_COMMON>'
        f"</effect>" for name, rgba, _ in groups)
    materials = "".join(f'<material id="{n}" name="{n}"><instance_effect url="#{n}-fx"/></material>'
                        for n, _, _ in groups)
    triangles = "".join(
        f'<triangles material="{n}" count="{len(t)}"><input semantic="VERTEX" source="#v" offset="0"/>'
        f'<p>{" ".join(str(i) for tri in t for i in tri)}</p></triangles>' for n, _, t in groups)
    bind = "".join(f'<instance_material symbol="{n}" target="#{n}"/>' for n, _, _ in groups)
    return f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
<library_effects>{effects}</library_effects><library_materials>{materials}</library_materials>
<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="pa" count="{3 * len(vertices)}">{positions}</float_array>
<technique_common><accessor source="#pa" count="{len(vertices)}" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>{triangles}</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"><bind_material>
<technique_common>{bind}</technique_common></bind_material></instance_geometry></node></visual_scene>
</library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>
"""


def l_prism():
    """The upper arm's collision solid: a tube along -x with a boss at the elbow toward +z (an
    L in the x-z plane, 0.1 m thick in y), closed and counter-clockwise from outside."""
    outline = [(0.0, 0.08), (0.0, 0.18), (-0.37, 0.18), (-0.37, 0.26), (-0.48, 0.26),
               (-0.48, 0.18), (-0.48, 0.08)]
    n = len(outline)
    vertices = [(x, y, z) for y in (-0.05, 0.05) for (x, z) in outline]
    triangles = []
    # The caps: the tube's rectangle (0, 1, 2, 5, 6) and the boss (2, 3, 4, 5).
    for piece in ([0, 1, 2, 5, 6], [2, 3, 4, 5]):
        for k in range(1, len(piece) - 1):
            triangles.append((piece[0], piece[k], piece[k + 1]))
            triangles.append((n + piece[0], n + piece[k + 1], n + piece[k]))
    for i in range(n):
        j = (i + 1) % n
        triangles += [(i, n + j, j), (i, n + i, n + j)]
    volume = sum(_dot(vertices[a], _cross(vertices[b], vertices[c])) for a, b, c in triangles)
    if volume < 0:
        triangles = [(a, c, b) for a, b, c in triangles]
    return vertices, triangles


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def binary_stl(vertices, triangles):
    out = bytearray(80) + struct.pack("<I", len(triangles))
    for a, b, c in triangles:
        out += struct.pack("<3f", 0, 0, 0)
        for i in (a, b, c):
            out += struct.pack("<3f", *vertices[i])
        out += b"\0\0"
    return bytes(out)


def write(root: pathlib.Path) -> pathlib.Path:
    """Writes the package under `root`; returns the URDF's path."""
    pkg = root / PACKAGE
    (pkg / "urdf").mkdir(parents=True, exist_ok=True)
    (pkg / "meshes" / "visual").mkdir(parents=True, exist_ok=True)
    (pkg / "meshes" / "collision").mkdir(parents=True, exist_ok=True)
    links = []
    for link, (radius, half, axis, centre) in SHAPES.items():
        vertices, sides, caps = cylinder(radius, half, axis, centre)
        (pkg / "meshes" / "visual" / f"{link}.dae").write_text(collada(
            vertices, [("grey", (0.7, 0.7, 0.72, 1), sides), ("blue", (0.2, 0.5, 0.8, 1), caps)]))
        if link == "upper_arm_link":
            collision = (f'<collision><geometry><mesh filename="package://{PACKAGE}/meshes/'
                         f'collision/upper_arm.stl"/></geometry></collision>')
        else:
            xyz = " ".join(str(c) for c in centre)
            rpy = {"z": "0 0 0", "x": f"0 {PI / 2} 0", "y": f"{PI / 2} 0 0"}[axis]
            collision = (f'<collision><origin xyz="{xyz}" rpy="{rpy}"/><geometry><cylinder '
                         f'radius="{radius}" length="{2 * half}"/></geometry></collision>')
        mass = MASSES[link]
        inertia = mass * radius * radius / 2 + 0.001
        links.append(
            f'<link name="{link}"><inertial><origin xyz="{" ".join(str(c) for c in centre)}"/>'
            f'<mass value="{mass}"/><inertia ixx="{inertia}" ixy="0" ixz="0" iyy="{inertia}" '
            f'iyz="0" izz="{inertia}"/></inertial><visual><geometry><mesh filename="package://'
            f'{PACKAGE}/meshes/visual/{link}.dae"/></geometry></visual>{collision}</link>')
    links.append('<link name="tool0"/>')
    joints = []
    for name, parent, child, xyz, rpy, lower, upper, effort, velocity in JOINTS:
        joints.append(
            f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{" ".join(str(c) for c in xyz)}" rpy="{" ".join(str(c) for c in rpy)}"/>'
            f'<axis xyz="0 0 1"/><limit lower="{lower}" upper="{upper}" effort="{effort}" '
            f'velocity="{velocity}"/></joint>')
    joints.append('<joint name="flange" type="fixed"><parent link="wrist_3_link"/>'
                  '<child link="tool0"/><origin xyz="0 0 0"/></joint>')
    vertices, triangles = l_prism()
    (pkg / "meshes" / "collision" / "upper_arm.stl").write_bytes(binary_stl(vertices, triangles))
    urdf = pkg / "urdf" / "ur5e_like.urdf"
    urdf.write_text('<?xml version="1.0"?>\n<robot name="ur5e_like">\n  ' + "\n  ".join(links + joints)
                    + "\n</robot>\n")
    return urdf
