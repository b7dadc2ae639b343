//! The gravity regressor: `V_weight = y(q)·π` and `g_weight = Y(q) π`, with π the inertial
//! parameters of every link, `(m, m·cx, m·cy, m·cz)` in the link frame, and the base
//! parameters — the combinations of π that the weight torque can reveal.
//!
//! `V_weight = −Σᵢ mᵢ γ·(pᵢ + Rᵢ cᵢ) = Σᵢ [(−γ·pᵢ) mᵢ + (−Rᵢᵀγ)·(mᵢ cᵢ)]`, so the four columns
//! of link `i` in `y` are `−γ·pᵢ` and the components of `−Rᵢᵀγ` (γ the gravity vector, `pᵢ`,
//! `Rᵢ` the link frame's origin and orientation); `Y = ∂y/∂q`, column by column.
//!
//! Base parameters are found at compile time, deterministically: `Y` is evaluated at
//! [`SAMPLES`] configurations drawn from a fixed seed, with the struct's parameters drawn in
//! `[0.5, 1.5]` (generic values, so that no length is accidentally zero), and its columns are
//! taken in order, each kept when it is independent of the kept ones (Gram–Schmidt, twice,
//! relative tolerance [`RANK_TOLERANCE`]). The kept columns `I` are the base regressor
//! `Y_b = Y[:, I]`; every other column is a combination `Y[:, d] = Y_b k_d` for every `q`
//! (zero columns, links that never move, have `k_d = 0`), so `Y π = Y_b (π_I + K π_D)`. `K`
//! may depend on the struct's lengths, so the derived `base_parameter_map` computes it at run
//! time from the same sample configurations.

use crate::kinematics::{lower, Env, Vars, M3, V3};
use crate::model::Model;
use crate::sym::{eval_many, gradient, Graph, Id};

/// Configurations `Y` is sampled at (each gives `n` rows).
pub const SAMPLES: usize = 8;
/// A column is independent when its part orthogonal to the kept columns is at least this
/// fraction of its norm.
pub const RANK_TOLERANCE: f64 = 1e-8;

/// The regressor's expressions and its base columns.
pub struct Regressor {
    /// `y(q)`, one entry per inertial parameter.
    pub potential: Vec<Id>,
    /// `Y(q)`, `gravity[row][column]`.
    pub gravity: Vec<Vec<Id>>,
    /// Names of the inertial parameters, `link.m`, `link.mx`, `link.my`, `link.mz`.
    pub names: Vec<String>,
    /// The independent columns, in order: the base parameters.
    pub base: Vec<usize>,
    /// The configurations `Y` was sampled at (and `base_parameter_map` samples again).
    pub samples: Vec<Vec<f64>>,
}

/// `y` and `Y` over the link frames' poses (position and rotation, link `i` at `poses[i]`),
/// and the base columns.
pub fn build(g: &mut Graph, vars: &Vars, model: &Model, poses: &[(V3, M3)]) -> Regressor {
    let gravity: V3 = model
        .gravity
        .clone()
        .map(|e| lower(g, vars, &e, &Env::EMPTY));
    let mut potential = Vec::with_capacity(4 * model.links.len());
    let mut names = Vec::with_capacity(4 * model.links.len());
    for (i, link) in model.links.iter().enumerate() {
        let (position, rotation) = &poses[i];
        let mut height = Graph::ZERO;
        for (&gk, &pk) in gravity.iter().zip(position) {
            let t = g.mul(gk, pk);
            height = g.add(height, t);
        }
        potential.push(g.neg(height));
        names.push(format!("{}.m", link.name));
        for (c, axis) in ["x", "y", "z"].iter().enumerate() {
            let mut along = Graph::ZERO;
            for (row, &gk) in rotation.iter().zip(&gravity) {
                let t = g.mul(row[c], gk);
                along = g.add(along, t);
            }
            potential.push(g.neg(along));
            names.push(format!("{}.m{axis}", link.name));
        }
    }
    let coords = vars.coord_vars();
    let columns: Vec<Vec<Id>> = potential.iter().map(|&y| gradient(g, y, &coords)).collect();
    let gravity: Vec<Vec<Id>> = (0..vars.coords)
        .map(|r| columns.iter().map(|c| c[r]).collect())
        .collect();
    let samples = sample_configurations(model, vars.coords);
    let base = independent_columns(g, vars, &gravity, &samples);
    Regressor {
        potential,
        gravity,
        names,
        base,
        samples,
    }
}

/// `SAMPLES` configurations from a fixed seed, inside finite joint limits, else in `[−π, π]`.
fn sample_configurations(model: &Model, n: usize) -> Vec<Vec<f64>> {
    let mut rng = SplitMix(0x5eed_0f9a_1100);
    (0..SAMPLES)
        .map(|_| {
            (0..n)
                .map(|i| {
                    let l = &model.limits[i];
                    let (lo, hi) = if l.lower.is_finite() && l.upper.is_finite() {
                        (l.lower, l.upper)
                    } else {
                        (-std::f64::consts::PI, std::f64::consts::PI)
                    };
                    lo + (hi - lo) * rng.unit()
                })
                .collect()
        })
        .collect()
}

/// The columns of `Y` independent of the earlier ones, at generic parameter values.
fn independent_columns(
    g: &Graph,
    vars: &Vars,
    gravity: &[Vec<Id>],
    samples: &[Vec<f64>],
) -> Vec<usize> {
    let columns = gravity.first().map_or(0, Vec::len);
    let mut rng = SplitMix(0xba5e_9a7a);
    let params: Vec<f64> = (0..vars.params).map(|_| 0.5 + rng.unit()).collect();
    // Column j of the stacked matrix: Y(q_s)[:, j] for every sample s.
    let mut stacked = vec![Vec::with_capacity(samples.len() * vars.coords); columns];
    let roots: Vec<Id> = gravity.iter().flatten().copied().collect();
    for q in samples {
        let mut values = vec![0.0; vars.count()];
        for (p, &v) in params.iter().enumerate() {
            values[vars.param(p).index()] = v;
        }
        for (c, &v) in q.iter().enumerate() {
            values[vars.coord(c).index()] = v;
        }
        let y = eval_many(g, &roots, &values);
        for r in 0..vars.coords {
            for (j, col) in stacked.iter_mut().enumerate() {
                col.push(y[r * columns + j]);
            }
        }
    }
    let scale = stacked
        .iter()
        .flatten()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    let mut kept: Vec<Vec<f64>> = Vec::new();
    let mut base = Vec::new();
    for (j, col) in stacked.iter().enumerate() {
        let norm = dot(col, col).sqrt();
        if norm <= RANK_TOLERANCE * scale {
            continue;
        }
        let mut rest = col.clone();
        for _ in 0..2 {
            for k in &kept {
                let c = dot(&rest, k);
                for (r, kv) in rest.iter_mut().zip(k) {
                    *r -= c * kv;
                }
            }
        }
        let left = dot(&rest, &rest).sqrt();
        if left > RANK_TOLERANCE * norm {
            kept.push(rest.iter().map(|x| x / left).collect());
            base.push(j);
        }
    }
    base
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// SplitMix64: a fixed, portable sequence (the same on every machine and compiler).
struct SplitMix(u64);

impl SplitMix {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}
