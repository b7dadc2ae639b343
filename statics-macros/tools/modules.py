#!/usr/bin/env python3
"""The module graph of statics-macros: which module uses which (`use` items and paths in the
code: `crate::...`, `super::...`, and a child module's `child::...`), whether any of them
form a cycle (a parent that calls its child counts: types that a stage's children share live
in a child module, not in the `mod.rs`), and whether a stage uses a later one; with
`--longest N`, the N longest functions.

    python3 statics-macros/tools/modules.py              # edges, cycles, stage order
    python3 statics-macros/tools/modules.py --longest 5  # also the five longest functions

Stages, earliest first (a module may import from its own stage and from earlier ones):
shared helpers (ctxt, geometry) < parse < urdf, mjcf, model < check, sym < kinematics,
recursive (the loops' numeric tables, from the model alone) < statics, regressor < emit. `src/tests/` (compiled only for `cargo test`) is left out. Exits 1 on a cycle or an
import against the stage order.
"""

import os
import re
import sys

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src")
STAGE = {"ctxt": 0, "geometry": 0, "parse": 1, "urdf": 2, "mjcf": 2, "model": 2, "check": 3, "sym": 3,
         "kinematics": 4, "recursive": 4, "regressor": 5, "statics": 5, "emit": 6}


def modules():
    """Module path (tuple) -> file, for every file of the crate outside tests/."""
    out = {}
    for dirpath, _, files in os.walk(SRC):
        rel = os.path.relpath(dirpath, SRC)
        parts = [] if rel == "." else rel.split(os.sep)
        if parts[:1] == ["tests"]:
            continue
        for f in files:
            if not f.endswith(".rs"):
                continue
            name = f[:-3]
            path = tuple(parts) if name == "mod" else tuple(parts + [name])
            if path == ("lib",):
                path = ()
            out[path] = os.path.join(dirpath, f)
    return out


def strip(text):
    """The code without comments, strings and `#[cfg(test)]` items."""
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r'"(\\.|[^"\\])*"', '""', text)
    return re.sub(r"#\[cfg\(test\)\]\s*(pub(\([^)]*\))?\s+)?(mod|use)\s[^;{]*;", "", text)


def expand_use(tree):
    """`a::{b, c::{d}}` -> ['a::b', 'a::c::d']."""
    tree = tree.replace(" ", "").replace("\n", "")
    m = re.match(r"^(.*?)::\{(.*)\}$", tree)
    if not m:
        return [tree]
    head, body = m.group(1), m.group(2)
    parts, depth, cur = [], 0, ""
    for ch in body:
        if ch == "," and depth == 0:
            parts.append(cur)
            cur = ""
            continue
        depth += ch == "{"
        depth -= ch == "}"
        cur += ch
    if cur:
        parts.append(cur)
    return [p2 for p in parts if p for p2 in expand_use(head + "::" + p)]


def target(path, here, mods):
    """The module a path (`crate::a::b::Item`, `super::x::Y`) refers to."""
    segs = path.split("::")
    if segs[0] == "crate":
        base, rest = (), segs[1:]
    elif segs[0] in ("super", "self"):
        base, rest = here, segs
        while rest and rest[0] in ("super", "self"):
            if rest[0] == "super":
                base = base[:-1]
            rest = rest[1:]
    elif here + (segs[0],) in mods:
        # A path through a child module (`tree::link(...)` where `mod tree;` is declared).
        base, rest = here, segs
    else:
        return None
    best = base
    for i in range(1, len(rest) + 1):
        cand = base + tuple(rest[:i])
        if cand in mods:
            best = cand
    return best


def edges(mods):
    out = set()
    for here, file in mods.items():
        code = strip(open(file, encoding="utf-8").read())
        paths = []
        for m in re.finditer(r"\buse\s+([^;]+);", code):
            paths += expand_use(m.group(1))
        paths += re.findall(r"(?<!::)\b\w+(?:::\w+)+", code)
        for p in paths:
            t = target(p, here, mods)
            if t is not None and t != here:
                out.add((here, t))
    return out


def name(path):
    return "::".join(path) or "lib"


def cycles(mods, es):
    graph = {m: [] for m in mods}
    for a, b in es:
        graph[a].append(b)
    index, low, stack, on, found, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return found


def longest(mods, n):
    funcs = []
    for path, file in mods.items():
        lines = open(file, encoding="utf-8").read().split("\n")
        i = 0
        while i < len(lines):
            m = re.match(r"^(\s*)(pub(\([^)]*\))?\s+)?(const\s+)?fn\s+(\w+)", lines[i])
            if m and not lines[i].rstrip().endswith(";"):
                indent, fname = m.group(1), m.group(5)
                j = i + 1
                while j < len(lines) and not re.match(rf"^{indent}\}}\s*$", lines[j]):
                    j += 1
                funcs.append((j - i + 1, f"{os.path.relpath(file, SRC)}:{i + 1} {fname}"))
                i = j
            i += 1
    for length, where in sorted(funcs, reverse=True)[:n]:
        print(f"{length:5} lines  {where}")


def main():
    mods = modules()
    es = sorted(edges(mods))
    print("use crate:: edges (module -> what it imports):")
    for a in sorted(mods):
        targets = sorted(name(b) for x, b in es if x == a)
        if targets:
            print(f"  {name(a):22} -> {', '.join(targets)}")
    bad = 0
    for comp in cycles(mods, es):
        print("CYCLE: " + " <-> ".join(name(c) for c in comp))
        bad += 1
    for a, b in es:
        sa, sb = STAGE.get(a[0] if a else "", 99), STAGE.get(b[0] if b else "", 99)
        if a and b and sb > sa:
            print(f"AGAINST THE STAGE ORDER: {name(a)} (stage {sa}) imports {name(b)} (stage {sb})")
            bad += 1
    print("no cycles, every import from the same or an earlier stage" if not bad else f"{bad} problems")
    if "--longest" in sys.argv:
        print("\nlongest functions:")
        longest(mods, int(sys.argv[sys.argv.index("--longest") + 1]))
    sys.exit(1 if bad else 0)


main()
