#!/usr/bin/env python3
"""Reference values of the corpus robots from Pinocchio, written to pinocchio.json.

Run outside CI (it needs Pinocchio from PyPI), from the workspace root:

    pip install pin==4.1.0
    python3 tests/robots/corpus/pinocchio_oracle.py

For every URDF file of this folder, read byte-for-byte as shipped, Pinocchio builds a
fixed-base model (`buildModelFromUrdf`) and, at CONFIGS random configurations within the
file's limits (continuous joints in [-pi, pi]), this script records:

* the coordinates: the moving joints that do not mimic another, with their values, and their
  limits as Pinocchio reads them (lower, upper, effort, velocity; no range for continuous
  joints, which Pinocchio stores as a unit complex number);
* V(q) - V(q_0): Pinocchio leaves bodies welded to the world out of its potential energy,
  so only differences are comparable;
* g(q) = computeGeneralizedGravity, and for every link (a BODY frame) its world position,
  rotation (row-major) and the 6 x n Jacobian in world axes at its origin
  (computeFrameJacobian with LOCAL_WORLD_ALIGNED: rows 0-2 linear, 3-5 angular velocity).

Pinocchio treats a <mimic> joint as a joint of its own; the script sets its value to
`multiplier * q_source + offset` and reduces g and the Jacobians to the independent
coordinates by the chain rule (g_c = sum over joints moved by c of their multiplier times
their gravity torque; likewise for Jacobian columns). V and g are written for all CONFIGS
configurations, the frames' poses and Jacobians for the first FRAME_CONFIGS only, to keep the
file small (the CI test checks every frame on all CONFIGS configurations against
statics-reference as well). Values are written with 17 significant digits.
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
FRAME_CONFIGS = 10
SEED = 20261216


def mimics(path):
    """joint -> (source, multiplier, offset) for the <mimic> joints that move."""
    out = {}
    for j in ET.parse(path).getroot().iter("joint"):
        m = j.find("mimic")
        if m is not None and j.get("type") != "fixed":
            out[j.get("name")] = (
                m.get("joint"),
                float(m.get("multiplier", "1")),
                float(m.get("offset", "0")),
            )
    return out


def num(x):
    return float(f"{x:.17g}")


def robot(path):
    model = pin.buildModelFromUrdf(path)
    data = model.createData()
    mim = mimics(path)
    joints = [model.names[i] for i in range(1, model.njoints)]
    coords = [j for j in joints if j not in mim]

    def resolve(name):
        """(coordinate, multiplier, offset) that drives joint `name`."""
        k, b = 1.0, 0.0
        while name in mim:
            src, m, o = mim[name]
            b += k * o
            k *= m
            name = src
        return name, k, b

    drive = {j: resolve(j) for j in joints}
    nv = model.nv
    # T: pinocchio velocity index -> coordinate index, with the multiplier.
    T = np.zeros((nv, len(coords)))
    for j in joints:
        c, k, _ = drive[j]
        T[model.joints[model.getJointId(j)].idx_v, coords.index(c)] += k
    links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    rng = random.Random(SEED + len(os.path.basename(path)))
    configs = []
    v0 = None
    for i in range(CONFIGS):
        values = {}
        for c in coords:
            jid = model.getJointId(c)
            iq = model.joints[jid].idx_q
            nq = model.joints[jid].nq
            lo, hi = model.lowerPositionLimit[iq], model.upperPositionLimit[iq]
            if nq == 2 or not (math.isfinite(lo) and math.isfinite(hi)) or hi - lo > 2 * math.pi:
                lo, hi = -math.pi, math.pi
            values[c] = rng.uniform(lo, hi)
        q = pin.neutral(model)
        for j in joints:
            c, k, b = drive[j]
            x = k * values[c] + b
            jid = model.getJointId(j)
            iq = model.joints[jid].idx_q
            if model.joints[jid].nq == 2:
                q[iq], q[iq + 1] = math.cos(x), math.sin(x)
            else:
                q[iq] = x
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        v = pin.computePotentialEnergy(model, data, q)
        if v0 is None:
            v0 = v
        g = T.T @ pin.computeGeneralizedGravity(model, data, q)
        frames = {}
        for name in links if i < FRAME_CONFIGS else []:
            fid = model.getFrameId(name, pin.FrameType.BODY)
            oMf = data.oMf[fid]
            J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED) @ T
            frames[name] = {
                "p": [num(x) for x in oMf.translation],
                "R": [num(x) for x in oMf.rotation.reshape(-1)],
                "J": [num(x) for x in J.reshape(-1)],
            }
        configs.append(
            {
                "q": [num(values[c]) for c in coords],
                "dV": num(v - v0),
                "g": [num(x) for x in g],
                "frames": frames,
            }
        )
    limits = []
    for c in coords:
        jid = model.getJointId(c)
        iq, iv = model.joints[jid].idx_q, model.joints[jid].idx_v
        rotary = model.joints[jid].nq == 2  # continuous: (cos, sin), no range
        limits.append(
            [
                None if rotary else num(model.lowerPositionLimit[iq]),
                None if rotary else num(model.upperPositionLimit[iq]),
                num(model.effortLimit[iv]),
                num(model.velocityLimit[iv]),
            ]
        )
    return {"coordinates": coords, "limits": limits, "configs": configs}


def main():
    files = sorted(f for f in os.listdir(HERE) if f.endswith(".urdf"))
    out = {
        "generator": "tests/robots/corpus/pinocchio_oracle.py",
        "pinocchio": pin.__version__,
        "numpy": np.__version__,
        "python": sys.version.split()[0],
        "configs": CONFIGS,
        "robots": {f: robot(os.path.join(HERE, f)) for f in files},
    }
    with open(os.path.join(HERE, "pinocchio.json"), "w") as fh:
        json.dump(out, fh, separators=(",", ":"))
        fh.write("\n")
    for f, r in out["robots"].items():
        print(f, len(r["coordinates"]), "coordinates,", len(r["configs"][0]["frames"]), "frames")


main()
