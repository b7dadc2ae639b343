//! Counts of the arithmetic in emitted code: what `OPERATION_COUNTS` reports per function.

/// Counts of the arithmetic in emitted code, with the fields of the runtime's
/// `OperationCount` in its order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    pub adds: usize,
    pub muls: usize,
    pub divs: usize,
    pub negs: usize,
    pub sqrts: usize,
    pub powi: usize,
    pub sin_cos: usize,
    pub trig: usize,
}

impl OpCount {
    /// Arithmetic operations (adds, multiplies, divisions, negations, powers), trig excluded.
    pub fn arithmetic(&self) -> usize {
        self.adds + self.muls + self.divs + self.negs + self.powi + self.sqrts
    }

    /// `self + o`, field by field.
    pub fn add(&mut self, o: &OpCount) {
        let [a, b] = [self.as_array(), o.as_array()];
        let sum: [usize; 8] = std::array::from_fn(|i| a[i] + b[i]);
        let [adds, muls, divs, negs, sqrts, powi, sin_cos, trig] = sum;
        *self = OpCount {
            adds,
            muls,
            divs,
            negs,
            sqrts,
            powi,
            sin_cos,
            trig,
        };
    }

    /// The counts in field order: what the generated `__cs::count(name, [...])` passes to
    /// `OperationCount::from_array`.
    pub fn as_array(&self) -> [usize; 8] {
        [
            self.adds,
            self.muls,
            self.divs,
            self.negs,
            self.sqrts,
            self.powi,
            self.sin_cos,
            self.trig,
        ]
    }
}
