#!/usr/bin/env python3
"""SymPy's straight-line code for the Panda's g(q) and hand-TCP Jacobian, as Rust.

The baseline of issue 16's "at least 2x faster than SymPy-cse straight-line code" target,
written the way a SymPy user would write it, independently of the derive:

* read `tests/robots/panda.urdf` with `xml.etree` (the same file the derive reads);
* build the forward kinematics symbolically: each joint is `T_origin(xyz, rpy) * T_joint(q)`,
  fixed joints folded in, `<mimic>` joints driven by their master coordinate
  (`multiplier * q + offset`), the root link welded to the world;
* `V(q) = -sum_i m_i gvec . c_i(q)` with `gvec = (0, 0, -9.81)` (the derive's default
  gravity: `statics-bench/src/panda.rs` declares none), `g(q) = dV/dq` by `sympy.diff`;
* the geometric Jacobian of `panda_hand_tcp` in world axes, rows [linear; angular]: the linear
  rows are `d p_tcp / dq` (`Matrix.jacobian`), the angular rows the world axes of the revolute
  joints on the TCP's path (times the mimic multiplier), zero for prismatic joints;
* `sympy.cse(exprs, optimizations='basic')` on g (8 expressions) and on the Jacobian (48
  expressions) separately (and again with SymPy's default, `sympy.cse(exprs)`: neither
  variant has fewer operations on both, so both are written and timed); cse temporaries that
  no output uses are dropped; the result is printed with SymPy's Rust printer, with the
  changes that are needed for the code to compile, be right and keep f64 precision:
  floats are printed in full (round-trip `repr`, not 15 digits), integers as `2.0` (SymPy
  prints `2`, an `i32`), integer powers as `x.powi(n)`, and products and sums by the generic
  code printer (SymPy 1.14's Rust printer drops the parentheses of a sum inside a product
  with a float: `0.5*q*(x - y)` prints as `0.5*q*x - y`, sympy/sympy issue 28418).

Constant rotations (the `rpy` of joint origins) are evaluated numerically and their entries
within 1e-14 of 0 or +-1 are set to exactly 0 or +-1 (the rounding noise of `1.5707963267948966`
for pi/2), as any user would before handing them to SymPy; other constants are SymPy `Float`s.

The coordinates are the non-fixed, non-mimic joints in depth-first order from the root
(children in document order), which for this file is panda_joint1..7, panda_finger_joint1 —
the test `statics-bench/tests/sympy_panda.rs` checks that this is the derive's `JOINT_NAMES`.

Run outside CI, from the repository root:

    python3 statics-bench/sympy/gen_panda_cse.py

It writes `statics-bench/src/sympy_panda.rs` (checked in) and is deterministic.
"""

import hashlib
import math
import os
import sys
import xml.etree.ElementTree as ET

import sympy as sp
from sympy.printing.rust import RustCodePrinter

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
URDF_REL = "tests/robots/panda.urdf"
OUT_REL = "statics-bench/src/sympy_panda.rs"
TCP = "panda_hand_tcp"
GRAVITY = (0.0, 0.0, -9.81)
SNAP = 1e-14
CSE_VARIANTS = (("", "basic"), ("_default", None))


def const(v):
    """A SymPy constant for a float from the file (exact 0, 1, -1 as integers)."""
    if v == 0.0:
        return sp.Integer(0)
    if v == 1.0:
        return sp.Integer(1)
    if v == -1.0:
        return sp.Integer(-1)
    return sp.Float(v)


def snap(v):
    for t in (0.0, 1.0, -1.0):
        if abs(v - t) < SNAP:
            return t
    return v


def floats(text, n=3):
    vals = [float(t) for t in (text or "").split()]
    if not vals:
        vals = [0.0] * n
    assert len(vals) == n, text
    return vals


def rpy_matrix(r, p, y):
    """URDF's Rz(y) Ry(p) Rx(r), numerically, snapped, as a SymPy matrix."""
    cr, sr = math.cos(r), math.sin(r)
    cp, sp_ = math.cos(p), math.sin(p)
    cy, sy = math.cos(y), math.sin(y)
    m = [
        [cy * cp, cy * sp_ * sr - sy * cr, cy * sp_ * cr + sy * sr],
        [sy * cp, sy * sp_ * sr + cy * cr, sy * sp_ * cr - cy * sr],
        [-sp_, cp * sr, cp * cr],
    ]
    return sp.Matrix([[const(snap(v)) for v in row] for row in m])


def axis_rotation(axis, angle):
    """Rotation by `angle` about the unit `axis` (Rodrigues)."""
    a = sp.Matrix(axis)
    c, s = sp.cos(angle), sp.sin(angle)
    k = sp.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return c * sp.eye(3) + s * k + (1 - c) * (a * a.T)


class Printer(RustCodePrinter):
    """SymPy's Rust printer, with full-precision floats and f64 integer literals.

    SymPy 1.14's `RustCodePrinter._print_Mul` / `_print_Add` wrap the factors of a product
    that has a float in an internal `TypeCast` without a precedence, and then drop the
    parentheses of a sum inside it: `0.5*q*(x - y)` prints as `0.5*q*x - y` (sympy/sympy
    issue 28418, fixed by PR 28467 after 1.14). The casts are not needed here (integers print
    as f64 literals), so products and sums are printed by the generic code printer, which
    parenthesises them.
    """

    def _print_Mul(self, expr):
        return super(RustCodePrinter, self)._print_Mul(expr)

    def _print_Add(self, expr, order=None):
        return super(RustCodePrinter, self)._print_Add(expr, order)

    def _print_Float(self, expr, _type=False):
        text = repr(float(expr))
        if "." not in text and "e" not in text and "inf" not in text and "nan" not in text:
            text += ".0"
        return text

    def _print_Integer(self, expr, _type=False):
        return "%d.0" % int(expr)

    def _print_Rational(self, expr):
        return "(%d.0 / %d.0)" % (expr.p, expr.q)

    def _print_Pow(self, expr):
        if expr.exp.is_Integer:
            n = int(expr.exp)
            base = self.parenthesize(expr.base, 1000)
            if n == -1:
                return "(1.0 / %s)" % base
            return "%s.powi(%d)" % (base, n)
        if expr.exp == sp.Rational(1, 2):
            return "%s.sqrt()" % self.parenthesize(expr.base, 1000)
        return super()._print_Pow(expr)


PRINTER = Printer({"strict": False})


def rust(expr):
    return PRINTER.doprint(expr)


def op_counts(replacements, reduced):
    """Operation counts of SymPy's output (`count_ops(visual=True)`, summed)."""
    total = {}
    for e in [r for _, r in replacements] + list(reduced):
        v = sp.count_ops(e, visual=True)
        if v == 0:
            continue
        for term in sp.Add.make_args(v):
            coeff, sym = term.as_coeff_Mul()
            total[str(sym)] = total.get(str(sym), 0) + int(coeff)
    return dict(sorted(total.items()))


def live(replacements, reduced):
    """The cse temporaries the outputs use (SymPy's default cse leaves a few unused ones,
    which the compiler would drop and `count_ops` would count), and how many were dropped."""
    needed = set()
    for e in reduced:
        needed |= e.free_symbols
    kept = []
    for sym, e in reversed(replacements):
        if sym in needed:
            kept.append((sym, e))
            needed |= e.free_symbols
    kept.reverse()
    return kept, len(replacements) - len(kept)


def load(path):
    robot = ET.parse(path).getroot()
    links = {}
    for link in robot.findall("link"):
        inertial = link.find("inertial")
        if inertial is None:
            links[link.get("name")] = None
            continue
        origin = inertial.find("origin")
        xyz = floats(origin.get("xyz") if origin is not None else None)
        mass = float(inertial.find("mass").get("value"))
        links[link.get("name")] = (mass, xyz)
    joints = []
    for j in robot.findall("joint"):
        origin = j.find("origin")
        axis = j.find("axis")
        mimic = j.find("mimic")
        limit = j.find("limit")
        joints.append(
            {
                "name": j.get("name"),
                "type": j.get("type"),
                "parent": j.find("parent").get("link"),
                "child": j.find("child").get("link"),
                "xyz": floats(origin.get("xyz") if origin is not None else None),
                "rpy": floats(origin.get("rpy") if origin is not None else None),
                "axis": floats(axis.get("xyz")) if axis is not None else [1.0, 0.0, 0.0],
                "mimic": None
                if mimic is None
                else (
                    mimic.get("joint"),
                    float(mimic.get("multiplier", "1")),
                    float(mimic.get("offset", "0")),
                ),
                "limit": None
                if limit is None
                else (float(limit.get("lower", "0")), float(limit.get("upper", "0"))),
            }
        )
    return links, joints


def main():
    urdf_path = os.path.join(ROOT, URDF_REL)
    raw = open(urdf_path, "rb").read()
    sha = hashlib.sha256(raw).hexdigest()
    links, joints = load(urdf_path)

    children = {}
    for j in joints:
        children.setdefault(j["parent"], []).append(j)
    child_links = {j["child"] for j in joints}
    roots = [name for name in links if name not in child_links]
    assert len(roots) == 1, roots
    root = roots[0]

    # Coordinates: depth-first, children in document order.
    order = []

    def visit(link):
        for j in children.get(link, []):
            if j["type"] in ("revolute", "continuous", "prismatic") and j["mimic"] is None:
                order.append(j)
            visit(j["child"])

    visit(root)
    n = len(order)
    qs = sp.symbols("q0:%d" % n)
    coord = {j["name"]: qs[i] for i, j in enumerate(order)}
    by_name = {j["name"]: j for j in joints}

    def joint_value(j):
        """The joint's variable as (master coordinate index, multiplier, offset)."""
        if j["mimic"] is None:
            return order.index(j), 1.0, 0.0
        master, mult, off = j["mimic"]
        i, m0, o0 = joint_value(by_name[master])
        return i, mult * m0, mult * o0 + off

    # Poses in the world, and the world axes of the joints (for the angular Jacobian).
    rot = {root: sp.eye(3)}
    pos = {root: sp.zeros(3, 1)}
    path = {root: []}  # (coordinate index, multiplier, world axis) of the revolute ancestors

    def walk(link):
        for j in children.get(link, []):
            r0 = rot[link] * rpy_matrix(*j["rpy"])
            p0 = pos[link] + rot[link] * sp.Matrix([const(v) for v in j["xyz"]])
            axis = [const(snap(v)) for v in j["axis"]]
            along = path[link]
            if j["type"] == "fixed":
                r, p = r0, p0
            else:
                i, mult, off = joint_value(j)
                value = const(mult) * qs[i] + const(off)
                if j["type"] in ("revolute", "continuous"):
                    r, p = r0 * axis_rotation(axis, value), p0
                    along = along + [(i, mult, r0 * sp.Matrix(axis))]
                elif j["type"] == "prismatic":
                    r, p = r0, p0 + r0 * sp.Matrix(axis) * value
                else:
                    raise SystemExit("unsupported joint type %s" % j["type"])
            rot[j["child"]], pos[j["child"]], path[j["child"]] = r, p, along
            walk(j["child"])

    walk(root)

    # Potential of the weight and its gradient.
    gvec = sp.Matrix([const(v) for v in GRAVITY])
    potential = sp.Integer(0)
    for name, inertial in links.items():
        if inertial is None:
            continue
        mass, com = inertial
        c = pos[name] + rot[name] * sp.Matrix([const(v) for v in com])
        potential += -const(mass) * (gvec.T * c)[0]
    g = [sp.diff(potential, qi) for qi in qs]

    # Geometric Jacobian of the TCP, world axes.
    p_tcp = pos[TCP]
    linear = p_tcp.jacobian(sp.Matrix(qs))
    angular = sp.zeros(3, n)
    for i, mult, w in path[TCP]:
        angular[:, i] += const(mult) * w
    jac = linear.col_join(angular)

    names = [j["name"] for j in order]
    limits = [j["limit"] for j in order]

    # Two variants of cse: `optimizations='basic'` (the headline functions) and SymPy's
    # default (`optimizations=None`, suffix `_default`). Neither is better on both: the bench
    # times both, and the target is against the faster.
    variants = []
    dead = {}
    for suffix, opt in CSE_VARIANTS:
        g_rep, g_red = sp.cse(g, optimizations=opt)
        j_rep, j_red = sp.cse(list(jac), optimizations=opt)  # row-major
        g_rep, dead["gravity_torque_sympy" + suffix] = live(g_rep, g_red)
        j_rep, dead["hand_tcp_jacobian_sympy" + suffix] = live(j_rep, j_red)
        variants.append((suffix, opt, (g_rep, g_red), (j_rep, j_red)))

    def body(rep, red):
        lines = []
        used = set()
        for e in [r for _, r in rep] + list(red):
            used |= e.free_symbols
        for i, qi in enumerate(qs):
            if qi in used:
                lines.append("    let %s = q[%d];" % (qi, i))
        for sym, e in rep:
            lines.append("    let %s = %s;" % (sym, rust(e)))
        return lines

    def counts_text(ops):
        return ", ".join("%s %d" % (k, v) for k, v in ops.items())

    out = []
    out.append("// @generated by statics-bench/sympy/gen_panda_cse.py — do not edit by hand.")
    out.append("//")
    out.append("// SymPy %s (Python %d.%d): `sympy.cse(exprs, optimizations='basic')` (functions"
               % (sp.__version__, sys.version_info[0], sys.version_info[1]))
    out.append("// `*_sympy`) and `sympy.cse(exprs)` (SymPy's default, `*_sympy_default`), printed with")
    out.append("// SymPy's Rust printer (floats in full, integers as f64 literals, integer powers as `powi`).")
    out.append("// Command (from the repository root): python3 statics-bench/sympy/gen_panda_cse.py")
    out.append("// URDF: %s, SHA-256 %s" % (URDF_REL, sha))
    out.append("// Gravity (0, 0, -9.81) m/s^2; Jacobian frame: %s, rows [linear; angular], world axes." % TCP)
    out.append("// Operation counts (`sympy.count_ops`, summed over the cse replacements and outputs):")
    counts = []
    for suffix, opt, (g_rep, g_red), (j_rep, j_red) in variants:
        for fname, rep, red in (("gravity_torque_sympy" + suffix, g_rep, g_red),
                                ("hand_tcp_jacobian_sympy" + suffix, j_rep, j_red)):
            ops = op_counts(rep, red)
            counts.append((fname, len(rep), ops))
            out.append("//   %s: %d cse temporaries (%d unused ones dropped); %s"
                       % (fname, len(rep), dead[fname], counts_text(ops)))
    out.append("")
    out.append("use nalgebra::{ArrayStorage, SMatrix, SVector};")
    out.append("")
    out.append("/// The coordinates of the SymPy functions, in the order of `q` (depth-first from the root).")
    out.append("pub const JOINT_NAMES: [&str; %d] = [%s];" % (n, ", ".join('"%s"' % s for s in names)))
    out.append("")
    out.append("/// The limits (lower, upper) of each coordinate, from the URDF.")
    out.append("pub const JOINT_LIMITS: [(f64, f64); %d] = [%s];"
               % (n, ", ".join("(%r, %r)" % lim for lim in limits)))
    out.append("")
    out.append("/// SHA-256 of the URDF the functions were generated from.")
    out.append('pub const URDF_SHA256: &str = "%s";' % sha)
    out.append("")
    out.append("/// Operation counts of SymPy's output (`sympy.count_ops`, summed over the cse temporaries")
    out.append("/// and the outputs): (function, cse temporaries, [(operation, count)]).")
    out.append("pub const OPERATION_COUNTS: [(&str, usize, &[(&str, u32)]); %d] = [" % len(counts))
    for fname, temps, ops in counts:
        out.append('    ("%s", %d, &[%s]),'
                   % (fname, temps, ", ".join('("%s", %d)' % kv for kv in ops.items())))
    out.append("];")
    for suffix, opt, (g_rep, g_red), (j_rep, j_red) in variants:
        how = "optimizations=%r" % opt if opt else "SymPy's default optimizations"
        out.append("")
        out.append("/// Gravity torque `g(q) = dV/dq`, N·m or N, from SymPy's cse (%s)." % how)
        out.append("#[inline]")
        out.append("pub fn gravity_torque_sympy%s(q: &SVector<f64, %d>) -> SVector<f64, %d> {"
                   % (suffix, n, n))
        out += body(g_rep, g_red)
        out.append("    SVector::from_array_storage(ArrayStorage([[")
        for e in g_red:
            out.append("        %s," % rust(e))
        out.append("    ]]))")
        out.append("}")
        out.append("")
        out.append("/// Geometric Jacobian of `%s`, rows [linear; angular], world axes, from SymPy's" % TCP)
        out.append("/// cse (%s)." % how)
        out.append("#[inline]")
        out.append("pub fn hand_tcp_jacobian_sympy%s(q: &SVector<f64, %d>) -> SMatrix<f64, 6, %d> {"
                   % (suffix, n, n))
        out += body(j_rep, j_red)
        out.append("    // Column-major storage: column c holds entries c, n + c, ... of the row-major list.")
        out.append("    SMatrix::from_array_storage(ArrayStorage([")
        for c in range(n):
            out.append("        [")
            for r in range(6):
                out.append("            %s," % rust(j_red[r * n + c]))
            out.append("        ],")
        out.append("    ]))")
        out.append("}")
    out.append("")

    text = "\n".join(out)
    with open(os.path.join(ROOT, OUT_REL), "w", encoding="utf-8") as f:
        f.write(text)
    print("wrote %s" % OUT_REL)
    for fname, temps, ops in counts:
        print("  %s: %d temporaries, %s" % (fname, temps, counts_text(ops)))


if __name__ == "__main__":
    # SymPy's cse walks sets of expressions: fix Python's string hashing so that two runs
    # write the same file.
    if os.environ.get("PYTHONHASHSEED") != "0":
        os.environ["PYTHONHASHSEED"] = "0"
        os.execv(sys.executable, [sys.executable] + sys.argv)
    main()
