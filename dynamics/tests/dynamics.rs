//! The kirchhoff-dynamics test suite (one binary).

mod dynamics {
    pub mod allocation;
    pub mod body_frame;
    pub mod clarabel;
    pub mod common;
    pub mod controller;
    pub mod error;
    pub mod integrator;
    pub mod model;
    pub mod planar;
    pub mod restoring;
    pub mod trajectory;
}
