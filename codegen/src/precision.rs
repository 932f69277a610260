//! The scalar a variant of generated code computes in.

/// The scalar of an emitted variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// `f64`.
    F64,
    /// `f32`.
    F32,
}

impl Precision {
    pub(crate) fn ty(self) -> proc_macro2::TokenStream {
        match self {
            Precision::F64 => quote::quote!(f64),
            Precision::F32 => quote::quote!(f32),
        }
    }
    /// The type's name.
    pub fn name(self) -> &'static str {
        match self {
            Precision::F64 => "f64",
            Precision::F32 => "f32",
        }
    }
}
