//! The kirchhoff-sim test suite (one binary): the scenarios, their files and manifests, the
//! realistic vehicle, and the `kirchhoff` command run as a user would.

mod sim {
    pub mod architecture;
    pub mod cli;
    pub mod docs;
    pub mod hostile;
    pub mod lever_arm;
    pub mod robustness;
    pub mod sampled;
    pub mod scenario;
    pub mod statistics;
    pub mod tamper;
    pub mod trust;
}
