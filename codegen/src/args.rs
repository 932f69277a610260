//! The argument structs of a generated function: what the generator sees of their fields
//! ([`FieldInfo`], [`ArgsInfo`]), the traits [`arguments!`](crate::arguments) implements, and the
//! names of their entries.

use crate::expr::{Expr, Graph};
use crate::kinds::{Kind, Shape};
use kirchhoff_lie::{Dual, Real, Scalar};

/// One field of an argument struct, as the generator sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldInfo {
    /// The field's name (the generated field has the same name).
    pub name: &'static str,
    /// Its documentation.
    pub doc: String,
    /// Its storage.
    pub shape: Shape,
    /// Its tangent dimension (Jacobian columns).
    pub dof: usize,
    /// Whether it is a group element.
    pub group: bool,
    /// What the stored entries are.
    pub layout: &'static str,
    /// The type in the body, as written in the declaration.
    pub kind: &'static str,
}

impl FieldInfo {
    /// The field of a kind.
    pub fn of<S: Scalar, K: Kind<S>>(name: &'static str, doc: String, kind: &'static str) -> Self {
        Self {
            name,
            doc,
            shape: K::SHAPE,
            dof: K::DOF,
            group: K::GROUP,
            layout: K::LAYOUT,
            kind,
        }
    }
}

/// An argument struct, as the generator sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArgsInfo {
    /// The struct's name (the generated struct has the same name).
    pub name: &'static str,
    /// Its documentation.
    pub doc: String,
    /// Its fields, in storage order.
    pub fields: Vec<FieldInfo>,
}

impl ArgsInfo {
    /// The number of stored entries.
    pub fn len(&self) -> usize {
        self.fields.iter().map(|f| f.shape.len()).sum()
    }
    /// Whether there are no entries.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The index of a field.
    pub fn field(&self, name: &str) -> Option<usize> {
        self.fields.iter().position(|f| f.name == name)
    }
    /// The range of a field's entries in storage.
    pub fn range(&self, k: usize) -> std::ops::Range<usize> {
        let start: usize = self.fields[..k].iter().map(|f| f.shape.len()).sum();
        start..start + self.fields[k].shape.len()
    }
}

/// The arguments of a body: a struct of [`Kind`]s read from flat storage. Written by
/// [`arguments!`](crate::arguments), not by hand.
pub trait Arguments<S: Scalar>: Sized + Clone {
    /// The struct's description.
    fn info() -> ArgsInfo;
    /// The value of the stored entries (all fields, in order).
    fn read(entries: &[S]) -> Self;
    /// Field `k`'s tangent coordinates, if it is a plain kind.
    fn coordinates(&self, k: usize) -> Option<Vec<S>>;
}

/// Arguments over dual numbers, perturbed one field and one tangent direction at a time.
pub trait PerturbArguments<S: Scalar>: Arguments<Dual<S>> {
    /// Field `k` moved along its tangent direction `j` with the seed `e`, added to the dual
    /// parts it has (see [`Perturb::perturb_by`](crate::kinds::Perturb::perturb_by)).
    fn perturb_by(&self, k: usize, j: usize, e: S) -> Self;
    /// Field `k` moved along its tangent direction `j` (see [`Perturb`](crate::kinds::Perturb)).
    fn perturb(&self, k: usize, j: usize) -> Self {
        self.perturb_by(k, j, S::one())
    }
}

/// Arguments whose values can be stored: how a caller fills a generated struct from library
/// values (`Args::from_storage` of the generated code takes these entries).
pub trait StoreArguments<S: Real>: Arguments<S> {
    /// The stored entries, in order.
    fn storage(&self) -> Vec<S>;
}

/// The names of an argument struct's entries, in storage order: `x` for a scalar, `x_0`, `x_1`,
/// … for a vector, `m_0_1` for a matrix entry. The graph's inputs and the generated code's
/// locals have these names.
pub(crate) fn entry_names(info: &ArgsInfo) -> Vec<String> {
    let mut out = Vec::new();
    for f in &info.fields {
        match f.shape {
            Shape::Scalar => out.push(f.name.to_string()),
            Shape::Vector(n) => out.extend((0..n).map(|i| format!("{}_{i}", f.name))),
            Shape::Matrix(r, c) => {
                out.extend((0..r * c).map(|k| format!("{}_{}_{}", f.name, k / c, k % c)))
            }
        }
    }
    out
}

/// The field each entry of [`entry_names`] belongs to.
pub(crate) fn entry_owners(info: &ArgsInfo) -> Vec<&'static str> {
    info.fields
        .iter()
        .flat_map(|f| std::iter::repeat_n(f.name, f.shape.len()))
        .collect()
}

pub(crate) fn inputs(info: &ArgsInfo) -> Vec<Expr> {
    entry_names(info).into_iter().map(Graph::input).collect()
}

/// Declares an argument struct for [`Body::Args`](crate::Body::Args): a struct generic over the scalar whose
/// fields are [`Kind`]s, with the traits the generator needs. Field types are written without
/// the scalar (`SO3`, `Vector3`, `SMatrix<3, 4>`, `Momentum<6>`, `Scalar` for the scalar
/// itself); every field needs a doc comment, which the generated struct repeats.
///
/// ```
/// use kirchhoff_codegen::arguments;
/// use kirchhoff_codegen::types::*;
/// arguments! {
///     /// An attitude and a rate.
///     pub struct Attitude {
///         /// Attitude `R`.
///         r: SO3,
///         /// Body rate `ω` (rad/s).
///         omega: Vector3,
///     }
/// }
/// let a: Attitude<f64> = kirchhoff_codegen::Arguments::read(&[0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0]);
/// assert_eq!(a.omega.y, 2.0);
/// ```
#[macro_export]
macro_rules! arguments {
    (
        $(#[doc = $doc:literal])*
        $vis:vis struct $name:ident {
            $(
                $(#[doc = $fdoc:literal])+
                $field:ident : $kind:ident $(<$($p:tt),*>)?
            ),* $(,)?
        }
    ) => {
        $(#[doc = $doc])*
        $vis struct $name<S: $crate::Scalar> {
            $(
                $(#[doc = $fdoc])+
                pub $field: $crate::__kind!(S; $kind $(<$($p),*>)?),
            )*
        }

        impl<S: $crate::Scalar> ::core::clone::Clone for $name<S> {
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<S: $crate::Scalar> ::core::marker::Copy for $name<S> {}
        impl<S: $crate::Scalar> ::core::fmt::Debug for $name<S> {
            fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                f.debug_struct(stringify!($name))
                    $(.field(stringify!($field), &self.$field))*
                    .finish()
            }
        }

        impl<S: $crate::Scalar> $crate::Arguments<S> for $name<S> {
            fn info() -> $crate::ArgsInfo {
                $crate::ArgsInfo {
                    name: stringify!($name),
                    doc: $crate::function::doc_text(&[$($doc),*]),
                    fields: vec![$(
                        $crate::FieldInfo::of::<S, $crate::__kind!(S; $kind $(<$($p),*>)?)>(
                            stringify!($field),
                            $crate::function::doc_text(&[$($fdoc),+]),
                            stringify!($kind $(<$($p),*>)?),
                        )
                    ),*],
                }
            }
            #[allow(unused_assignments)]
            fn read(e: &[S]) -> Self {
                let mut at = 0usize;
                $(
                    let $field = {
                        let n = <$crate::__kind!(S; $kind $(<$($p),*>)?) as $crate::Kind<S>>::SHAPE.len();
                        let v = <$crate::__kind!(S; $kind $(<$($p),*>)?) as $crate::Kind<S>>::read(&e[at..at + n]);
                        at += n;
                        v
                    };
                )*
                Self { $($field),* }
            }
            #[allow(unused_assignments)]
            fn coordinates(&self, k: usize) -> Option<Vec<S>> {
                let mut i = 0usize;
                $(
                    if k == i {
                        return $crate::Kind::<S>::coordinates(&self.$field);
                    }
                    i += 1;
                )*
                None
            }
        }

        impl<S: $crate::Scalar> $crate::PerturbArguments<S> for $name<$crate::kirchhoff_lie::Dual<S>> {
            #[allow(unused_assignments)]
            fn perturb_by(&self, k: usize, j: usize, e: S) -> Self {
                let mut a = *self;
                let mut i = 0usize;
                $(
                    if k == i {
                        a.$field = $crate::kinds::Perturb::<S>::perturb_by(&self.$field, j, e);
                    }
                    i += 1;
                )*
                a
            }
        }

        impl<S: $crate::kirchhoff_lie::Real> $crate::StoreArguments<S> for $name<S> {
            fn storage(&self) -> Vec<S> {
                let mut out = Vec::new();
                $( $crate::kinds::Store::<S>::store(&self.$field, &mut out); )*
                out
            }
        }
    };
}

/// The type of a field of [`arguments!`]: `Scalar` is the scalar, `T<P…>` is `T<S, P…>`.
#[doc(hidden)]
#[macro_export]
macro_rules! __kind {
    ($s:ident; Scalar) => { $s };
    ($s:ident; $kind:ident) => { $kind<$s> };
    ($s:ident; $kind:ident <$($p:tt),*>) => { $kind<$s, $($p),*> };
}
