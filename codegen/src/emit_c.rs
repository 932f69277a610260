//! C99 output of the same traced graphs: a header and a source for C and C++ firmware.
//!
//! Each function is written with the same operations in the same order as the Rust one (the
//! printer and its parenthesisation are shared, `emit::Printer`), so that compiled without
//! contraction of multiply-adds (`-ffp-contract=off`) it returns the same bits as the generated
//! Rust. The arguments are a `const` pointer to a struct mirroring the Rust argument struct
//! (`kirchhoff_f64_tracking_args`, a matrix as `double i_inv[6][6]`); outputs are arrays the
//! caller provides (a matrix flat and row-major, `double out1[72]` for a 6x12). There is no
//! allocation, no global state and no library call (not even `<math.h>`: the functions use only
//! `+ - * /`).

use crate::args::ArgsInfo;
use crate::declarations::Declarations;
use crate::emit::{Precision, Printer, Syntax, field_doc};
use crate::error::Error;
use crate::expr::{Expr, Node};
use crate::kinds::Shape;
use crate::ops::liveness;
use crate::schedule::{Block, Stmt, schedule};
use crate::trace::Traced;
use std::fmt::Write as _;

struct CSyntax(Precision);

impl Syntax for CSyntax {
    type Out = String;
    fn literal(&self, c: f64) -> String {
        if !c.is_finite() {
            // only past a traced condition: math.h's constants
            return if c.is_nan() {
                "NAN".into()
            } else {
                "INFINITY".into()
            };
        }
        // the shortest text that reads back to the same value, made a floating literal
        let mut s = match self.0 {
            Precision::F64 => format!("{c:?}"),
            Precision::F32 => format!("{:?}", c as f32),
        };
        if !s.contains(['.', 'e', 'E']) {
            s.push_str(".0");
        }
        if self.0 == Precision::F32 {
            s.push('f');
        }
        s
    }
    fn var(&self, name: &str) -> String {
        name.to_string()
    }
    fn paren(&self, a: String) -> String {
        format!("({a})")
    }
    fn binary(&self, a: String, op: char, b: String) -> String {
        format!("{a} {op} {b}")
    }
    fn neg(&self, a: String) -> String {
        // `--x` would read as a decrement
        if a.starts_with('-') {
            format!("-({a})")
        } else {
            format!("-{a}")
        }
    }
    fn call(&self, f: &str, args: Vec<String>) -> String {
        let suffix = if self.0 == Precision::F32 { "f" } else { "" };
        format!("{f}{suffix}({})", args.join(", "))
    }
    fn compare(&self, a: String, op: &str, b: String) -> String {
        format!("{a} {op} {b}")
    }
    fn is_finite(&self, a: String) -> String {
        format!("isfinite({a})")
    }
    fn select(&self, c: String, a: String, b: String) -> String {
        format!("({c} ? {a} : {b})")
    }
}

/// The statements of a block at an indentation depth: `const double t = …;` and, for a branch,
/// the results declared, then `if (c) { … t1 = a1; } else { … t1 = b1; }`.
fn c_block(p: &Printer<'_, CSyntax>, block: &Block, ty: &str, depth: usize, out: &mut String) {
    let pad = "    ".repeat(depth);
    for st in &block.stmts {
        match st {
            Stmt::Let(e) => {
                let kind = if p.g.node(*e).is_condition() {
                    "int"
                } else {
                    ty
                };
                let _ = writeln!(
                    out,
                    "{pad}const {kind} {} = {};",
                    p.name(*e),
                    p.definition(*e)
                );
            }
            Stmt::If {
                cond,
                selects,
                then,
                other,
            } => {
                let names: Vec<String> = selects.iter().map(|s| p.name(*s)).collect();
                let _ = writeln!(out, "{pad}{ty} {};", names.join(", "));
                let _ = writeln!(out, "{pad}if ({}) {{", p.term(*cond));
                for (k, (b, vals)) in [&**then, &**other].into_iter().enumerate() {
                    if k == 1 {
                        let _ = writeln!(out, "{pad}}} else {{");
                    }
                    c_block(p, b, ty, depth + 1, out);
                    for (name, v) in names.iter().zip(vals) {
                        let _ = writeln!(out, "{pad}    {name} = {};", p.term(*v));
                    }
                }
                let _ = writeln!(out, "{pad}}}");
            }
        }
    }
}

fn c_type(p: Precision) -> &'static str {
    match p {
        Precision::F64 => "double",
        Precision::F32 => "float",
    }
}

/// An output parameter: `double *out` for a scalar, `double out[6]`, `double out[72]` for a 6x12
/// (flat and row-major).
fn output_declaration(ty: &str, name: &str, shape: Shape) -> String {
    match shape {
        Shape::Scalar => format!("{ty} *{name}"),
        Shape::Vector(n) => format!("{ty} {name}[{n}]"),
        Shape::Matrix(r, k) => format!("{ty} {name}[{}]", r * k),
    }
}

/// The output parameters' names: `out` for one output, `out0`, `out1`, … for several.
fn output_names(t: &Traced) -> Vec<String> {
    if t.outputs.len() == 1 {
        vec!["out".into()]
    } else {
        (0..t.outputs.len()).map(|k| format!("out{k}")).collect()
    }
}

/// `TrackingArgs` → `tracking_args`.
fn snake(name: &str) -> String {
    let mut s = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_ascii_uppercase() {
            if i > 0 {
                s.push('_');
            }
            s.push(c.to_ascii_lowercase());
        } else {
            s.push(c);
        }
    }
    s
}

/// The C names of one declaration set in one precision.
#[derive(Clone, Debug)]
pub struct Names {
    /// The precision.
    pub precision: Precision,
    /// The prefix of every symbol: `kirchhoff_f64_` (the set's prefix and the precision).
    pub prefix: String,
}

impl Names {
    /// The names of `set` in precision `p`.
    pub fn of(set: &Declarations, p: Precision) -> Self {
        Self {
            precision: p,
            prefix: format!("{}_{}_", set.symbol_prefix(), p.name()),
        }
    }
}

/// The C name of an argument struct: `kirchhoff_f64_tracking_args`.
pub fn struct_name(info: &ArgsInfo, n: &Names) -> String {
    format!("{}{}", n.prefix, snake(info.name))
}

fn block_comment(text: &str, indent: &str) -> String {
    let mut s = format!("{indent}/*\n");
    for line in text.lines() {
        let line = line.replace("*/", "* /");
        if line.is_empty() {
            let _ = writeln!(s, "{indent} *");
        } else {
            let _ = writeln!(s, "{indent} * {line}");
        }
    }
    let _ = writeln!(s, "{indent} */");
    s
}

/// The typedef of an argument struct: the Rust struct's fields, a matrix as `[rows][columns]`.
fn struct_typedef(info: &ArgsInfo, n: &Names) -> String {
    let ty = c_type(n.precision);
    let name = struct_name(info, n);
    let mut s = block_comment(&info.doc, "");
    let _ = writeln!(s, "typedef struct {name} {{");
    for f in &info.fields {
        s.push_str(&block_comment(&field_doc(f), "    "));
        let _ = match f.shape {
            Shape::Scalar => writeln!(s, "    {ty} {};", f.name),
            Shape::Vector(n) => writeln!(s, "    {ty} {}[{n}];", f.name),
            Shape::Matrix(r, c) => writeln!(s, "    {ty} {}[{r}][{c}];", f.name),
        };
    }
    let _ = writeln!(s, "}} {name};\n");
    s
}

fn signature(t: &Traced, n: &Names) -> String {
    let ty = c_type(n.precision);
    let mut params = vec![format!("const {} *args", struct_name(&t.args, n))];
    for ((shape, _), name) in t.outputs.iter().zip(output_names(t)) {
        params.push(output_declaration(ty, &name, *shape));
    }
    format!("void {}{}({})", n.prefix, t.name, params.join(", "))
}

fn comment(t: &Traced, n: &Names) -> String {
    let t = t.variant(n.precision);
    let ops = t.paths().describe();
    let shape_text = |shape: Shape| match shape {
        Shape::Scalar => "a number".to_string(),
        Shape::Vector(n) => format!("{n} numbers"),
        Shape::Matrix(r, k) => format!("a {r}x{k} matrix, row-major"),
    };
    let mut s = format!("{}\n\nArguments: `{}`.\n", t.doc, struct_name(&t.args, n));
    for ((shape, _), name) in t.outputs.iter().zip(output_names(t)) {
        let _ = writeln!(s, "Output `{name}`: {}.", shape_text(*shape));
    }
    let _ = write!(s, "\nOperations: {ops}.");
    block_comment(&s, "")
}

/// The C definition of one function in one precision.
pub(crate) fn function(t: &Traced, n: &Names) -> String {
    let t = t.variant(n.precision);
    let p = n.precision;
    let roots: Vec<Expr> = t
        .outputs
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let live = liveness(&t.graph, &roots);
    let ty = c_type(p);
    let names = t.graph.input_names();
    let mut body = String::new();
    // the live inputs, read once from the argument struct
    let mut k = 0usize;
    let mut any = false;
    for f in &t.args.fields {
        for i in 0..f.shape.len() {
            let used = t.graph.nodes().iter().enumerate().any(|(n, node)| {
                matches!(node, Node::Input(x) if *x as usize == k + i) && live.live[n]
            });
            if used {
                any = true;
                let src = match f.shape {
                    Shape::Scalar => format!("args->{}", f.name),
                    Shape::Vector(_) => format!("args->{}[{i}]", f.name),
                    Shape::Matrix(_, c) => format!("args->{}[{}][{}]", f.name, i / c, i % c),
                };
                let _ = writeln!(body, "    const {ty} {} = {src};", names[k + i]);
            }
        }
        k += f.shape.len();
    }
    if !any {
        body.push_str("    (void)args;\n");
    }
    let printer = Printer {
        g: &t.graph,
        live,
        syntax: CSyntax(p),
    };
    c_block(
        &printer,
        &schedule(&t.graph, &roots).block,
        ty,
        1,
        &mut body,
    );
    for ((shape, v), name) in t.outputs.iter().zip(output_names(t)) {
        for (j, e) in v.iter().enumerate() {
            let dst = match shape {
                Shape::Scalar => format!("*{name}"),
                Shape::Vector(_) | Shape::Matrix(..) => format!("{name}[{j}]"),
            };
            let _ = writeln!(body, "    {dst} = {};", printer.term(*e));
        }
    }
    format!("{}{} {{\n{body}}}\n", comment(t, n), signature(t, n))
}

/// The header and the source of a declaration set for one precision, named after the set
/// (`kirchhoff_generated_f64.h` and `.c`, [`Declarations::file_stem`]): its include guard and
/// symbol prefix are the set's, so that two sets live in one firmware.
///
/// # Errors
///
/// [`Error`] when two functions declare argument structs of one name with different fields.
pub fn files(
    set: &Declarations,
    functions: &[Traced],
    p: Precision,
) -> Result<(String, String), Error> {
    let structs = crate::emit::structs(functions)?;
    let n = Names::of(set, p);
    let stem = set.file_stem(p);
    let guard = format!("{}_H", stem.to_uppercase());
    // math.h only where a function calls it (square roots, trigonometry, finiteness)
    let math = functions.iter().any(|t| {
        let o = t.variant(p).ops();
        o.sqrt + o.trig + o.abs + o.cmp > 0
    });
    let intro = block_comment(
        &set.header_text(
            c_type(p),
            if math {
                "C99, no allocation, no globals; math.h's functions (link with -lm)"
            } else {
                "C99, no allocation, no globals, no library calls"
            },
        ),
        "",
    );
    let mut h = format!(
        "{intro}#ifndef {guard}\n#define {guard}\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n"
    );
    h.push_str(&block_comment(crate::emit::CONVENTIONS, ""));
    h.push('\n');
    for a in structs {
        h.push_str(&struct_typedef(a, &n));
    }
    for t in functions {
        h.push_str(&comment(t, &n));
        let _ = writeln!(h, "{};\n", signature(t, &n));
    }
    h.push_str("#ifdef __cplusplus\n}\n#endif\n\n#endif\n");
    let mut c = format!("{intro}#include \"{stem}.h\"\n");
    if math {
        c.push_str("#include <math.h>\n");
    }
    c.push('\n');
    for t in functions {
        c.push_str(&function(t, &n));
        c.push('\n');
    }
    Ok((h, c))
}
