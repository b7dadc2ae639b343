#!/usr/bin/env python3
"""Instruction counts per call of every benchmark side, with valgrind's callgrind.

Builds examples/callgrind_probe.rs (release), then for each case runs

    valgrind --tool=callgrind --collect-atstart=no --toggle-collect=probe_<case> \
        callgrind_probe <case> <repetitions>

so that only instructions executed inside `probe_<case>` (and its callees: sin, cos, ...) are
counted, and divides by repetitions × batch. Unlike timings, the counts do not depend on the
load of the machine. Writes results/callgrind.csv and prints the same ratios as the benches.

    python3 statics-bench/callgrind.py [--repetitions 4]
"""

import argparse
import os
import re
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")

RATIOS = [
    ("2R tau_a: generated / hand-written", "2r_generated", "2r_hand"),
    ("2R tau_a: generated / seed numeric (FD)", "2r_generated", "2r_numeric"),
    ("g(q) nomimic: generated / dynibo", "panda_g_nomimic", "dynibo_g"),
    ("g(q): generated / statics-reference", "panda_g", "reference_g"),
    ("g(q): generated / trig floor (6 sin_cos)", "panda_g", "trig_floor"),
    ("J flange nomimic: generated / dynibo", "panda_jac_nomimic", "dynibo_jac"),
    ("J flange: generated / statics-reference", "panda_jac", "reference_jac"),
    ("tau_a 1 wrench nomimic: generated / dynibo", "panda_actuator_nomimic", "dynibo_actuator"),
    ("evaluate / pieces inlined", "panda_evaluate", "panda_pieces"),
]


def target_dir():
    return os.environ.get("CARGO_TARGET_DIR") or os.path.join(ROOT, "target")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repetitions", type=int, default=4)
    ap.add_argument("--out", default=os.path.join(HERE, "results", "callgrind.csv"))
    args = ap.parse_args()
    subprocess.run(
        ["cargo", "build", "--release", "-p", "statics-bench", "--example", "callgrind_probe"],
        cwd=ROOT, check=True,
    )
    probe = os.path.join(target_dir(), "release", "examples", "callgrind_probe")
    listing = subprocess.run([probe], capture_output=True, text=True, check=True).stdout
    batch = int(re.search(r"batch (\d+)", listing)[1])
    cases = [l.split()[0] for l in listing.splitlines()[1:] if l and not l.startswith("batch")]
    per_call = {}
    for case in cases:
        if case == "none":
            continue
        p = subprocess.run(
            ["valgrind", "--tool=callgrind", "--collect-atstart=no",
             f"--toggle-collect=probe_{case}", "--callgrind-out-file=/dev/null",
             probe, case, str(args.repetitions)],
            capture_output=True, text=True, check=True,
        )
        collected = int(re.search(r"Collected : (\d+)", p.stderr)[1])
        per_call[case] = collected / (args.repetitions * batch)
        print(f"{case:<24} {per_call[case]:>10.1f} instructions per call", flush=True)
    lines = ["comparison,side,baseline,side_instructions,baseline_instructions,ratio"]
    print()
    for what, a, b in RATIOS:
        r = per_call[a] / per_call[b]
        lines.append(f"{what},{a},{b},{per_call[a]:.1f},{per_call[b]:.1f},{r:.4f}")
        print(f"{what:<46} {per_call[a]:>9.1f} vs {per_call[b]:>9.1f} instructions: ratio {r:.3f}")
    lines.append("")
    lines.append("case,instructions_per_call")
    lines += [f"{c},{v:.1f}" for c, v in per_call.items()]
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
