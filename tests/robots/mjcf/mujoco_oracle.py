#!/usr/bin/env python3
"""Reference values of the MJCF corpus from MuJoCo, written to mujoco.json.

Run outside CI (it needs MuJoCo from PyPI), from the workspace root:

    pip install mujoco==3.17.0 numpy
    python3 tests/robots/mjcf/mujoco_oracle.py

For every model of FILES, read byte-for-byte as shipped (with the files it includes),
MuJoCo compiles it (`MjModel.from_xml_path`) and, at CONFIGS random configurations (a
limited joint uniform in its range, an unlimited hinge in ref +- pi, an unlimited slide in
ref +- 0.5), this script records:

* the coordinates: MuJoCo's joints in its order (qpos, which includes each joint's `ref`:
  the body is drawn as the file draws it at qpos = ref = qpos0), qpos0, and the range of
  the limited ones;
* g(q) = qfrc_bias with zero velocity (mj_forward), the gravity torque dV/dq;
* V(q) - V(q_0), with V = -sum over bodies of body_mass * (gravity . xipos) (gravity zero
  under <flag gravity="disable"/>), from MuJoCo's
  compiled masses and centres of mass (mj_energyPos would add joint springs);
* for a model with <equality> constraints, their residuals (efc_pos of the equality rows,
  in MuJoCo's order: 3 per connect, 6 per weld, 1 per joint coupling);
* at every one of the FRAME_CONFIGS (all 50) configurations, every body's (but the world's) and site's
  world position, rotation (row-major) and 6 x nv Jacobian in world axes at its origin
  (mj_jacBody / mj_jacSite: rows 0-2 linear, 3-5 angular velocity); unnamed bodies and
  sites are named `body<id>` and `site<id>` as the derive names them.

Values are written as Python's shortest round-trip repr (exact doubles).
"""

import json
import math
import os
import random
import sys

import mujoco
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIGS = 50
FRAME_CONFIGS = 50
SEED = 20261216
FILES = [
    "gymnasium/reacher.xml",
    "gymnasium/inverted_double_pendulum.xml",
    "gymnasium/walker2d.xml",
    "gymnasium/hopper.xml",
    "dm_control/acrobot.xml",
    "dm_control/cartpole.xml",
    "dm_control/finger.xml",
    "synthetic/oddities.xml",
    "synthetic/radians.xml",
]


def name(m, kind, i, prefix):
    n = mujoco.mj_id2name(m, kind, i)
    return n if n else f"{prefix}{i}"


def sample(m, rng):
    q = m.qpos0.copy()
    for j in range(m.njnt):
        a = m.jnt_qposadr[j]
        if m.jnt_limited[j]:
            lo, hi = m.jnt_range[j]
            q[a] = rng.uniform(lo, hi)
        elif m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE:
            q[a] += rng.uniform(-math.pi, math.pi)
        else:
            q[a] += rng.uniform(-0.5, 0.5)
    return q


def gravity(m):
    """The gravity MuJoCo applies: none under <flag gravity="disable"/>."""
    if m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_GRAVITY:
        return np.zeros(3)
    return m.opt.gravity


def potential(m, d):
    g = gravity(m)
    return -sum(m.body_mass[b] * float(np.dot(g, d.xipos[b])) for b in range(m.nbody))


def frames(m, d):
    out = {}
    jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    for b in range(1, m.nbody):
        mujoco.mj_jacBody(m, d, jp, jr, b)
        out[name(m, mujoco.mjtObj.mjOBJ_BODY, b, "body")] = {
            "p": d.xpos[b].tolist(),
            "R": d.xmat[b].tolist(),
            "J": np.vstack([jp, jr]).ravel().tolist(),
        }
    for s in range(m.nsite):
        mujoco.mj_jacSite(m, d, jp, jr, s)
        out[name(m, mujoco.mjtObj.mjOBJ_SITE, s, "site")] = {
            "p": d.site_xpos[s].tolist(),
            "R": d.site_xmat[s].tolist(),
            "J": np.vstack([jp, jr]).ravel().tolist(),
        }
    return out


def model(path, rng):
    m = mujoco.MjModel.from_xml_path(path)
    assert m.nq == m.nv == m.njnt, "hinge and slide joints only"
    d = mujoco.MjData(m)
    entry = {
        "coordinates": [name(m, mujoco.mjtObj.mjOBJ_JOINT, j, "joint") for j in range(m.njnt)],
        "qpos0": m.qpos0.tolist(),
        "limits": [m.jnt_range[j].tolist() if m.jnt_limited[j] else None for j in range(m.njnt)],
        "configs": [],
    }
    v0 = None
    for i in range(CONFIGS):
        d.qpos[:] = sample(m, rng)
        d.qvel[:] = 0
        mujoco.mj_forward(m, d)
        v = potential(m, d)
        v0 = v if v0 is None else v0
        c = {"q": d.qpos.tolist(), "dV": v - v0, "g": d.qfrc_bias.tolist()}
        if m.neq:
            rows = d.efc_type[: d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY
            c["phi"] = d.efc_pos[: d.nefc][rows].tolist()
        if i < FRAME_CONFIGS:
            c["frames"] = frames(m, d)
        entry["configs"].append(c)
    return entry


def main():
    rng = random.Random(SEED)
    out = {
        "command": "python3 tests/robots/mjcf/mujoco_oracle.py",
        "mujoco": mujoco.__version__,
        "numpy": np.__version__,
        "python": sys.version.split()[0],
        "seed": SEED,
        "models": {f: model(os.path.join(HERE, f), rng) for f in FILES},
    }
    text = json.dumps(out, separators=(",", ":"))
    # 17 significant digits: json writes Python's shortest round-trip repr already.
    with open(os.path.join(HERE, "mujoco.json"), "w") as fh:
        fh.write(text + "\n")


if __name__ == "__main__":
    main()
