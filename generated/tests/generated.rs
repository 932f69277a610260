//! The generated code is what the generic code computes: values against the generic code and within
//! tens of ulps of the exact rational value, Jacobians against dual numbers and finite differences,
//! the paper's scenario with the generated controller in the loop, f32 against f64, and no
//! allocation, no `std`.

mod generated {
    pub mod allocations;
    pub mod c_backend;
    pub mod common;
    pub mod embedded;
    pub mod equivalence;
    pub mod lanes;
    pub mod planar;
    pub mod scenario;
    pub mod standalone;
    pub mod vectors;
}
