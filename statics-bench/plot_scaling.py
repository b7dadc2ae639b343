#!/usr/bin/env python3
"""Draws docs/scaling.svg from the CSV files of the scaling benchmark and expansion_time.py.

No dependencies (a small SVG writer): three log-log panels against the number of joints n,
(a) time per call, (b) operation counts of the generated code, (c) the derive's cost at
compile time, each series labelled with its fitted exponent (least-squares slope of log y
against log n over the points with n >= 8; over all n if fewer than two).

    python3 statics-bench/plot_scaling.py [--scaling results/scaling.csv]
        [--expansion results/expansion.csv] [--out ../docs/scaling.svg]
"""

import argparse
import csv
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]


def read(path):
    if not path or not os.path.exists(path):
        return []
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def number(s):
    try:
        v = float(s)
        return v if math.isfinite(v) and v > 0 else None
    except (TypeError, ValueError):
        return None


def series(rows, key, x="n"):
    pts = []
    for r in rows:
        n, y = number(r.get(x)), number(r.get(key))
        if n is not None and y is not None:
            pts.append((n, y))
    return pts


def slope(pts):
    use = [p for p in pts if p[0] >= 8]
    if len(use) < 2:
        use = pts
    if len(use) < 2:
        return None
    lx = [math.log(p[0]) for p in use]
    ly = [math.log(p[1]) for p in use]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    sxx = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx if sxx else None


class Panel:
    def __init__(self, x0, y0, w, h, title, ylabel):
        self.x0, self.y0, self.w, self.h = x0, y0, w, h
        self.title, self.ylabel = title, ylabel
        self.lines = []

    def add(self, label, pts, dashed=False):
        if pts:
            self.lines.append((label, sorted(pts), dashed))

    def svg(self):
        out = []
        xs = [p[0] for _, pts, _ in self.lines for p in pts] or [2, 48]
        ys = [p[1] for _, pts, _ in self.lines for p in pts] or [1, 10]
        lx0, lx1 = math.log10(min(xs)), math.log10(max(xs))
        ly0, ly1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
        if ly1 == ly0:
            ly1 += 1
        px = lambda v: self.x0 + (math.log10(v) - lx0) / (lx1 - lx0 or 1) * self.w
        py = lambda v: self.y0 + self.h - (math.log10(v) - ly0) / (ly1 - ly0) * self.h
        out.append(f'<rect x="{self.x0}" y="{self.y0}" width="{self.w}" height="{self.h}" '
                   'fill="none" stroke="#444"/>')
        out.append(f'<text x="{self.x0 + self.w / 2}" y="{self.y0 - 12}" text-anchor="middle" '
                   f'font-weight="bold">{self.title}</text>')
        for e in range(ly0, ly1 + 1):
            y = py(10 ** e)
            out.append(f'<line x1="{self.x0}" y1="{y:.1f}" x2="{self.x0 + self.w}" y2="{y:.1f}" '
                       'stroke="#ddd"/>')
            out.append(f'<text x="{self.x0 - 6}" y="{y + 4:.1f}" text-anchor="end">1e{e}</text>')
        for n in sorted(set(xs)):
            x = px(n)
            out.append(f'<line x1="{x:.1f}" y1="{self.y0}" x2="{x:.1f}" y2="{self.y0 + self.h}" '
                       'stroke="#eee"/>')
            out.append(f'<text x="{x:.1f}" y="{self.y0 + self.h + 16}" '
                       f'text-anchor="middle">{int(n)}</text>')
        out.append(f'<text x="{self.x0 + self.w / 2}" y="{self.y0 + self.h + 34}" '
                   'text-anchor="middle">joints n (log)</text>')
        out.append(f'<text x="{self.x0 - 46}" y="{self.y0 + self.h / 2}" text-anchor="middle" '
                   f'transform="rotate(-90 {self.x0 - 46} {self.y0 + self.h / 2})">'
                   f'{self.ylabel}</text>')
        for k, (label, pts, dashed) in enumerate(self.lines):
            color = COLORS[k % len(COLORS)]
            path = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in pts)
            dash = ' stroke-dasharray="5,4"' if dashed else ""
            out.append(f'<polyline points="{path}" fill="none" stroke="{color}" '
                       f'stroke-width="2"{dash}/>')
            for x, y in pts:
                out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{color}"/>')
            s = slope(pts)
            text = f"{label}: n^{s:.2f}" if s is not None else label
            ly = self.y0 + 14 + 15 * k
            out.append(f'<line x1="{self.x0 + 8}" y1="{ly - 4}" x2="{self.x0 + 26}" '
                       f'y2="{ly - 4}" stroke="{color}" stroke-width="2"{dash}/>')
            out.append(f'<text x="{self.x0 + 30}" y="{ly}">{text}</text>')
        return "\n".join(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scaling", default=os.path.join(HERE, "results", "scaling.csv"))
    ap.add_argument("--expansion", default=os.path.join(HERE, "results", "expansion.csv"))
    ap.add_argument("--out", default=os.path.join(HERE, "..", "docs", "scaling.svg"))
    args = ap.parse_args()
    rows = read(args.scaling)
    exp = read(args.expansion)

    a = Panel(80, 50, 380, 300, "(a) time per call, ns", "ns (log)")
    a.add("generated g(q)", series(rows, "generated_g_ns"))
    a.add("generated 6xn J", series(rows, "generated_jac_ns"))
    a.add("dynibo g(q)", series(rows, "dynibo_g_ns"), dashed=True)
    a.add("dynibo J", series(rows, "dynibo_jac_ns"), dashed=True)
    a.add("reference g(q)", series(rows, "reference_g_ns"), dashed=True)

    b = Panel(560, 50, 380, 300, "(b) generated operations", "arithmetic operations (log)")
    b.add("gravity_torque", series(rows, "g_arith"))
    b.add("frame_jacobian(last)", series(rows, "jac_arith"))
    b.add("frame_jacobian, all frames", series(rows, "all_jac_arith"), dashed=True)
    b.add("gravity_stiffness", series(rows, "stiffness_arith"), dashed=True)

    c = Panel(1040, 50, 380, 300, "(c) derive at compile time", "seconds (log)")
    c.add("expansion (-Z time-passes)", series(exp, "expand_s"))
    c.add("cargo check, CPU", series(exp, "derive_check_cpu_s"))

    body = "\n".join(p.svg() for p in (a, b, c))
    svg = (
        '<svg xmlns="http://www.w3.org/2000/svg" width="1460" height="420" '
        'font-family="sans-serif" font-size="11">\n'
        '<rect width="100%" height="100%" fill="white"/>\n'
        f"{body}\n"
        '<text x="80" y="410" fill="#555">Serial chains with random axes and origins '
        "(statics-bench/robots). Exponents: least-squares slopes over n &gt;= 8. "
        "Generated Jacobians above n = 16 do not compile in 17 GB (docs/performance.md).</text>\n"
        "</svg>\n"
    )
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as f:
        f.write(svg)
    print(f"wrote {args.out}")
    for p in (a, b, c):
        for label, pts, _ in p.lines:
            s = slope(pts)
            print(f"  {p.title} / {label}: exponent {s:.2f}" if s is not None else f"  {label}: -")


if __name__ == "__main__":
    main()
