#!/usr/bin/env python3
"""Reference optima of the contact force problems, by cvxpy (not run in CI).

Writes contact_cvxpy.json beside this file: the cases (contacts, load, joint rows) and, for
each objective and each cone model ("exact": second-order cones; "pyramid": the inscribed
pyramid |f.t_k| <= mu/sqrt(2) f_n), the optimum found by cvxpy with Clarabel and with a second
solver (SCS for cones, HiGHS for the pyramid LPs). tests/contact_cvxpy.rs reads it.

    pip install cvxpy        # 1.9.3 here, with clarabel 0.11.1, scs 3.3.2, highspy 1.16.0
    python3 statics-runtime/tests/data/contact_cvxpy.py

Conventions are the crate's (statics_runtime::contact): forces are exerted by the robot,
normals are the environment's outward normals, the load is the total contact wrench about
the world origin, a sole is its four corners.
"""
import json
import math
import os
import sys

import cvxpy as cp
import numpy as np

G = 9.81
INSCRIBED = 1.0 / math.sqrt(2.0)


def tangent_basis(n):
    """The crate's tangent_basis: from the world axis least aligned with n."""
    a = np.abs(n)
    if a[0] <= a[1] and a[0] <= a[2]:
        axis = np.array([1.0, 0, 0])
    elif a[1] <= a[2]:
        axis = np.array([0, 1.0, 0])
    else:
        axis = np.array([0, 0, 1.0])
    t1 = axis - n * n.dot(axis)
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def rot_y(theta):
    c, s = math.cos(theta), math.sin(theta)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rot_z(theta):
    c, s = math.cos(theta), math.sin(theta)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def gravity_load(mass, com):
    w = np.array([0, 0, -G * mass])
    return list(w) + list(np.cross(np.array(com), w))


def point(p, n, mu):
    return {"kind": "point", "position": p, "normal": n, "mu": mu}


def sole(c, r, x, y, mu):
    return {"kind": "sole", "center": c, "rotation": r, "half_length": x, "half_width": y, "mu": mu}


def cases():
    theta = 0.3
    out = []
    out.append({
        "name": "box on a 0.3 rad slope (sole)",
        "contacts": [sole([0, 0, 0], rot_y(theta), 0.2, 0.15, 0.6)],
        "load": gravity_load(50.0, list(np.array(rot_y(theta)) @ np.array([0, 0, 0.1]))),
        "objectives": ["min_normal_force", "max_margin:inf", "min_force_squared"],
    })
    out.append({
        "name": "two-finger squeeze of 0.5 kg",
        "contacts": [point([-0.03, 0, 0], [-1, 0, 0], 0.4), point([0.03, 0, 0], [1, 0, 0], 0.4)],
        "load": [0, 0, 0.5 * G, 0, 0, 0],
        "objectives": ["min_normal_force", "min_force_squared", "max_margin:20"],
    })
    rng = np.random.default_rng(5)
    feet = []
    for (x, y) in [(0.3, 0.2), (0.3, -0.2), (-0.3, 0.2), (-0.3, -0.2)]:
        n = [float(v) for v in [0.3 * rng.uniform(-1, 1), 0.3 * rng.uniform(-1, 1), 1.0]]
        feet.append(point([x, y, float(0.04 * rng.uniform(-1, 1))], n, float(0.5 + 0.2 * rng.uniform(-1, 1))))
    out.append({
        "name": "quadruped, 4 feet on uneven ground",
        "contacts": feet,
        "load": gravity_load(12.0, [0.03, -0.02, 0.4]),
        "objectives": ["min_normal_force", "max_margin:200", "min_force_squared"],
    })
    out.append({
        "name": "humanoid, 2 soles, one on a ramp",
        "contacts": [
            sole([0.05, 0.1, 0.0], rot_z(0.2), 0.11, 0.06, 0.7),
            sole([-0.05, -0.12, 0.03], np.array(rot_y(-0.15)).dot(np.array(rot_z(-0.1))).tolist(), 0.11, 0.06, 0.7),
        ],
        "load": gravity_load(60.0, [0.01, 0.0, 0.9]),
        "objectives": ["min_normal_force", "max_margin:700", "min_force_squared"],
    })
    p = np.array([0.5, 0, -0.8])
    v = np.cross([0, 1.0, 0], p)
    out.append({
        "name": "one-joint leg on two feet, effort limit",
        "contacts": [point([0.5, 0, -0.8], [0, 0, 1], 0.6), point([-0.5, 0, -0.8], [0, 0, 1], 0.6)],
        "load": gravity_load(10.0, [0.2, 0, 0]),
        "joints": {"tau0": [1.5], "limit": [30.0], "columns": [list(v) + [0, 1, 0], [0.0] * 6]},
        "objectives": ["min_normal_force", "min_force_squared", "min_torque_squared"],
    })
    return out


def force_points(contacts):
    """(contact index, world point, offset from the reference, normal, tangents, mu)."""
    pts = []
    for i, c in enumerate(contacts):
        if c["kind"] == "point":
            n = np.array(c["normal"], float)
            n /= np.linalg.norm(n)
            pts.append((i, np.array(c["position"], float), np.zeros(3), n, tangent_basis(n), c["mu"]))
        else:
            r = np.array(c["rotation"], float)
            ctr = np.array(c["center"], float)
            n, t = r[:, 2], (r[:, 0], r[:, 1])
            for sx, sy in [(1, 1), (1, -1), (-1, 1), (-1, -1)]:
                off = r @ np.array([sx * c["half_length"], sy * c["half_width"], 0.0])
                pts.append((i, ctr + off, off, n, t, c["mu"]))
    return pts


def solve(case, objective, model, solver):
    contacts = case["contacts"]
    pts = force_points(contacts)
    f = [cp.Variable(3) for _ in pts]
    t = cp.Variable() if objective.startswith("max_margin") else None
    cons = []
    total_f = sum(f)
    total_m = sum(cp.hstack([p[1][1] * fk[2] - p[1][2] * fk[1], p[1][2] * fk[0] - p[1][0] * fk[2],
                             p[1][0] * fk[1] - p[1][1] * fk[0]]) for p, fk in zip(pts, f))
    load = np.array(case["load"], float)
    cons += [total_f == load[:3], total_m == load[3:]]
    mup = INSCRIBED

    def cone(force, n, tan, mu, margin):
        fn = -n @ force
        if model == "exact":
            return [cp.norm(cp.hstack([tan[0] @ force, tan[1] @ force])) <= mu * fn - margin]
        m = margin * INSCRIBED
        return [tan[k] @ force * s <= mu * mup * fn - m for k in range(2) for s in (1, -1)]

    for i, c in enumerate(contacts):
        members = [k for k, p in enumerate(pts) if p[0] == i]
        is_point = c["kind"] == "point"
        for k in members:
            _, _, _, n, tan, mu = pts[k]
            cons += cone(f[k], n, tan, mu, t if (t is not None and is_point) else 0.0)
        if not is_point and t is not None:
            _, _, _, n, tan, mu = pts[members[0]]
            cons += cone(sum(f[k] for k in members), n, tan, mu, t)
    taus = []
    if "joints" in case:
        jr = case["joints"]
        nj = len(jr["tau0"])
        for j in range(nj):
            tau = jr["tau0"][j]
            for k, p in enumerate(pts):
                col = np.array(jr["columns"][p[0] * nj + j], float)
                g = col[:3] + np.cross(col[3:], p[2])
                tau = tau + g @ f[k]
            taus.append(tau)
            cons += [cp.abs(tau) <= jr["limit"][j]]
    if t is not None:
        cons += [t >= 0]
        cap = objective.split(":")[1]
        if cap != "inf":
            for i in range(len(contacts)):
                cons += [sum(-pts[k][3] @ f[k] for k in range(len(pts)) if pts[k][0] == i) <= float(cap)]
        goal = cp.Maximize(t)
    elif objective == "min_normal_force":
        goal = cp.Minimize(sum(-p[3] @ fk for p, fk in zip(pts, f)))
    elif objective == "min_force_squared":
        goal = cp.Minimize(sum(cp.sum_squares(fk) for fk in f))
    else:
        goal = cp.Minimize(sum(cp.square(tau) for tau in taus))
    prob = cp.Problem(goal, cons)
    prob.solve(solver=solver)
    return prob.status, float(prob.value)


def main():
    out = {
        "command": "python3 statics-runtime/tests/data/contact_cvxpy.py",
        "versions": {"python": sys.version.split()[0], "cvxpy": cp.__version__, "numpy": np.__version__,
                     "solvers": {s: getattr(__import__(m), "__version__", "?")
                                 for s, m in [("CLARABEL", "clarabel"), ("SCS", "scs"), ("HIGHS", "highspy")]}},
        "cases": [],
    }
    for case in cases():
        results = []
        for objective in case["objectives"]:
            for model in ["exact", "pyramid"]:
                linear = objective in ("min_normal_force",) or objective.startswith("max_margin")
                second = "HIGHS" if (model == "pyramid" and linear) else "SCS"
                s1, v1 = solve(case, objective, model, "CLARABEL")
                s2, v2 = solve(case, objective, model, second)
                results.append({"objective": objective, "model": model, "status": s1, "value": v1,
                                "second_solver": second, "second_status": s2, "second_value": v2})
                print(f"{case['name']:42s} {objective:18s} {model:8s} {s1:8s} {v1:.10g}  {second} {v2:.10g}")
        case = dict(case)
        case["results"] = results
        out["cases"].append(case)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "contact_cvxpy.json")
    with open(path, "w") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")


if __name__ == "__main__":
    main()
