//! The reference suite, grouped by the paper's sections; each test is named after the equation
//! label it checks. Exact checks print their Schwartz–Zippel bound (`--nocapture`).

mod proofs {
    pub mod certified;
    pub mod common;
    pub mod future_work;
    pub mod labels;
    pub mod planar;
    pub mod sec_dynamics;
    pub mod sec_lie_group_error;
    pub mod sec_prelims;
    pub mod sec_simulation;
    pub mod sec_tracking_control;
    pub mod vectors;
}
