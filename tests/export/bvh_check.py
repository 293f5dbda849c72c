#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""An independent BVH reader (standard library only) for the export test.

usage: bvh_check.py SKELETON.bvh KINEMATICS.csv TOLERANCE_M

Parses the hierarchy and the motion, runs forward kinematics with the channel orders the file
declares (rotation = product of the channel rotations in the order listed, applied to column
vectors; a child sits at the parent's transform times its OFFSET), and compares the hip, knee and
ankle positions with the joint centres of the kinematics CSV, taken to the BVH frame
(x, y, z)_bvh = (-x, z, y)_ours. Each kinematics row is matched to the BVH frame at its time (the
first row is frame 0; a gap in the kinematics leaves held BVH frames unchecked). Prints
"frames N checked M max_error_m E" and exits 0 when E <= TOLERANCE_M.
"""
import csv
import math
import sys


def fail(message):
    print("bvh_check: " + message)
    sys.exit(1)


def tokens(path):
    with open(path, encoding="ascii") as f:
        return f.read().split()


class Joint:
    def __init__(self, name, parent):
        self.name, self.parent = name, parent
        self.offset = (0.0, 0.0, 0.0)
        self.channels = []
        self.children = []
        self.end_site = None  # offset of an End Site


def parse(path):
    tok = tokens(path)
    pos = 0

    def take(expected=None):
        nonlocal pos
        if pos >= len(tok):
            fail("unexpected end of file")
        t = tok[pos]
        pos += 1
        if expected is not None and t != expected:
            fail("expected %r, found %r" % (expected, t))
        return t

    def joint(parent):
        j = Joint(take(), parent)
        take("{")
        while True:
            t = take()
            if t == "OFFSET":
                j.offset = tuple(float(take()) for _ in range(3))
            elif t == "CHANNELS":
                j.channels = [take() for _ in range(int(take()))]
            elif t == "JOINT":
                j.children.append(joint(j))
            elif t == "End":
                take("Site")
                take("{")
                take("OFFSET")
                j.end_site = tuple(float(take()) for _ in range(3))
                take("}")
            elif t == "}":
                return j
            else:
                fail("unexpected %r in the hierarchy" % t)

    take("HIERARCHY")
    take("ROOT")
    root = joint(None)
    take("MOTION")
    take("Frames:")
    frames = int(take())
    take("Frame")
    take("Time:")
    frame_time = float(take())
    joints = []

    def collect(j):
        joints.append(j)
        for c in j.children:
            collect(c)

    collect(root)
    width = sum(len(j.channels) for j in joints)
    values = [float(v) for v in tok[pos:]]
    if len(values) != frames * width:
        fail("%d motion values for %d frames of %d channels" % (len(values), frames, width))
    motion = [values[k * width:(k + 1) * width] for k in range(frames)]
    return root, joints, motion, frame_time


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(m, v):
    return tuple(sum(m[i][k] * v[k] for k in range(3)) for i in range(3))


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "X":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "Y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def forward_kinematics(joints, frame):
    """World positions of every joint origin, and of end sites as NAME_end."""
    out, world = {}, {}
    k = 0
    for j in joints:
        translation = list(j.offset)
        rot = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        for ch in j.channels:
            v = frame[k]
            k += 1
            if ch.endswith("position"):
                translation["XYZ".index(ch[0])] += v
            else:
                rot = matmul(rot, rotation(ch[0], v))
        if j.parent is None:
            origin, parent_rot = tuple(translation), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        else:
            p_origin, parent_rot = world[j.parent.name]
            origin = tuple(a + b for a, b in zip(p_origin, apply(parent_rot, translation)))
        r = matmul(parent_rot, rot)
        world[j.name] = (origin, r)
        out[j.name] = origin
        if j.end_site is not None:
            out[j.name + "_end"] = tuple(a + b for a, b in zip(origin, apply(r, j.end_site)))
    return out


def main():
    if len(sys.argv) != 4:
        fail("usage: bvh_check.py SKELETON.bvh KINEMATICS.csv TOLERANCE_M")
    _, joints, motion, frame_time = parse(sys.argv[1])
    tolerance = float(sys.argv[3])
    with open(sys.argv[2], newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or not motion:
        fail("nothing to compare")
    t0 = float(rows[0]["time_s"])
    frames = [round((float(r["time_s"]) - t0) / frame_time) for r in rows]
    if frames[-1] != len(motion) - 1 or len(set(frames)) != len(frames):
        fail("%d kinematics rows do not fit %d BVH frames" % (len(rows), len(motion)))
    pairs = {"LeftUpLeg": "left_hip", "LeftLeg": "left_knee", "LeftLeg_end": "left_ankle",
             "RightUpLeg": "right_hip", "RightLeg": "right_knee", "RightLeg_end": "right_ankle"}
    worst = 0.0
    for row, k in zip(rows, frames):
        fk = forward_kinematics(joints, motion[k])
        for bvh_name, joint in pairs.items():
            x, y, z = (float(row[joint + "_" + c]) for c in "xyz")
            expected = (-x, z, y)
            worst = max(worst, math.dist(fk[bvh_name], expected))
    print("frames %d checked %d max_error_m %.9f" % (len(motion), len(rows), worst))
    sys.exit(0 if worst <= tolerance else 1)


if __name__ == "__main__":
    main()
