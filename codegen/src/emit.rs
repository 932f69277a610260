//! From a traced graph to Rust: dead-code elimination, common subexpressions bound once,
//! operation counts, and emission through `quote`, checked by `syn` and formatted by
//! `prettyplease`.
//!
//! A node used more than once (or an output) becomes a `let`; a node used once is written inline
//! in its user. Inputs are destructured from plain arrays, so the code has no indexing and no
//! possible panic.

use crate::args::{ArgsInfo, FieldInfo, entry_names};
use crate::error::Error;
use crate::expr::{Expr, Graph, Node};
use crate::kinds::Shape;
use crate::ops::{Live, OpCount, liveness};
use crate::schedule::{Block, Stmt, schedule};
use crate::trace::Traced;
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

pub use crate::precision::Precision;

fn ident(s: &str) -> Ident {
    Ident::new(s, Span::call_site())
}

/// How expressions are written in one target language: the printer's precedence rules are the
/// same for Rust and C, only the tokens differ.
pub(crate) trait Syntax {
    /// An expression in the language.
    type Out: Clone;
    /// A nonnegative literal.
    fn literal(&self, c: f64) -> Self::Out;
    /// A variable.
    fn var(&self, name: &str) -> Self::Out;
    /// `(a)`.
    fn paren(&self, a: Self::Out) -> Self::Out;
    /// `a op b`.
    fn binary(&self, a: Self::Out, op: char, b: Self::Out) -> Self::Out;
    /// `-a`.
    fn neg(&self, a: Self::Out) -> Self::Out;
    /// `f(args)` for one of the math functions `sqrt`, `sin`, `cos`, `atan2`, `fabs`, in the
    /// language's library for the precision.
    fn call(&self, f: &str, args: Vec<Self::Out>) -> Self::Out;
    /// `a < b` or `a <= b`.
    fn compare(&self, a: Self::Out, op: &str, b: Self::Out) -> Self::Out;
    /// Whether `a` (an atom) is finite.
    fn is_finite(&self, a: Self::Out) -> Self::Out;
    /// `c ? a : b`.
    fn select(&self, c: Self::Out, a: Self::Out, b: Self::Out) -> Self::Out;
}

/// Rust tokens; in lanes form a constant is `Lanes::splat(c)`.
struct RustSyntax(Precision, bool);

impl Syntax for RustSyntax {
    type Out = TokenStream;
    fn literal(&self, c: f64) -> TokenStream {
        if !c.is_finite() {
            // only past a traced condition (see `TraceError`): infinity or NaN
            let ty = self.0.ty();
            let lit = if c.is_nan() {
                quote!(#ty::NAN)
            } else {
                quote!(#ty::INFINITY)
            };
            return if self.1 {
                quote!(Lanes::splat(#lit))
            } else {
                lit
            };
        }
        let lit = match self.0 {
            // a large constant (the switch point 1e200) in exponent form, not 200 digits
            _ if c.abs() >= 1e16 => {
                let text = match self.0 {
                    Precision::F64 => format!("{c:e}"),
                    Precision::F32 => format!("{:e}", c as f32),
                };
                let text = if text.contains('.') {
                    text
                } else {
                    text.replacen('e', ".0e", 1)
                };
                syn::LitFloat::new(&text, Span::call_site()).token()
            }
            Precision::F64 => Literal::f64_unsuffixed(c),
            Precision::F32 => Literal::f32_unsuffixed(c as f32),
        };
        if self.1 {
            quote!(Lanes::splat(#lit))
        } else {
            quote!(#lit)
        }
    }
    fn var(&self, name: &str) -> TokenStream {
        let id = ident(name);
        quote!(#id)
    }
    fn paren(&self, a: TokenStream) -> TokenStream {
        quote!((#a))
    }
    fn binary(&self, a: TokenStream, op: char, b: TokenStream) -> TokenStream {
        match op {
            '+' => quote!(#a + #b),
            '-' => quote!(#a - #b),
            '*' => quote!(#a * #b),
            _ => quote!(#a / #b),
        }
    }
    fn neg(&self, a: TokenStream) -> TokenStream {
        quote!(-#a)
    }
    fn call(&self, f: &str, args: Vec<TokenStream>) -> TokenStream {
        // the library's own functions, so that the bits are the generic code's
        let name = ident(&match self.0 {
            Precision::F64 => f.to_string(),
            Precision::F32 => format!("{f}f"),
        });
        quote!(libm::#name(#(#args),*))
    }
    fn compare(&self, a: TokenStream, op: &str, b: TokenStream) -> TokenStream {
        match op {
            "<" => quote!(#a < #b),
            "<=" => quote!(#a <= #b),
            _ => quote!(#a == #b),
        }
    }
    fn is_finite(&self, a: TokenStream) -> TokenStream {
        quote!(#a.is_finite())
    }
    fn select(&self, c: TokenStream, a: TokenStream, b: TokenStream) -> TokenStream {
        quote!(if #c { #a } else { #b })
    }
}

pub(crate) struct Printer<'a, L: Syntax> {
    pub(crate) g: &'a Graph,
    pub(crate) live: Live,
    pub(crate) syntax: L,
}

impl<L: Syntax> Printer<'_, L> {
    /// Whether a node is named (a `let`, or bound by an `if`) rather than written inline: a
    /// node used more than once, a condition, a branch's result ([`crate::schedule`]).
    pub(crate) fn bound(&self, e: Expr) -> bool {
        crate::schedule::named(&self.g.node(e), self.live.uses[e.0 as usize])
    }

    /// The name of a bound node: `c12` for a condition, `t12` otherwise.
    pub(crate) fn name(&self, e: Expr) -> String {
        if self.g.node(e).is_condition() {
            format!("c{}", e.0)
        } else {
            format!("t{}", e.0)
        }
    }

    fn literal(&self, c: f64) -> L::Out {
        if c.is_nan() {
            return self.syntax.literal(c);
        }
        let lit = self.syntax.literal(c.abs());
        // a negative zero keeps its sign (only a faithful trace has one)
        if c.is_sign_negative() {
            self.syntax.neg(lit)
        } else {
            lit
        }
    }

    /// Precedence of a node as written: 0 for a comparison or a selection (parenthesised as
    /// any operand), 1 for `+ -`, 2 for `* /`, 3 for unary minus, 4 atoms (calls included).
    fn prec(&self, e: Expr) -> u8 {
        if self.bound(e) {
            return 4;
        }
        match self.g.node(e) {
            Node::Less(..) | Node::LessEq(..) | Node::Equal(..) | Node::Select(..) => 0,
            Node::Add(..) | Node::Sub(..) => 1,
            Node::Mul(..) | Node::Div(..) => 2,
            Node::Neg(..) => 3,
            Node::Const(b) if f64::from_bits(b).is_sign_negative() => 3,
            Node::Const(_)
            | Node::Input(_)
            | Node::Sqrt(_)
            | Node::Sin(_)
            | Node::Cos(_)
            | Node::Atan2(..)
            | Node::Abs(_)
            | Node::IsFinite(_) => 4,
        }
    }

    /// `e` as an operand needing at least precedence `min` (strictly more when `strict`).
    fn operand(&self, e: Expr, min: u8, strict: bool) -> L::Out {
        let t = self.term(e);
        let p = self.prec(e);
        if p < min || (strict && p == min) {
            self.syntax.paren(t)
        } else {
            t
        }
    }

    pub(crate) fn term(&self, e: Expr) -> L::Out {
        if self.bound(e) {
            return self.syntax.var(&self.name(e));
        }
        self.definition(e)
    }

    pub(crate) fn definition(&self, e: Expr) -> L::Out {
        let s = &self.syntax;
        match self.g.node(e) {
            Node::Const(b) => self.literal(f64::from_bits(b)),
            Node::Input(i) => s.var(&self.g.input_names()[i as usize]),
            // a right operand of the same precedence is parenthesised for every operator:
            // floating-point `+` and `*` are not associative, and the code must compute exactly
            // the graph's operations (`a + (b + c)` is not `a + b + c`)
            Node::Add(a, b) => s.binary(self.operand(a, 1, false), '+', self.operand(b, 1, true)),
            Node::Sub(a, b) => s.binary(self.operand(a, 1, false), '-', self.operand(b, 1, true)),
            Node::Mul(a, b) => s.binary(self.operand(a, 2, false), '*', self.operand(b, 2, true)),
            Node::Div(a, b) => s.binary(self.operand(a, 2, false), '/', self.operand(b, 2, true)),
            Node::Neg(a) => s.neg(self.operand(a, 3, false)),
            Node::Sqrt(a) => s.call("sqrt", vec![self.term(a)]),
            Node::Sin(a) => s.call("sin", vec![self.term(a)]),
            Node::Cos(a) => s.call("cos", vec![self.term(a)]),
            Node::Abs(a) => s.call("fabs", vec![self.term(a)]),
            Node::Atan2(a, b) => s.call("atan2", vec![self.term(a), self.term(b)]),
            Node::Less(a, b) => {
                s.compare(self.operand(a, 1, false), "<", self.operand(b, 1, false))
            }
            Node::LessEq(a, b) => {
                s.compare(self.operand(a, 1, false), "<=", self.operand(b, 1, false))
            }
            Node::Equal(a, b) => {
                s.compare(self.operand(a, 1, false), "==", self.operand(b, 1, false))
            }
            Node::IsFinite(a) => s.is_finite(self.operand(a, 4, false)),
            Node::Select(c, a, b) => s.select(self.term(c), self.term(a), self.term(b)),
        }
    }
}

/// The statements of a block: `let t = …;` and, for a branch,
/// `let (t1, t2) = if c { …; (a1, a2) } else { …; (b1, b2) };`.
fn rust_block(p: &Printer<'_, RustSyntax>, block: &Block) -> Vec<TokenStream> {
    block
        .stmts
        .iter()
        .map(|st| match st {
            Stmt::Let(e) => {
                let id = ident(&p.name(*e));
                let def = p.definition(*e);
                quote!(let #id = #def;)
            }
            Stmt::If {
                cond,
                selects,
                then,
                other,
            } => {
                let c = p.term(*cond);
                let side = |(b, vals): &(Block, Vec<Expr>)| {
                    let stmts = rust_block(p, b);
                    let vals: Vec<TokenStream> = vals.iter().map(|v| p.term(*v)).collect();
                    if vals.len() == 1 {
                        quote!(#(#stmts)* #(#vals)*)
                    } else {
                        quote!(#(#stmts)* (#(#vals),*))
                    }
                };
                let (a, b) = (side(then), side(other));
                let ids: Vec<Ident> = selects.iter().map(|s| ident(&p.name(*s))).collect();
                if ids.len() == 1 {
                    quote!(let #(#ids)* = if #c { #a } else { #b };)
                } else {
                    quote!(let (#(#ids),*) = if #c { #a } else { #b };)
                }
            }
        })
        .collect()
}

fn shape_type(shape: Shape, ty: &TokenStream) -> TokenStream {
    let n = |k: usize| Literal::usize_unsuffixed(k);
    match shape {
        Shape::Scalar => ty.clone(),
        Shape::Vector(k) => {
            let k = n(k);
            quote!([#ty; #k])
        }
        Shape::Matrix(r, c) => {
            let (r, c) = (n(r), n(c));
            quote!([[#ty; #c]; #r])
        }
    }
}

/// A pattern (or expression) of a field's entries from their names: `x`, `[x_0, x_1]`,
/// `[[m_0_0, m_0_1], [m_1_0, m_1_1]]`.
fn nested(shape: Shape, items: &[TokenStream]) -> TokenStream {
    match shape {
        Shape::Scalar => items[0].clone(),
        Shape::Vector(_) => quote!([#(#items),*]),
        Shape::Matrix(r, c) => {
            let rows: Vec<TokenStream> = (0..r)
                .map(|i| {
                    let row = &items[i * c..(i + 1) * c];
                    quote!([#(#row),*])
                })
                .collect();
            quote!([#(#rows),*])
        }
    }
}

fn docs(text: &str) -> Vec<TokenStream> {
    text.lines()
        .map(|l| {
            let l = format!(" {l}");
            quote!(#[doc = #l])
        })
        .collect()
}

/// The doc of a field: the declaration's, the type in the body and the storage.
pub(crate) fn field_doc(f: &FieldInfo) -> String {
    let mut d = f.doc.clone();
    if !d.ends_with('.') {
        d.push('.');
    }
    let note = if f.group {
        " Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`)."
    } else {
        ""
    };
    format!("{d}\n\n`{}`: {}.{note}", f.kind, f.layout)
}

/// The argument struct in one precision: fields mirroring the declaration, and conversions
/// from and to the flat storage (`StoreArguments::storage` order).
fn args_struct(info: &ArgsInfo, precision: Precision, lanes: Option<usize>) -> TokenStream {
    let ty = if lanes.is_some() {
        quote!(Lanes)
    } else {
        precision.ty()
    };
    let name = ident(info.name);
    let names = entry_names(info);
    let len = Literal::usize_unsuffixed(names.len());
    let mut fields = Vec::new();
    let mut inits = Vec::new();
    let mut k = 0;
    for f in &info.fields {
        let id = ident(f.name);
        let fty = shape_type(f.shape, &ty);
        let d = docs(&field_doc(f));
        fields.push(quote!(#(#d)* pub #id: #fty,));
        let items: Vec<TokenStream> = names[k..k + f.shape.len()]
            .iter()
            .map(|n| {
                let n = ident(n);
                quote!(#n)
            })
            .collect();
        k += f.shape.len();
        let value = nested(f.shape, &items);
        // a scalar's entry has the field's name: shorthand
        inits.push(if f.shape == Shape::Scalar {
            quote!(#id,)
        } else {
            quote!(#id: #value,)
        });
    }
    let all: Vec<TokenStream> = names
        .iter()
        .map(|n| {
            let n = ident(n);
            quote!(#n)
        })
        .collect();
    let fields_pattern = inits.clone();
    let d = docs(&info.doc);
    if let Some(w) = lanes {
        let scalar = precision.ty();
        let m = ident(precision.name());
        let w = Literal::usize_unsuffixed(w);
        let ks: Vec<Literal> = (0..names.len()).map(Literal::usize_unsuffixed).collect();
        return quote! {
            #(#d)*
            #[derive(Clone, Copy, Debug, PartialEq)]
            pub struct #name {
                #(#fields)*
            }
            impl #name {
                /// The arguments of `W` states side by side: lane `l` is `states[l]`.
                #[must_use]
                #[allow(clippy::too_many_lines, clippy::similar_names, clippy::many_single_char_names)]
                pub fn from_lanes(states: &[super::#m::#name; #w]) -> Self {
                    let st: [[#scalar; #len]; #w] = states.map(|a| a.to_storage());
                    #(let #all = Lanes::gather(&st, #ks);)*
                    Self { #(#inits)* }
                }
            }
        };
    }
    quote! {
        #(#d)*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct #name {
            #(#fields)*
        }
        impl #name {
            /// The number of stored entries.
            pub const LEN: usize = #len;
            /// The arguments from their entries in storage order (the fields in order, each
            /// flattened row-major).
            #[must_use]
            #[allow(clippy::too_many_lines, clippy::similar_names, clippy::many_single_char_names)]
            pub const fn from_storage(s: &[#ty; #len]) -> Self {
                let [#(#all),*] = *s;
                Self { #(#inits)* }
            }
            /// The entries in storage order.
            #[must_use]
            #[allow(clippy::too_many_lines, clippy::similar_names, clippy::many_single_char_names)]
            pub const fn to_storage(&self) -> [#ty; #len] {
                let Self { #(#fields_pattern)* } = *self;
                [#(#all),*]
            }
        }
    }
}

/// The Rust tokens of one function in one precision, and its operation count.
pub(crate) fn function(t: &Traced, precision: Precision) -> (TokenStream, OpCount) {
    function_in(t, precision, None)
}

/// [`function`], in lanes form when `lanes` is set (every scalar a `Lanes`).
fn function_in(t: &Traced, precision: Precision, lanes: Option<usize>) -> (TokenStream, OpCount) {
    let t = t.variant(precision);
    let roots: Vec<Expr> = t
        .outputs
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let schedule = schedule(&t.graph, &roots);
    let ops = schedule.worst();
    let live = liveness(&t.graph, &roots);
    let ty = if lanes.is_some() {
        quote!(Lanes)
    } else {
        precision.ty()
    };
    let names = t.graph.input_names();
    let input_live = |k: usize| {
        t.graph
            .nodes()
            .iter()
            .enumerate()
            .any(|(i, n)| matches!(n, Node::Input(x) if *x as usize == k) && live.live[i])
    };
    // each field's pattern (unused entries become `_`)
    let mut fields = Vec::new();
    let mut k = 0usize;
    for f in &t.args.fields {
        let n = f.shape.len();
        let items: Vec<TokenStream> = (k..k + n)
            .map(|i| {
                if input_live(i) {
                    let id = ident(&names[i]);
                    quote!(#id)
                } else {
                    quote!(_)
                }
            })
            .collect();
        let any = (k..k + n).any(input_live);
        k += n;
        fields.push((ident(f.name), nested(f.shape, &items), any, f.shape));
    }
    let printer = Printer {
        g: &t.graph,
        live,
        syntax: RustSyntax(precision, lanes.is_some()),
    };
    let lets = rust_block(&printer, &schedule.block);
    let mut rets = Vec::new();
    let mut rtys = Vec::new();
    for (shape, v) in &t.outputs {
        rtys.push(shape_type(*shape, &ty));
        let items: Vec<TokenStream> = v.iter().map(|e| printer.term(*e)).collect();
        rets.push(nested(*shape, &items));
    }
    let (ret_ty, ret) = if rets.len() == 1 {
        (rtys[0].clone(), rets[0].clone())
    } else {
        (quote!((#(#rtys),*)), quote!((#(#rets),*)))
    };
    let name = ident(&t.name);
    let args_ty = ident(t.args.name);
    let doc = format!(
        "{}\n\nArguments: [`{}`].\n\nOperations: {}.",
        t.doc,
        t.args.name,
        schedule.paths.describe()
    );
    let d = docs(&doc);
    let attrs = quote! {
        #[inline]
        #[must_use]
        #[allow(
            clippy::similar_names,
            clippy::unreadable_literal,
            clippy::too_many_lines,
            clippy::let_and_return,
            clippy::eq_op
        )]
    };
    let doc_lanes = lanes.map(|w| {
        format!(
            " The lanes form of [`super::{}::{}`]: {w} states side by side, lane `l` of each output \
             that function of lane `l` of the arguments, bit for bit.",
            precision.name(),
            t.name
        )
    });
    let d: Vec<TokenStream> = match &doc_lanes {
        Some(text) => vec![quote!(#[doc = #text])],
        None => d,
    };
    let tokens = if t.positional && lanes.is_none() {
        // the body takes the fields by reference (the signature other generators are compared
        // on); the struct version forwards references to them, copying nothing
        let wrapper = ident(&format!("{}_positional", t.name));
        let params: Vec<TokenStream> = t
            .args
            .fields
            .iter()
            .map(|f| {
                let id = ident(f.name);
                let fty = shape_type(f.shape, &ty);
                quote!(#id: &#fty)
            })
            .collect();
        let refs: Vec<TokenStream> = fields.iter().map(|(id, ..)| quote!(&args.#id)).collect();
        let destructure: Vec<TokenStream> = fields
            .iter()
            .map(|(id, pattern, _, _)| quote!(let #pattern = *#id;))
            .collect();
        let doc = format!(
            " [`{}`] with each field of [`{}`] as its own argument, in order.",
            t.name, t.args.name
        );
        quote! {
            #(#d)*
            #[inline]
            #[must_use]
            pub fn #name(args: &#args_ty) -> #ret_ty {
                #wrapper(#(#refs),*)
            }
            #[doc = #doc]
            #attrs
            #[allow(clippy::too_many_arguments)]
            pub fn #wrapper(#(#params),*) -> #ret_ty {
                #(#destructure)*
                #(#lets)*
                #ret
            }
        }
    } else {
        // the struct destructured (wholly unused fields become `_`; a scalar's entry has the
        // field's name: shorthand)
        let patterns: Vec<TokenStream> = fields
            .iter()
            .map(|(id, pattern, any, shape)| match (any, shape) {
                (false, _) => quote!(#id: _),
                (true, Shape::Scalar) => quote!(#id),
                (true, _) => quote!(#id: #pattern),
            })
            .collect();
        quote! {
            #(#d)*
            #attrs
            pub fn #name(args: &#args_ty) -> #ret_ty {
                let #args_ty { #(#patterns),* } = *args;
                #(#lets)*
                #ret
            }
        }
    };
    (tokens, ops)
}

/// The argument structs of a set of functions, each once; an error if two differ under one
/// name, or two functions share a name.
pub(crate) fn structs(functions: &[Traced]) -> Result<Vec<&ArgsInfo>, Error> {
    let mut out: Vec<&ArgsInfo> = Vec::new();
    for (i, t) in functions.iter().enumerate() {
        if functions[..i].iter().any(|u| u.name == t.name) {
            return Err(Error::Duplicate {
                name: t.name.clone(),
            });
        }
        match out.iter().find(|a| a.name == t.args.name) {
            Some(a) if **a != t.args => {
                return Err(Error::Duplicate {
                    name: t.args.name.into(),
                });
            }
            Some(_) => {}
            None => out.push(&t.args),
        }
    }
    Ok(out)
}

/// The conventions every generated module states once.
pub(crate) const CONVENTIONS: &str = "Storage: every argument is a field of plain arrays; a \
matrix is `[[T; columns]; rows]` (row-major); a rotation is a unit quaternion `[x, y, z, w]` \
(SO(2): `[cos θ, sin θ]`), used as given. Jacobian columns of a group argument are its tangent \
coordinates under the right perturbation `X exp(δ)` (rotation first), of a plain argument its \
entries; the Jacobian is `n x m` for `n` outputs and `m` columns.";

/// The whole generated file: one module per precision with every argument struct and function,
/// formatted.
///
/// # Errors
///
/// [`Error`] when two functions declare argument structs of one name with different fields.
pub fn file(functions: &[Traced], precisions: &[Precision]) -> Result<String, Error> {
    let structs = structs(functions)?;
    let mut mods = Vec::new();
    for &p in precisions {
        let types: Vec<TokenStream> = structs.iter().map(|a| args_struct(a, p, None)).collect();
        let fns: Vec<TokenStream> = functions.iter().map(|t| function(t, p).0).collect();
        let m = ident(p.name());
        let doc = docs(&format!(
            "The generated functions in `{}`: written by `kirchhoff-codegen` from generic Rust (do \
             not edit; regenerate).\n\n{CONVENTIONS}",
            p.name()
        ));
        mods.push(quote! {
            #(#doc)*
            pub mod #m {
                #(#types)*
                #(#fns)*
            }
        });
    }
    // the lanes forms: a module per precision and width, with the functions that ask for it
    let mut widths: Vec<usize> = functions
        .iter()
        .flat_map(|t| t.lanes.iter().copied())
        .collect();
    widths.sort_unstable();
    widths.dedup();
    for &p in precisions {
        for &w in &widths {
            let lane_fns: Vec<&Traced> =
                functions.iter().filter(|t| t.lanes.contains(&w)).collect();
            let mut lane_structs: Vec<&ArgsInfo> = Vec::new();
            for t in &lane_fns {
                if !lane_structs.iter().any(|a| a.name == t.args.name) {
                    lane_structs.push(&t.args);
                }
            }
            let types: Vec<TokenStream> = lane_structs
                .iter()
                .map(|a| args_struct(a, p, Some(w)))
                .collect();
            let fns: Vec<TokenStream> = lane_fns
                .iter()
                .map(|t| function_in(t, p, Some(w)).0)
                .collect();
            let m = ident(&format!("{}x{w}", p.name()));
            let lanes = lanes_type(p, w);
            let doc = docs(&format!(
                "The lanes form in `{}`, {w} lanes: the functions of module `{}` on {w} states at \
                 once, each scalar a `Lanes` (structure of arrays).",
                p.name(),
                p.name()
            ));
            mods.push(quote! {
                #(#doc)*
                pub mod #m {
                    #lanes
                    #(#types)*
                    #(#fns)*
                }
            });
        }
    }
    let tokens = quote! {
        #(#mods)*
    };
    let parsed: syn::File = syn::parse2(tokens).map_err(|e| Error::Syntax {
        message: e.to_string(),
    })?;
    Ok(prettyplease::unparse(&parsed))
}

/// The lane type of a module: `W` values operated on together, element by element (each lane
/// the same IEEE operation as the scalar code, so results are bit-identical per lane).
fn lanes_type(p: Precision, w: usize) -> TokenStream {
    let ty = p.ty();
    let w = Literal::usize_unsuffixed(w);
    let zero = match p {
        Precision::F64 => Literal::f64_unsuffixed(0.0),
        Precision::F32 => Literal::f32_unsuffixed(0.0),
    };
    let op = |tr: TokenStream, f: TokenStream, assign: TokenStream| {
        quote! {
            impl core::ops::#tr for Lanes {
                type Output = Self;
                #[inline(always)]
                fn #f(self, o: Self) -> Self {
                    let mut r = self.0;
                    for (x, y) in r.iter_mut().zip(o.0) {
                        *x #assign y;
                    }
                    Self(r)
                }
            }
        }
    };
    let add = op(quote!(Add), quote!(add), quote!(+=));
    let sub = op(quote!(Sub), quote!(sub), quote!(-=));
    let mul = op(quote!(Mul), quote!(mul), quote!(*=));
    let div = op(quote!(Div), quote!(div), quote!(/=));
    quote! {
        /// Independent values side by side; every operation acts on each lane.
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[repr(transparent)]
        pub struct Lanes(pub [#ty; #w]);
        impl Lanes {
            /// Every lane `c`.
            #[inline(always)]
            #[must_use]
            pub const fn splat(c: #ty) -> Self {
                Self([c; #w])
            }
            /// Entry `k` of each lane's storage.
            #[inline]
            #[must_use]
            pub fn gather<const N: usize>(s: &[[#ty; N]; #w], k: usize) -> Self {
                let mut r = [#zero; #w];
                for (x, row) in r.iter_mut().zip(s) {
                    *x = match row.get(k) {
                        Some(v) => *v,
                        None => #zero,
                    };
                }
                Self(r)
            }
        }
        #add
        #sub
        #mul
        #div
        impl core::ops::Neg for Lanes {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                let mut r = self.0;
                for x in &mut r {
                    *x = -*x;
                }
                Self(r)
            }
        }
    }
}
