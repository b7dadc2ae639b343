//! The constraint rows: `φ`, the contact normals and `J_φ` by the chain rule through the
//! frames' poses.

use super::frames::{cross, FrameSym};
use crate::kinematics::{lower, Env, Vars, M3, V3};
use crate::model::{ConstraintKind, Model};
use crate::sym::{gradient, substitute, Graph, Id, VarId};
use std::collections::BTreeMap;

/// The constraint rows: `φ`, the contact normals and `J_φ`.
pub struct ConstraintRows {
    pub values: Vec<Id>,
    pub normals: Vec<V3>,
    pub jacobian: Vec<Vec<Id>>,
}

/// Placeholder variables for the pose entries of every frame (12 per frame: position, then
/// the rotation row by row), numbered after everything else.
struct PosePlaceholders {
    first: u32,
}

impl PosePlaceholders {
    fn position(&self, f: usize, k: usize) -> VarId {
        VarId(self.first + (12 * f + k) as u32)
    }
    fn rotation(&self, f: usize, i: usize, j: usize) -> VarId {
        VarId(self.first + (12 * f + 3 + 3 * i + j) as u32)
    }
}

/// `φ`, the contact normal and `J_φ` of every constraint row.
///
/// Each row is first built over placeholder variables standing for the frame poses it reads;
/// `J_φ` is then the chain rule `∂φ/∂q + Σ ∂φ/∂p · J_p + Σ ∂φ/∂R · ∂R/∂q`, with the frames'
/// geometric Jacobians (`∂R[:, m]/∂q_c = ω_c × R[:, m]`). This shares the lever arms and axes
/// with the frame Jacobians instead of differentiating the poses again. The frames' Jacobians
/// have `base_columns` columns before the joints' (six on a floating base, else none).
pub fn constraint_rows(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    frames: &[FrameSym],
    base_columns: usize,
) -> ConstraintRows {
    let surface_first = vars.count() as u32;
    let holders = PosePlaceholders {
        first: surface_first + 3,
    };
    let placeholder_poses: Vec<(V3, M3)> = (0..frames.len())
        .map(|f| {
            let p = [0, 1, 2].map(|k| g.var(holders.position(f, k)));
            let r = [0, 1, 2].map(|i| [0, 1, 2].map(|j| g.var(holders.rotation(f, i, j))));
            (p, r)
        })
        .collect();
    let (rows, normals) = rows_over_placeholders(g, vars, model, &placeholder_poses, surface_first);
    let n = vars.coords;
    let mut wrt: Vec<VarId> = vars.coord_vars();
    for f in 0..frames.len() {
        wrt.extend((0..3).map(|k| holders.position(f, k)));
        wrt.extend((0..9).map(|e| holders.rotation(f, e / 3, e % 3)));
    }
    let mut map: BTreeMap<VarId, Id> = BTreeMap::new();
    for (f, frame) in frames.iter().enumerate() {
        for k in 0..3 {
            map.insert(holders.position(f, k), frame.position[k]);
            for j in 0..3 {
                map.insert(holders.rotation(f, k, j), frame.rotation[k][j]);
            }
        }
    }
    let mut jacobian = Vec::with_capacity(rows.len());
    for &row in &rows {
        let partial = gradient(g, row, &wrt);
        let partial = substitute(g, &partial, &map);
        // The base columns (a floating base's six, read through the frames' Jacobians), then
        // the joints'.
        let mut jrow: Vec<Id> = vec![Graph::ZERO; base_columns];
        jrow.extend_from_slice(&partial[..n]);
        for (f, frame) in frames.iter().enumerate() {
            let base = n + 12 * f;
            let dp = &partial[base..base + 3];
            let dr = &partial[base + 3..base + 12];
            if dp.iter().chain(dr).all(|&d| d == Graph::ZERO) {
                continue;
            }
            let jac = &frame.jacobian;
            let reads_rotation = dr.iter().any(|&d| d != Graph::ZERO);
            for (c, entry) in jrow.iter_mut().enumerate() {
                for k in 0..3 {
                    let t = g.mul(dp[k], jac[k][c]);
                    *entry = g.add(*entry, t);
                }
                if !reads_rotation {
                    continue;
                }
                let omega = [jac[3][c], jac[4][c], jac[5][c]];
                for m in 0..3 {
                    let column = [0, 1, 2].map(|i| frame.rotation[i][m]);
                    let rate = cross(g, &omega, &column);
                    for i in 0..3 {
                        let t = g.mul(dr[3 * i + m], rate[i]);
                        *entry = g.add(*entry, t);
                    }
                }
            }
        }
        jacobian.push(jrow);
    }
    let everything = [rows.as_slice(), &normals.concat()].concat();
    let resolved = substitute(g, &everything, &map);
    let (values, flat_normals) = resolved.split_at(rows.len());
    ConstraintRows {
        values: values.to_vec(),
        normals: flat_normals.chunks(3).map(|c| [c[0], c[1], c[2]]).collect(),
        jacobian,
    }
}

/// `φ` and the contact normal of every row over the placeholder poses (a general surface's
/// `ψ` over placeholder point variables numbered from `surface_first`, its gradient there,
/// then the point replaced by the frame's placeholder origin).
fn rows_over_placeholders(
    g: &mut Graph,
    vars: &Vars,
    model: &Model,
    placeholder_poses: &[(V3, M3)],
    surface_first: u32,
) -> (Vec<Id>, Vec<V3>) {
    let env = Env {
        frames: placeholder_poses,
        point: [Graph::ZERO; 3],
    };
    let mut rows = Vec::new();
    let mut normals = Vec::new();
    for c in &model.constraints {
        match &c.kind {
            ConstraintKind::Plain => {
                rows.push(lower(g, vars, &c.expr, &env));
                normals.push([Graph::ZERO; 3]);
            }
            ConstraintKind::Contact { normal } => {
                rows.push(lower(g, vars, &c.expr, &env));
                normals.push(normal.clone().map(|e| lower(g, vars, &e, &env)));
            }
            ConstraintKind::Surface { frame, psi } => {
                let (phi, n) = surface_row(g, vars, placeholder_poses, surface_first, *frame, psi);
                rows.push(phi);
                normals.push(n);
            }
        }
    }
    (rows, normals)
}

/// `φ = −ψ/|∇ψ|` and `n̂ = ∇ψ/|∇ψ|` of a contact on the surface `ψ = 0` at frame `frame`:
/// `ψ` over placeholder point variables, its gradient there, then the point replaced by the
/// frame's (placeholder) origin.
fn surface_row(
    g: &mut Graph,
    vars: &Vars,
    placeholder_poses: &[(V3, M3)],
    surface_first: u32,
    frame: usize,
    psi: &crate::model::Expr,
) -> (Id, V3) {
    let placeholders = [0, 1, 2].map(|k| VarId(surface_first + k));
    let point = placeholders.map(|v| g.var(v));
    let local = Env {
        frames: placeholder_poses,
        point,
    };
    let psi = lower(g, vars, psi, &local);
    let grad = gradient(g, psi, &placeholders);
    let mut n2 = Graph::ZERO;
    for &d in &grad {
        let t = g.mul(d, d);
        n2 = g.add(n2, t);
    }
    let length = g.sqrt(n2);
    let ratio = g.div(psi, length);
    let phi = g.neg(ratio);
    let n: Vec<Id> = grad.iter().map(|&d| g.div(d, length)).collect();
    let map: BTreeMap<VarId, Id> = placeholders
        .iter()
        .copied()
        .zip(placeholder_poses[frame].0)
        .collect();
    let out = substitute(g, &[phi, n[0], n[1], n[2]], &map);
    (out[0], [out[1], out[2], out[3]])
}
