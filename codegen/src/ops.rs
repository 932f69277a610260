//! Operation counts of a traced graph: what is live from the outputs, and how many of each
//! operation the emitted code performs (each shared subexpression counted once, each branch on
//! its worst side).

use crate::expr::{Expr, Graph};

/// Operations in an emitted function (each shared subexpression counted once).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Divisions.
    pub div: usize,
    /// Negations.
    pub neg: usize,
    /// Square roots.
    pub sqrt: usize,
    /// Sines, cosines and arctangents.
    pub trig: usize,
    /// Absolute values.
    pub abs: usize,
    /// Comparisons and finiteness tests (the conditions of branches).
    pub cmp: usize,
}

impl OpCount {
    /// All operations.
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.neg + self.sqrt + self.trig + self.abs + self.cmp
    }
}

impl core::ops::Add for OpCount {
    type Output = Self;
    /// The operations of one piece of code followed by another's.
    fn add(self, o: Self) -> Self {
        Self {
            add: self.add + o.add,
            mul: self.mul + o.mul,
            div: self.div + o.div,
            neg: self.neg + o.neg,
            sqrt: self.sqrt + o.sqrt,
            trig: self.trig + o.trig,
            abs: self.abs + o.abs,
            cmp: self.cmp + o.cmp,
        }
    }
}

/// `470 (226 additions and subtractions, 244 multiplications, 0 divisions, 0 negations)`: what
/// the generated docs say of a function.
impl core::fmt::Display for OpCount {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{} ({} additions and subtractions, {} multiplications, {} divisions, {} negations",
            self.total(),
            self.add,
            self.mul,
            self.div,
            self.neg
        )?;
        // the functions and branches, where there are any
        for (n, what) in [
            (self.sqrt, "square roots"),
            (self.trig, "trigonometric functions"),
            (self.abs, "absolute values"),
            (self.cmp, "conditions"),
        ] {
            if n > 0 {
                write!(f, ", {n} {what}")?;
            }
        }
        f.write_str(")")
    }
}

/// The reachable part of a graph with use counts.
pub(crate) struct Live {
    pub(crate) uses: Vec<u32>,
    pub(crate) live: Vec<bool>,
}

pub(crate) fn liveness(g: &Graph, roots: &[Expr]) -> Live {
    let uses = g.uses(roots);
    let live = uses.iter().map(|u| *u > 0).collect();
    Live { uses, live }
}
