//! The notations in which a derived robot prints its formulas.

/// How `Robot::formulas` writes mathematics.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Notation {
    /// Plain text: `V = 0.5*m1*g*l1*sin(q1) + ...`.
    Text,
    /// LaTeX, one `aligned` environment per quantity.
    Latex,
}
