#!/usr/bin/env python3
"""Times the derive on each scaling chain (and the Panda), writing results/expansion.csv.

The crate statics-bench/expansion/ holds one `#[derive(ConstrainedStatics)]` per feature and
nothing else. For each case this script compiles it `--repeat` times (after a `touch`, with
`CARGO_INCREMENTAL=0`, so every run re-expands and re-checks everything) and records:

* stable: the wall and CPU time of `cargo check` of the crate with that feature, minus the
  same with no feature (the empty crate): what the derive costs a user's `cargo check`
  (expansion + type and borrow checking of the generated code; no code generation), and the
  compiler's peak memory;
* nightly, when a nightly toolchain is installed: `-Z time-passes` of the same check, whose
  `macro_expand_crate` pass is the derive's own run time (the crate has no other macro of
  note), and the passes that check the generated code (`type_check_crate`,
  `MIR_borrow_checking`).

Medians over the repeats. Usage, from anywhere:

    python3 statics-bench/expansion_time.py [--repeat 3] [--cases chain-2,...,panda]

Every chain (2 to 48 joints) and the Panda by default; the 48-joint check needs ~1.8 GB.
"""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CRATE = os.path.join(HERE, "expansion")
MANIFEST = os.path.join(CRATE, "Cargo.toml")
DEFAULT_CASES = ["chain-2", "chain-4", "chain-8", "chain-16", "chain-32", "chain-48", "panda"]


def target_dir(kind):
    base = os.environ.get("CARGO_TARGET_DIR") or os.path.join(HERE, "..", "target")
    return os.path.join(base, f"expansion-{kind}")


def touch():
    os.utime(os.path.join(CRATE, "src", "lib.rs"))


def features(case):
    return [] if case == "none" else ["--features", case]


def run(cmd, kind):
    env = dict(os.environ, CARGO_INCREMENTAL="0", CARGO_TARGET_DIR=target_dir(kind))
    timed = ["/usr/bin/time", "-f", "TIME %e %U %S %M"] + cmd
    p = subprocess.run(timed, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        sys.stderr.write(p.stderr[-3000:])
        raise SystemExit(f"failed: {' '.join(cmd)}")
    m = re.search(r"TIME ([\d.]+) ([\d.]+) ([\d.]+) (\d+)", p.stderr)
    wall, user, sys_, rss_kb = float(m[1]), float(m[2]), float(m[3]), int(m[4])
    return wall, user + sys_, rss_kb / 1024.0, p.stderr


def stable(case, repeat):
    cmd = ["cargo", "check", "--manifest-path", MANIFEST, "--lib"] + features(case)
    run(cmd, "stable")  # builds the dependencies and the proc macro once
    walls, cpus, rss = [], [], 0.0
    for _ in range(repeat):
        touch()
        w, c, r, _ = run(cmd, "stable")
        walls.append(w)
        cpus.append(c)
        rss = max(rss, r)
    return statistics.median(walls), statistics.median(cpus), rss


PASS = re.compile(r"time:\s+([\d.]+);\s+rss:\s+(\d+)MB\s+->\s+(\d+)MB.*?\t(\S+)")


def nightly_available():
    if shutil.which("rustup") is None:
        return False
    p = subprocess.run(["rustup", "run", "nightly", "rustc", "--version"], capture_output=True)
    return p.returncode == 0


def nightly(case, repeat):
    cmd = [
        "cargo", "+nightly", "rustc", "--manifest-path", MANIFEST, "--lib", "--profile", "check",
    ] + features(case) + ["--", "-Z", "time-passes"]
    run(cmd, "nightly")
    rows = []
    for _ in range(repeat):
        touch()
        _, _, _, err = run(cmd, "nightly")
        passes = {}
        for m in PASS.finditer(err):
            passes[m[4]] = (float(m[1]), int(m[3]))
        rows.append(passes)

    def med(name):
        v = [r[name][0] for r in rows if name in r]
        return statistics.median(v) if v else float("nan")

    rss_after = max((r.get("macro_expand_crate", (0, 0))[1] for r in rows), default=0)
    return {
        "expand_s": med("macro_expand_crate"),
        "expand_rss_mb": rss_after,
        "typeck_s": med("type_check_crate"),
        "borrowck_s": med("MIR_borrow_checking"),
        "rustc_total_s": med("total"),
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cases", default=",".join(DEFAULT_CASES))
    ap.add_argument("--no-nightly", action="store_true")
    ap.add_argument("--out", default=os.path.join(HERE, "results", "expansion.csv"))
    args = ap.parse_args()
    cases = [c for c in args.cases.split(",") if c]
    use_nightly = not args.no_nightly and nightly_available()

    base_wall, base_cpu, _ = stable("none", args.repeat)
    base_n = nightly("none", args.repeat) if use_nightly else None
    print(f"empty crate: cargo check {base_wall:.2f} s wall, {base_cpu:.2f} s CPU")
    header = (
        "case,n,check_wall_s,check_cpu_s,derive_check_wall_s,derive_check_cpu_s,max_rss_mb,"
        "expand_s,expand_rss_mb,typeck_s,borrowck_s,rustc_total_s"
    )
    lines = [header]
    for case in cases:
        wall, cpu, rss = stable(case, args.repeat)
        n = case.split("-")[1] if case.startswith("chain-") else ""
        row = [case, n, f"{wall:.3f}", f"{cpu:.3f}", f"{wall - base_wall:.3f}",
               f"{cpu - base_cpu:.3f}", f"{rss:.0f}"]
        if use_nightly:
            x = nightly(case, args.repeat)
            expand = x["expand_s"] - base_n["expand_s"]
            row += [f"{expand:.4f}", str(x["expand_rss_mb"]), f"{x['typeck_s']:.3f}",
                    f"{x['borrowck_s']:.3f}", f"{x['rustc_total_s']:.3f}"]
        else:
            row += ["", "", "", "", ""]
        lines.append(",".join(row))
        print(lines[-1], flush=True)
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
