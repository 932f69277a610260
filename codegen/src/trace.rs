//! A traced function: its arguments, outputs and expression graph, as the emitters take it.

use crate::args::ArgsInfo;
use crate::expr::{Expr, Graph};
use crate::kinds::Shape;
use crate::ops::OpCount;
use crate::schedule::count;

/// A traced function: arguments, outputs, and the graph.
#[derive(Debug)]
pub struct Traced {
    /// Rust name.
    pub name: String,
    /// Doc comment (what it computes, the Jacobian's columns).
    pub doc: String,
    /// The argument struct; its entries are the graph's inputs, in order.
    pub args: ArgsInfo,
    /// Outputs: the value, then the Jacobian if asked for (returned as a tuple if two).
    pub outputs: Vec<(Shape, Vec<Expr>)>,
    /// The expression graph.
    pub graph: Graph,
    /// Whether a positional wrapper is emitted.
    pub positional: bool,
    /// The lane widths it is also emitted in.
    pub lanes: Vec<usize>,
    /// For a body over `Real`: its trace as `f32` code, with `f32`'s switch points and
    /// constants, which the `f32` emitters use.
    pub single: Option<Box<Traced>>,
}

impl Traced {
    /// The trace the code of a precision is emitted from: its own `f32` trace for a body over
    /// `Real`, this one otherwise.
    pub fn variant(&self, precision: crate::precision::Precision) -> &Traced {
        match (precision, &self.single) {
            (crate::precision::Precision::F32, Some(t)) => t,
            _ => self,
        }
    }

    /// The operations of the emitted function (on its worst path, where it has branches).
    pub fn ops(&self) -> OpCount {
        count(&self.graph, &self.roots())
    }

    /// The paths through the function's branches and their operations (a function without
    /// branches has one path).
    pub fn paths(&self) -> crate::schedule::Paths {
        crate::schedule::schedule(&self.graph, &self.roots()).paths
    }

    /// The path a call at stored argument entries takes through the branches, with its
    /// operations: the count that matters for the inputs a caller has.
    pub fn path_at(&self, entries: &[f64]) -> crate::schedule::Path {
        let s = crate::schedule::schedule(&self.graph, &self.roots());
        s.block
            .path(&|c| self.graph.evaluate(&[c], entries).first() != Some(&0.0))
    }

    fn roots(&self) -> Vec<Expr> {
        self.outputs
            .iter()
            .flat_map(|(_, v)| v.iter().copied())
            .collect()
    }

    /// Evaluates the outputs at stored argument entries (in `f64`, the operations of the graph
    /// before emission): for tests.
    pub fn evaluate(&self, entries: &[f64]) -> Vec<Vec<f64>> {
        self.outputs
            .iter()
            .map(|(_, v)| self.graph.evaluate(v, entries))
            .collect()
    }

    /// [`Traced::evaluate`] in `f32` arithmetic, as the `f32` code computes (of the `f32`
    /// trace, [`Traced::variant`]).
    pub fn evaluate_f32(&self, entries: &[f32]) -> Vec<Vec<f32>> {
        let t = self.variant(crate::precision::Precision::F32);
        t.outputs
            .iter()
            .map(|(_, v)| t.graph.evaluate_f32(v, entries))
            .collect()
    }
}
