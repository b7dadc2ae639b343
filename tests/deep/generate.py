#!/usr/bin/env python3
"""Writes chain.rs: a robot whose constraint is one expression 10,000 operators deep.

`q1 * tip.x / tip.x * tip.x / ...` is a chain of products and quotients that syn reads in a
loop but builds as a tree 10,000 levels deep, and that the symbolic engine keeps as a DAG
10,000 levels deep (no two levels simplify). Its value is q1 and its derivative 1, which
`tests/deep_expressions.rs` checks on the compiled code.

    python3 tests/deep/generate.py   # rewrites tests/deep/chain.rs (deterministic)
"""
from pathlib import Path

DEPTH = 10_000


def chain(depth: int) -> str:
    ops = ["* tip.x" if i % 2 == 0 else "/ tip.x" for i in range(depth)]
    return "q1 " + " ".join(ops)


def main() -> None:
    text = f"""// Written by tests/deep/generate.py; do not edit.
/// A one-joint arm whose constraint is {DEPTH:,} operators deep.
#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z, xyz = [0.0, 0.0, 0.0]))]
#[statics(frame(tip, link = arm, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(deep = {chain(DEPTH)}))]
pub struct DeepChain {{
    pub l: f64,
    pub m: f64,
}}

/// Operators in the constraint of [`DeepChain`].
pub const DEPTH: usize = {DEPTH};
"""
    Path(__file__).with_name("chain.rs").write_text(text)


if __name__ == "__main__":
    main()
