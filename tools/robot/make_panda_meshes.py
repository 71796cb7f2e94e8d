#!/usr/bin/python3
"""Writes a Franka-Panda-like arm on the shipped robot's base and torso: its URDF, a profile and
one binary STL collision mesh per link, into OUT_DIR.

The kinematics and joint limits are the Panda's published ones (Franka's DH parameters, as
franka_description gives them in URDF form). The meshes are the project's own: each link is
the union of the few cylinders and boxes its published dimensions suggest (a joint housing, the
body to the next joint), tessellated as finely as a manufacturer's collision mesh, so that a link
is not convex, as the Panda's are not. They stand in for the real meshes when measuring what
meshes cost (`saycan bench motion --robot OUT_DIR/panda_mounted.json`).

    tools/robot/make_panda_meshes.py OUT_DIR [--slices N]
"""

import argparse
import json
import math
import os
import struct
import sys

# Panda joints: name, parent link, child link, xyz, rpy, lower, upper, velocity (rad/s).
HALF_PI = math.pi / 2
JOINTS = [
    ("panda_joint1", "panda_link0", "panda_link1", (0, 0, 0.333), (0, 0, 0), -2.8973, 2.8973, 2.1750),
    ("panda_joint2", "panda_link1", "panda_link2", (0, 0, 0), (-HALF_PI, 0, 0), -1.7628, 1.7628, 2.1750),
    ("panda_joint3", "panda_link2", "panda_link3", (0, -0.316, 0), (HALF_PI, 0, 0), -2.8973, 2.8973, 2.1750),
    ("panda_joint4", "panda_link3", "panda_link4", (0.0825, 0, 0), (HALF_PI, 0, 0), -3.0718, -0.0698, 2.1750),
    ("panda_joint5", "panda_link4", "panda_link5", (-0.0825, 0.384, 0), (-HALF_PI, 0, 0), -2.8973, 2.8973, 2.6100),
    ("panda_joint6", "panda_link5", "panda_link6", (0, 0, 0), (HALF_PI, 0, 0), -0.0175, 3.7525, 2.6100),
    ("panda_joint7", "panda_link6", "panda_link7", (0.088, 0, 0), (HALF_PI, 0, 0), -2.8973, 2.8973, 2.6100),
]

# Link shapes in the link's frame: ("cyl", axis, radius, centre, length) or ("box", centre, size).
LINKS = {
    "panda_link0": [("cyl", "z", 0.075, (0, 0, 0.07), 0.14), ("box", (-0.08, 0, 0.05), (0.10, 0.11, 0.10))],
    "panda_link1": [("cyl", "z", 0.06, (0, 0, -0.105), 0.17), ("cyl", "y", 0.06, (0, 0, 0), 0.14)],
    "panda_link2": [("cyl", "z", 0.06, (0, 0, 0), 0.14), ("cyl", "y", 0.055, (0, -0.1, 0), 0.2)],
    "panda_link3": [("cyl", "z", 0.055, (0, 0, -0.07), 0.12), ("cyl", "y", 0.06, (0.0825, 0, 0), 0.14),
                    ("box", (0.045, 0, -0.02), (0.08, 0.09, 0.08))],
    "panda_link4": [("cyl", "z", 0.06, (0, 0, 0), 0.14), ("box", (-0.04, 0.03, 0), (0.09, 0.08, 0.09)),
                    ("cyl", "y", 0.055, (-0.0825, 0.07, 0), 0.1)],
    # The wrist housing about joint 6 turns with link 6, so it is link 6's.
    "panda_link5": [("cyl", "z", 0.055, (0, 0, -0.16), 0.2), ("box", (0, 0.04, -0.2), (0.07, 0.06, 0.12))],
    "panda_link6": [("cyl", "z", 0.055, (0, 0, -0.01), 0.1), ("box", (0.045, 0, 0), (0.09, 0.08, 0.07)),
                    ("cyl", "y", 0.05, (0.088, -0.01, 0), 0.1)],
    "panda_link7": [("cyl", "z", 0.045, (0, 0, 0.06), 0.1), ("box", (0.035, 0.035, 0.075), (0.05, 0.05, 0.045))],
    "panda_hand": [("cyl", "z", 0.04, (0, 0, 0.01), 0.02), ("box", (0, 0, 0.04), (0.06, 0.2, 0.05)),
                   ("box", (0, 0, 0.056), (0.04, 0.16, 0.01))],
    # Each finger's inner face lies 1 mm off the hand's middle plane when closed, so that the
    # closed fingers do not touch; a pad sits at its tip.
    "panda_leftfinger": [("box", (0, 0.0115, 0.025), (0.021, 0.021, 0.05)), ("box", (0, 0.006, 0.046), (0.018, 0.01, 0.012))],
    "panda_rightfinger": [("box", (0, -0.0115, 0.025), (0.021, 0.021, 0.05)), ("box", (0, -0.006, 0.046), (0.018, 0.01, 0.012))],
}


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalised(v):
    n = math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
    return (v[0] / n, v[1] / n, v[2] / n) if n > 0 else (0.0, 0.0, 0.0)


def quad(out, a, b, c, d):
    out += [(a, b, c), (a, c, d)]


def grid(out, n, m, point):
    for i in range(n):
        for j in range(m):
            u0, u1, v0, v1 = i / n, (i + 1) / n, j / m, (j + 1) / m
            quad(out, point(u0, v0), point(u1, v0), point(u1, v1), point(u0, v1))


def place(axis, centre, p):
    """A point of a z-aligned shape turned onto `axis` and moved to `centre`."""
    x, y, z = p
    if axis == "x":
        x, y, z = z, x, y
    elif axis == "y":
        x, y, z = y, z, x
    return (x + centre[0], y + centre[1], z + centre[2])


def cylinder(out, axis, radius, centre, length, slices, rings):
    def rim(u, z):
        a = 2 * math.pi * u
        return place(axis, centre, (radius * math.cos(a), radius * math.sin(a), z))

    grid(out, slices, rings, lambda u, v: rim(u, (v - 0.5) * length))
    top, bottom = place(axis, centre, (0, 0, length / 2)), place(axis, centre, (0, 0, -length / 2))
    for i in range(slices):
        u0, u1 = i / slices, (i + 1) / slices
        out.append((top, rim(u0, length / 2), rim(u1, length / 2)))
        out.append((bottom, rim(u1, -length / 2), rim(u0, -length / 2)))


def box(out, centre, size, n):
    h = [s / 2 for s in size]
    for axis in range(3):
        for side in (-1.0, 1.0):
            a, b = (axis + 1) % 3, (axis + 2) % 3

            def point(u, v, axis=axis, side=side, a=a, b=b):
                p = [0.0, 0.0, 0.0]
                p[axis] = side * h[axis]
                p[a] = (2 * u - 1) * h[a]
                p[b] = side * (2 * v - 1) * h[b]
                return (p[0] + centre[0], p[1] + centre[1], p[2] + centre[2])

            grid(out, n, n, point)


def binary_stl(triangles):
    out = bytearray(80)
    out += struct.pack("<I", len(triangles))
    for a, b, c in triangles:
        n = normalised(cross(sub(b, a), sub(c, a)))
        out += struct.pack("<12fH", *n, *a, *b, *c, 0)
    return bytes(out)


def link_mesh(shapes, slices):
    triangles = []
    for s in shapes:
        if s[0] == "cyl":
            cylinder(triangles, s[1], s[2], s[3], s[4], slices, 6)
        else:
            box(triangles, s[1], s[2], 8)
    return triangles


def xyz(v):
    return " ".join(f"{x:.6g}" for x in v)


def urdf(shipped_urdf):
    # The shipped robot's base and torso, as its URDF has them, with the Panda where its arm was.
    text = open(shipped_urdf, encoding="utf-8").read()
    start = text.index('  <link name="base_link">')
    end = text.index('  <joint name="arm_mount_joint"')
    lines = ['<?xml version="1.0"?>',
             "<!-- Written by tools/robot/make_panda_meshes.py: a Franka-Panda-like arm on the shipped",
             "     robot's base and torso, with the project's own collision meshes. -->",
             '<robot name="panda_mounted">', text[start:end].rstrip()]
    lines += ['  <joint name="arm_mount_joint" type="fixed">', '    <parent link="torso_link"/>',
              '    <child link="panda_link0"/>', '    <origin xyz="0.06 0 0.6"/>', "  </joint>"]

    def link(name):
        lines.extend([f'  <link name="{name}">', "    <collision>",
                      f'      <geometry><mesh filename="meshes/{name}.stl"/></geometry>', "    </collision>",
                      "  </link>"])

    link("panda_link0")
    for name, parent, child, origin, rpy, lower, upper, velocity in JOINTS:
        lines += [f'  <joint name="{name}" type="revolute">', f'    <parent link="{parent}"/>',
                  f'    <child link="{child}"/>', f'    <origin xyz="{xyz(origin)}" rpy="{xyz(rpy)}"/>',
                  '    <axis xyz="0 0 1"/>',
                  f'    <limit lower="{lower}" upper="{upper}" effort="87" velocity="{velocity}"/>', "  </joint>"]
        link(child)
    lines += ['  <joint name="panda_joint8" type="fixed">', '    <parent link="panda_link7"/>',
              '    <child link="panda_link8"/>', '    <origin xyz="0 0 0.107"/>', "  </joint>",
              '  <link name="panda_link8"/>',
              '  <joint name="panda_hand_joint" type="fixed">', '    <parent link="panda_link8"/>',
              '    <child link="panda_hand"/>', f'    <origin rpy="0 0 {-math.pi / 4:.6f}"/>', "  </joint>"]
    link("panda_hand")
    for side, axis, mimic in (("left", "0 1 0", ""), ("right", "0 -1 0", '    <mimic joint="panda_finger_joint1"/>')):
        number = 1 if side == "left" else 2
        lines += [f'  <joint name="panda_finger_joint{number}" type="prismatic">', '    <parent link="panda_hand"/>',
                  f'    <child link="panda_{side}finger"/>', '    <origin xyz="0 0 0.0584"/>',
                  f'    <axis xyz="{axis}"/>', '    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>']
        if mimic:
            lines.append(mimic)
        lines.append("  </joint>")
        link(f"panda_{side}finger")
    lines += ['  <joint name="panda_hand_tcp_joint" type="fixed">', '    <parent link="panda_hand"/>',
              '    <child link="panda_hand_tcp"/>', '    <origin xyz="0 0 0.1034"/>', "  </joint>",
              '  <link name="panda_hand_tcp"/>', "</robot>", ""]
    return "\n".join(lines)


def profile():
    return {
        "urdf": "panda_mounted.urdf",
        # Made by `saycan robot-setup OUT_DIR/panda_mounted.json`; until then a load samples.
        "srdf": "panda_mounted.srdf",
        "srdf_when_stale": "recompute",
        # Made by `tools/affordance/make_model.sh --robot OUT_DIR/panda_mounted.json`.
        "affordance": "panda_mounted.uvfa",
        "arm": {"base_link": "panda_link0", "tip_link": "panda_hand_tcp"},
        "gripper": {"link": "panda_hand", "finger_joint": "panda_finger_joint1", "open": 0.04, "closed": 0.0,
                    "max_opening": 0.08},
        # Folded over the torso, the hand above the shoulder (tucked), and held in front (carry).
        "poses": {"tucked": [0.0, -1.2, 0.0, -2.9, 0.0, 1.9, 0.785],
                  "carry": [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785]},
        "base": {"max_linear_velocity": 0.6, "max_angular_velocity": 1.2},
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--slices", type=int, default=64, help="facets around a cylinder (default 64)")
    args = parser.parse_args()
    if args.slices < 3:
        sys.exit("make_panda_meshes.py: --slices must be at least 3")
    here = os.path.dirname(os.path.abspath(__file__))
    shipped = os.path.join(here, "..", "..", "models", "robot", "saycan_robot.urdf")
    os.makedirs(os.path.join(args.out_dir, "meshes"), exist_ok=True)
    total = 0
    for name, shapes in LINKS.items():
        triangles = link_mesh(shapes, args.slices)
        total += len(triangles)
        with open(os.path.join(args.out_dir, "meshes", name + ".stl"), "wb") as f:
            f.write(binary_stl(triangles))
    with open(os.path.join(args.out_dir, "panda_mounted.urdf"), "w", encoding="utf-8") as f:
        f.write(urdf(shipped))
    with open(os.path.join(args.out_dir, "panda_mounted.json"), "w", encoding="utf-8") as f:
        json.dump(profile(), f, indent=2)
        f.write("\n")
    print(f"wrote {args.out_dir}/panda_mounted.urdf, .json and {len(LINKS)} meshes ({total} triangles)")


if __name__ == "__main__":
    main()
