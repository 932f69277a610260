//! The kirchhoff-lie test suite (one binary): group axioms for every group, accuracy of exp, log
//! and the Jacobians at every switch point, at π and above 2π, in f64 and f32.

mod lie {
    pub mod accuracy;
    pub mod axioms;
    pub mod common;
    pub mod construct;
    pub mod jacobians;
    pub mod kit;
    pub mod lanes;
}
