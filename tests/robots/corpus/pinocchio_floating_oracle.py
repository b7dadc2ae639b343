#!/usr/bin/env python3
"""Floating-base reference values of the legged corpus robots from Pinocchio, written to
pinocchio_floating.json.

Pinocchio 4.1.0 (`pin` on PyPI) with NumPy, Python 3.11. Run outside CI, from the workspace
root:

    pip install pin==4.1.0 numpy
    python3 tests/robots/corpus/pinocchio_floating_oracle.py

For every robot of ROBOTS, read byte-for-byte as shipped, Pinocchio builds a model whose root
link is free (`buildModelFromUrdf(path, JointModelFreeFlyer())`) and, at CONFIGS seeded random
configurations, this script records:

* the base pose X_b (world <- base): "base_p" its translation, uniform in
  [-2, 2] x [-2, 2] x [0, 1.5], and "base_quat" its rotation as a unit quaternion
  [x, y, z, w] (Pinocchio's order), uniform on the sphere (a normalised Gaussian 4-vector);
* "q": the joint coordinates, uniform within the file's limits (continuous joints, or ranges
  wider than 2 pi, in [-pi, pi]), in OUR order (`"coordinates"`: the moving joints depth-first
  from the root link, a link's child joints in document order, as the workspace's URDF
  readers order them; Pinocchio's own order is mapped by name);
* "g": computeGeneralizedGravity (6 + n): rows 0-2 the force, rows 3-5 the moment about the
  base origin, both in base axes, then the joint rows in our order;
* "V": computePotentialEnergy (with a free-flyer root no body is welded to the world, so the
  value is absolute: -sum m_i g . c_i);
* "com" (world) and "com_J" = jacobianCenterOfMass (3 x (6 + n), world axes, row-major);
* for the frames of FRAMES (links, as BODY frames): "p" the world position, "R" the rotation
  (row-major) and "J" = getFrameJacobian(..., LOCAL_WORLD_ALIGNED) (6 x (6 + n), rows 0-2
  linear, 3-5 angular velocity, world axes, row-major) after computeJointJacobians.

Columns of g, com_J and J follow nu = [v_b; omega_b; qdot] with the base twist in base axes
(Pinocchio's free-flyer velocity) and the joint columns in our order. Values are written as
Python's repr of the float (shortest round-trip), rounding nothing.
"""

import json
import math
import os
import random
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIGS = 50
SEED = 20261217

# Robot file -> the frames (links) recorded: the trunk or base, the feet, the hands.
FRAMES = {
    "a1.urdf": ["trunk", "FL_foot", "FR_foot", "RL_foot", "RR_foot"],
    "solo12.urdf": ["base_link", "FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"],
    "bolt.urdf": ["base_link", "FL_FOOT", "FR_FOOT"],
    "g1_29dof_rev_1_0.urdf": [
        "pelvis",
        "torso_link",
        "left_ankle_roll_link",
        "right_ankle_roll_link",
        "left_rubber_hand",
        "right_rubber_hand",
    ],
}


def our_coordinates(path):
    """The moving, non-mimic joints depth-first from the root link, children in document
    order."""
    root = ET.parse(path).getroot()
    joints = [j for j in root if j.tag == "joint"]
    children = {}
    child_links = set()
    for j in joints:
        parent = j.find("parent").get("link")
        child = j.find("child").get("link")
        children.setdefault(parent, []).append(j)
        child_links.add(child)
    roots = [l.get("name") for l in root if l.tag == "link" and l.get("name") not in child_links]
    assert len(roots) == 1, roots
    out = []
    stack = [roots[0]]
    order = []
    while stack:
        link = stack.pop()
        order.append(link)
        kids = children.get(link, [])
        # Depth-first: visit the children in document order.
        stack.extend(reversed([j.find("child").get("link") for j in kids]))
    by_child = {j.find("child").get("link"): j for j in joints}
    for link in order[1:]:
        j = by_child[link]
        if j.get("type") != "fixed":
            assert j.find("mimic") is None, "mimic joints are not handled here"
            out.append(j.get("name"))
    return out


def floats(a):
    return [float(x) for x in np.asarray(a).reshape(-1)]


def robot(file):
    path = os.path.join(HERE, file)
    model = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
    data = model.createData()
    coords = our_coordinates(path)
    n = len(coords)
    assert model.nv == 6 + n, (model.nv, n)
    # Column map: our column c (0..6+n) is Pinocchio's velocity index cols[c].
    cols = list(range(6)) + [model.joints[model.getJointId(c)].idx_v for c in coords]
    assert sorted(cols) == list(range(model.nv))
    rng = random.Random(SEED + len(file))
    configs = []
    for _ in range(CONFIGS):
        p = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0, 1.5)]
        while True:
            quat = [rng.gauss(0, 1) for _ in range(4)]
            norm = math.sqrt(sum(x * x for x in quat))
            if norm > 1e-3:
                break
        quat = [x / norm for x in quat]  # x, y, z, w
        values = []
        q = pin.neutral(model)
        q[0:3] = p
        q[3:7] = quat
        for c in coords:
            jid = model.getJointId(c)
            iq, nq = model.joints[jid].idx_q, model.joints[jid].nq
            lo, hi = model.lowerPositionLimit[iq], model.upperPositionLimit[iq]
            if nq == 2 or not (math.isfinite(lo) and math.isfinite(hi)) or hi - lo > 2 * math.pi:
                lo, hi = -math.pi, math.pi
            x = rng.uniform(lo, hi)
            values.append(x)
            if nq == 2:
                q[iq], q[iq + 1] = math.cos(x), math.sin(x)
            else:
                q[iq] = x
        g = pin.computeGeneralizedGravity(model, data, q)[cols]
        v = pin.computePotentialEnergy(model, data, q)
        com_j = pin.jacobianCenterOfMass(model, data, q)[:, cols]
        com = data.com[0]
        # jacobianCenterOfMass ran its own kinematics; the frames' from here.
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        pin.computeJointJacobians(model, data, q)
        frames = {}
        for name in FRAMES[file]:
            fid = model.getFrameId(name, pin.FrameType.BODY)
            assert fid < len(model.frames), name
            oMf = data.oMf[fid]
            J = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)[:, cols]
            frames[name] = {
                "p": floats(oMf.translation),
                "R": floats(oMf.rotation),
                "J": floats(J),
            }
        configs.append(
            {
                "base_p": p,
                "base_quat": quat,
                "q": values,
                "g": floats(g),
                "V": float(v),
                "com": floats(com),
                "com_J": floats(com_j),
                "frames": frames,
            }
        )
    return {
        "coordinates": coords,
        "mass": float(sum(i.mass for i in model.inertias)),
        "frames": FRAMES[file],
        "configs": configs,
    }


def main():
    out = {
        "generator": "tests/robots/corpus/pinocchio_floating_oracle.py",
        "pinocchio": pin.__version__,
        "numpy": np.__version__,
        "python": sys.version.split()[0],
        "configs": CONFIGS,
        "robots": {f: robot(f) for f in sorted(FRAMES)},
    }
    with open(os.path.join(HERE, "pinocchio_floating.json"), "w") as fh:
        json.dump(out, fh, separators=(",", ":"))
        fh.write("\n")
    for f, r in out["robots"].items():
        print(f, len(r["coordinates"]), "coordinates,", len(r["frames"]), "frames")


main()
