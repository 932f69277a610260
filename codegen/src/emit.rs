//! From a traced graph to Rust: dead-code elimination, common subexpressions bound once,
//! operation counts, and emission through `quote`, checked by `syn` and formatted by
//! `prettyplease`.
//!
//! A node used more than once (or an output) becomes a `let`; a node used once is written inline
//! in its user. Inputs are destructured from plain arrays, so the code has no indexing and no
//! possible panic.

use crate::expr::{Expr, Graph, Node};
use crate::functions::{Shape, Traced};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// The scalar of an emitted variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// `f64`.
    F64,
    /// `f32`.
    F32,
}

impl Precision {
    fn ty(self) -> TokenStream {
        match self {
            Precision::F64 => quote!(f64),
            Precision::F32 => quote!(f32),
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
    /// Calls of functions (`sqrt`, `sin`, ...); the generated code has none.
    pub call: usize,
}

impl OpCount {
    /// All operations.
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.neg + self.call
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

/// Counts the operations needed for `roots`.
pub fn count(g: &Graph, roots: &[Expr]) -> OpCount {
    let l = liveness(g, roots);
    let mut c = OpCount::default();
    for (i, n) in g.nodes().iter().enumerate() {
        if !l.live[i] {
            continue;
        }
        match n {
            Node::Add(..) | Node::Sub(..) => c.add += 1,
            Node::Mul(..) => c.mul += 1,
            Node::Div(..) => c.div += 1,
            Node::Neg(..) => c.neg += 1,
            Node::Const(_) | Node::Input(_) => {}
        }
    }
    c
}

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
}

/// Rust tokens.
struct RustSyntax(Precision);

impl Syntax for RustSyntax {
    type Out = TokenStream;
    fn literal(&self, c: f64) -> TokenStream {
        let lit = match self.0 {
            Precision::F64 => Literal::f64_unsuffixed(c),
            Precision::F32 => Literal::f32_unsuffixed(c as f32),
        };
        quote!(#lit)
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
}

pub(crate) struct Printer<'a, L: Syntax> {
    pub(crate) g: &'a Graph,
    pub(crate) live: Live,
    pub(crate) syntax: L,
}

impl<L: Syntax> Printer<'_, L> {
    pub(crate) fn bound(&self, e: Expr) -> bool {
        let i = e.0 as usize;
        !matches!(self.g.nodes()[i], Node::Const(_) | Node::Input(_)) && self.live.uses[i] > 1
    }

    fn literal(&self, c: f64) -> L::Out {
        let lit = self.syntax.literal(c.abs());
        if c < 0.0 { self.syntax.neg(lit) } else { lit }
    }

    /// Precedence of a node as written: 1 for `+ -`, 2 for `* /`, 3 for unary minus, 4 atoms.
    fn prec(&self, e: Expr) -> u8 {
        if self.bound(e) {
            return 4;
        }
        match self.g.node(e) {
            Node::Add(..) | Node::Sub(..) => 1,
            Node::Mul(..) | Node::Div(..) => 2,
            Node::Neg(..) => 3,
            Node::Const(b) if f64::from_bits(b) < 0.0 => 3,
            Node::Const(_) | Node::Input(_) => 4,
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
            return self.syntax.var(&format!("t{}", e.0));
        }
        self.definition(e)
    }

    pub(crate) fn definition(&self, e: Expr) -> L::Out {
        let s = &self.syntax;
        match self.g.node(e) {
            Node::Const(b) => self.literal(f64::from_bits(b)),
            Node::Input(i) => s.var(&self.g.input_names()[i as usize]),
            Node::Add(a, b) => s.binary(self.operand(a, 1, false), '+', self.operand(b, 1, false)),
            Node::Sub(a, b) => s.binary(self.operand(a, 1, false), '-', self.operand(b, 1, true)),
            Node::Mul(a, b) => s.binary(self.operand(a, 2, false), '*', self.operand(b, 2, false)),
            Node::Div(a, b) => s.binary(self.operand(a, 2, false), '/', self.operand(b, 2, true)),
            Node::Neg(a) => s.neg(self.operand(a, 3, false)),
        }
    }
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

/// The Rust tokens of one function in one precision, and its operation count.
pub fn function(t: &Traced, precision: Precision) -> (TokenStream, OpCount) {
    let roots: Vec<Expr> = t
        .outputs
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let ops = count(&t.graph, &roots);
    let live = liveness(&t.graph, &roots);
    let ty = precision.ty();
    // arguments and their destructuring (unused entries become `_`)
    let mut params = Vec::new();
    let mut destructure = Vec::new();
    let mut k = 0usize;
    let names = t.graph.input_names();
    let input_live = |k: usize| {
        t.graph
            .nodes()
            .iter()
            .enumerate()
            .any(|(i, n)| *n == Node::Input(k as u32) && live.live[i])
    };
    for a in &t.args {
        let name = ident(a.name);
        let aty = shape_type(a.shape, &ty);
        params.push(quote!(#name: &#aty));
        let pat = |k: usize| -> TokenStream {
            if input_live(k) {
                let id = ident(&names[k]);
                quote!(#id)
            } else {
                quote!(_)
            }
        };
        let pattern = match a.shape {
            Shape::Scalar => {
                let p = pat(k);
                k += 1;
                p
            }
            Shape::Vector(n) => {
                let items: Vec<TokenStream> = (0..n).map(|i| pat(k + i)).collect();
                k += n;
                quote!([#(#items),*])
            }
            Shape::Matrix(r, c) => {
                let rows: Vec<TokenStream> = (0..r)
                    .map(|i| {
                        let items: Vec<TokenStream> = (0..c).map(|j| pat(k + i * c + j)).collect();
                        quote!([#(#items),*])
                    })
                    .collect();
                k += r * c;
                quote!([#(#rows),*])
            }
        };
        destructure.push(quote!(let #pattern = *#name;));
    }
    let printer = Printer {
        g: &t.graph,
        live,
        syntax: RustSyntax(precision),
    };
    let mut lets = Vec::new();
    for (i, n) in t.graph.nodes().iter().enumerate() {
        let e = Expr(i as u32);
        if printer.live.live[i] && printer.bound(e) && !matches!(n, Node::Const(_) | Node::Input(_))
        {
            let id = ident(&format!("t{i}"));
            let def = printer.definition(e);
            lets.push(quote!(let #id = #def;));
        }
    }
    let mut rets = Vec::new();
    let mut rtys = Vec::new();
    for (shape, v) in &t.outputs {
        rtys.push(shape_type(*shape, &ty));
        let items: Vec<TokenStream> = v.iter().map(|e| printer.term(*e)).collect();
        rets.push(match shape {
            Shape::Scalar => items[0].clone(),
            Shape::Vector(_) => quote!([#(#items),*]),
            Shape::Matrix(r, c) => {
                let rows: Vec<TokenStream> = (0..*r)
                    .map(|i| {
                        let row = &items[i * c..(i + 1) * c];
                        quote!([#(#row),*])
                    })
                    .collect();
                quote!([#(#rows),*])
            }
        });
    }
    let (ret_ty, ret) = if rets.len() == 1 {
        (rtys[0].clone(), rets[0].clone())
    } else {
        (quote!((#(#rtys),*)), quote!((#(#rets),*)))
    };
    let name = ident(t.name);
    let mut doc = format!(" {}\n\n Arguments:\n", t.doc);
    for a in &t.args {
        doc.push_str(&format!(" * `{}`: {}\n", a.name, a.doc));
    }
    doc.push_str(&format!(
        "\n Operations: {} ({} additions and subtractions, {} multiplications, {} divisions, {} \
         negations, {} function calls).",
        ops.total(),
        ops.add,
        ops.mul,
        ops.div,
        ops.neg,
        ops.call
    ));
    let docs: Vec<TokenStream> = doc.lines().map(|l| quote!(#[doc = #l])).collect();
    let tokens = quote! {
        #(#docs)*
        #[inline]
        #[must_use]
        #[allow(clippy::too_many_arguments, clippy::similar_names, clippy::unreadable_literal)]
        pub fn #name(#(#params),*) -> #ret_ty {
            #(#destructure)*
            #(#lets)*
            #ret
        }
    };
    (tokens, ops)
}

/// The whole generated file: one module per precision with every function, formatted.
pub fn file(functions: &[Traced], precisions: &[Precision]) -> Result<String, syn::Error> {
    let mut mods = Vec::new();
    for &p in precisions {
        let fns: Vec<TokenStream> = functions.iter().map(|t| function(t, p).0).collect();
        let m = ident(p.name());
        let doc = format!(
            " The generated functions in `{}`: written by `kirchhoff-codegen` from the generic code of \
             `kirchhoff-dynamics` (do not edit; regenerate).",
            p.name()
        );
        mods.push(quote! {
            #[doc = #doc]
            pub mod #m {
                #(#fns)*
            }
        });
    }
    let tokens = quote! {
        #(#mods)*
    };
    let parsed: syn::File = syn::parse2(tokens)?;
    Ok(prettyplease::unparse(&parsed))
}
