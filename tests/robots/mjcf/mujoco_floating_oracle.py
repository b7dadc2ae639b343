#!/usr/bin/env python3
"""Reference values of the floating-base MJCF models from MuJoCo, written to
mujoco_floating.json.

Run outside CI (it needs MuJoCo from PyPI), from the workspace root:

    pip install mujoco==3.17.0 numpy
    python3 tests/robots/mjcf/mujoco_floating_oracle.py

For every model of FILES (a free joint on the root body, hinges and slides below it), read
byte-for-byte as shipped, MuJoCo compiles it and, at CONFIGS random configurations (the free
body at a random position in [-1, 1]^3 with a uniformly random orientation; a limited joint
uniform in its range, an unlimited hinge in ref +- pi, an unlimited slide in ref +- 0.5),
this script records, in constrained-statics' conventions (the base twist in base axes,
Jacobians in world axes; see the `floating` module of statics-runtime):

* the base pose: the free body's position and its orientation as a quaternion [x, y, z, w];
* q: the other joints' qpos, in MuJoCo's order;
* g = qfrc_bias at zero velocity (mj_forward), with the free joint's translational rows
  turned from world axes into base axes (MuJoCo's free joint moves the body origin in world
  axes and rotates it about its own axes; the rotational rows are already ours);
* V = -sum over bodies of body_mass * (gravity . xipos) (absolute: nothing is fixed);
* the whole robot's centre of mass (subtree_com of the root body) and its Jacobian
  (mj_jacSubtreeCom), columns turned as below;
* every body's (but the world's) and site's world position, rotation (row-major) and
  6 x nv Jacobian (mj_jacBody / mj_jacSite), with the free joint's translational columns
  multiplied by R_b (MuJoCo's columns are world-axes velocities of the origin, ours base-axes).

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
SEED = 20261217
FILES = [
    "gymnasium/ant.xml",
    "gymnasium/humanoid.xml",
    "synthetic/floating_legs.xml",
]


def name(m, kind, i, prefix):
    n = mujoco.mj_id2name(m, kind, i)
    return n if n else f"{prefix}{i}"


def random_quaternion(rng):
    """A uniformly random unit quaternion [w, x, y, z] (Shoemake)."""
    u1, u2, u3 = rng.random(), rng.random(), rng.random()
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    x, y = a * math.sin(2 * math.pi * u2), a * math.cos(2 * math.pi * u2)
    z, w = b * math.sin(2 * math.pi * u3), b * math.cos(2 * math.pi * u3)
    return [w, x, y, z]


def sample(m, rng):
    q = m.qpos0.copy()
    for j in range(m.njnt):
        a = m.jnt_qposadr[j]
        t = m.jnt_type[j]
        if t == mujoco.mjtJoint.mjJNT_FREE:
            q[a : a + 3] = [rng.uniform(-1, 1) for _ in range(3)]
            q[a + 3 : a + 7] = random_quaternion(rng)
        elif m.jnt_limited[j]:
            lo, hi = m.jnt_range[j]
            q[a] = rng.uniform(lo, hi)
        elif t == mujoco.mjtJoint.mjJNT_HINGE:
            q[a] += rng.uniform(-math.pi, math.pi)
        else:
            q[a] += rng.uniform(-0.5, 0.5)
    return q


def ours(jac, rot):
    """A 3 x nv MuJoCo Jacobian with the free joint's (first) translational columns in base
    axes: J_v R_b."""
    out = jac.copy()
    out[:, 0:3] = jac[:, 0:3] @ rot
    return out


def frames(m, d, rot):
    out = {}
    jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    for b in range(1, m.nbody):
        mujoco.mj_jacBody(m, d, jp, jr, b)
        out[name(m, mujoco.mjtObj.mjOBJ_BODY, b, "body")] = {
            "p": d.xpos[b].tolist(),
            "R": d.xmat[b].tolist(),
            "J": np.vstack([ours(jp, rot), ours(jr, rot)]).ravel().tolist(),
        }
    for s in range(m.nsite):
        mujoco.mj_jacSite(m, d, jp, jr, s)
        out[name(m, mujoco.mjtObj.mjOBJ_SITE, s, "site")] = {
            "p": d.site_xpos[s].tolist(),
            "R": d.site_xmat[s].tolist(),
            "J": np.vstack([ours(jp, rot), ours(jr, rot)]).ravel().tolist(),
        }
    return out


def model(path, rng):
    m = mujoco.MjModel.from_xml_path(path)
    assert m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE and m.jnt_bodyid[0] == 1, "a free root body"
    assert m.nq == m.nv + 1 == m.njnt + 6, "one free joint, then hinges and slides"
    d = mujoco.MjData(m)
    entry = {
        "coordinates": [name(m, mujoco.mjtObj.mjOBJ_JOINT, j, "joint") for j in range(1, m.njnt)],
        "mass": float(sum(m.body_mass)),
        "configs": [],
    }
    g = m.opt.gravity
    for _ in range(CONFIGS):
        d.qpos[:] = sample(m, rng)
        d.qvel[:] = 0
        mujoco.mj_forward(m, d)
        rot = d.xmat[1].reshape(3, 3)
        bias = d.qfrc_bias.copy()
        bias[0:3] = rot.T @ bias[0:3]
        jc = np.zeros((3, m.nv))
        mujoco.mj_jacSubtreeCom(m, d, jc, 1)
        w, x, y, z = d.qpos[3:7]
        entry["configs"].append(
            {
                "base_p": d.qpos[0:3].tolist(),
                "base_quat": [x, y, z, w],
                "q": d.qpos[7:].tolist(),
                "g": bias.tolist(),
                "V": -sum(m.body_mass[b] * float(np.dot(g, d.xipos[b])) for b in range(m.nbody)),
                "com": d.subtree_com[1].tolist(),
                "com_J": ours(jc, rot).ravel().tolist(),
                "frames": frames(m, d, rot),
            }
        )
    return entry


def main():
    rng = random.Random(SEED)
    out = {
        "command": "python3 tests/robots/mjcf/mujoco_floating_oracle.py",
        "mujoco": mujoco.__version__,
        "numpy": np.__version__,
        "python": sys.version.split()[0],
        "seed": SEED,
        "models": {f: model(os.path.join(HERE, f), rng) for f in FILES},
    }
    with open(os.path.join(HERE, "mujoco_floating.json"), "w") as fh:
        fh.write(json.dumps(out, separators=(",", ":")) + "\n")


if __name__ == "__main__":
    main()
