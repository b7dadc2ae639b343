//! Model expressions built by the checks (constraint rows, spring energies): the arithmetic
//! of `model::Expr` written once.

use crate::model::Expr;

pub fn b(e: Expr) -> Box<Expr> {
    Box::new(e)
}
pub fn add(a: Expr, c: Expr) -> Expr {
    Expr::Add(b(a), b(c))
}
pub fn sub(a: Expr, c: Expr) -> Expr {
    Expr::Sub(b(a), b(c))
}
pub fn mul(a: Expr, c: Expr) -> Expr {
    Expr::Mul(b(a), b(c))
}
pub fn div(a: Expr, c: Expr) -> Expr {
    Expr::Div(b(a), b(c))
}
pub fn dot(a: &[Expr; 3], c: &[Expr; 3]) -> Expr {
    let t = |k: usize| mul(a[k].clone(), c[k].clone());
    add(add(t(0), t(1)), t(2))
}
pub fn norm(a: &[Expr; 3]) -> Expr {
    Expr::Sqrt(b(dot(a, a)))
}
pub fn point(frame: usize) -> [Expr; 3] {
    [0, 1, 2].map(|k| Expr::FramePos(frame, k))
}
