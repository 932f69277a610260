//! C99 output of the same traced graphs: a header and a source for C and C++ firmware.
//!
//! Each function is written with the same operations in the same order as the Rust one (the
//! printer and its parenthesisation are shared, `emit::Printer`), so that compiled without
//! contraction of multiply-adds (`-ffp-contract=off`) it returns the same bits as the generated
//! Rust. Inputs are `const` arrays (a matrix flat and row-major, `const double i_inv[36]` for a
//! 6x6), outputs are arrays the caller provides (likewise); there is no allocation, no global state and no library call
//! (not even `<math.h>`: the functions use only `+ - * /`).

use crate::emit::{Precision, Printer, Syntax, count, liveness};
use crate::expr::{Expr, Node};
use crate::functions::{Shape, Traced};
use std::fmt::Write as _;

struct CSyntax(Precision);

impl Syntax for CSyntax {
    type Out = String;
    fn literal(&self, c: f64) -> String {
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
}

fn c_type(p: Precision) -> &'static str {
    match p {
        Precision::F64 => "double",
        Precision::F32 => "float",
    }
}

/// A parameter declaration: `const double q[4]`, `double out[6][12]`.
fn declaration(ty: &str, name: &str, shape: Shape, constant: bool) -> String {
    let c = if constant { "const " } else { "" };
    match shape {
        Shape::Scalar if constant => format!("{ty} {name}"),
        Shape::Scalar => format!("{ty} *{name}"),
        Shape::Vector(n) => format!("{c}{ty} {name}[{n}]"),
        // flat and row-major: a `[r][c]` parameter would make ISO C reject a non-const argument
        Shape::Matrix(r, k) => format!("{c}{ty} {name}[{}]", r * k),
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

/// The prefix of every C name of a precision: `kirchhoff_f64_`.
pub fn prefix(p: Precision) -> String {
    format!("kirchhoff_{}_", p.name())
}

fn signature(t: &Traced, p: Precision) -> String {
    let ty = c_type(p);
    let mut params: Vec<String> = t
        .args
        .iter()
        .map(|a| declaration(ty, a.name, a.shape, true))
        .collect();
    for ((shape, _), name) in t.outputs.iter().zip(output_names(t)) {
        params.push(declaration(ty, &name, *shape, false));
    }
    format!("void {}{}({})", prefix(p), t.name, params.join(", "))
}

fn comment(t: &Traced, p: Precision) -> String {
    let roots: Vec<Expr> = t
        .outputs
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let ops = count(&t.graph, &roots);
    let mut s = String::from("/*\n");
    for line in t.doc.lines() {
        let _ = writeln!(s, " * {}", line.replace("*/", "* /"));
    }
    let shape_text = |shape: Shape| match shape {
        Shape::Scalar => "a number".to_string(),
        Shape::Vector(n) => format!("{n} numbers"),
        Shape::Matrix(r, k) => format!("a {r}x{k} matrix, row-major"),
    };
    let _ = writeln!(s, " *\n * Arguments ({}):", c_type(p));
    for a in &t.args {
        let _ = writeln!(
            s,
            " *   {} ({}): {}",
            a.name,
            shape_text(a.shape),
            a.doc.replace("*/", "* /")
        );
    }
    for ((shape, _), name) in t.outputs.iter().zip(output_names(t)) {
        let _ = writeln!(s, " *   {name} (output, {})", shape_text(*shape));
    }
    let _ = writeln!(
        s,
        " *\n * Operations: {} ({} additions and subtractions, {} multiplications, {} divisions, \
         {} negations, {} function calls).\n */",
        ops.total(),
        ops.add,
        ops.mul,
        ops.div,
        ops.neg,
        ops.call
    );
    s
}

/// The C definition of one function in one precision.
pub fn function(t: &Traced, p: Precision) -> String {
    let roots: Vec<Expr> = t
        .outputs
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let live = liveness(&t.graph, &roots);
    let ty = c_type(p);
    let names = t.graph.input_names();
    let mut body = String::new();
    // the live inputs, read once from the argument arrays
    let mut k = 0usize;
    for a in &t.args {
        let mut any = false;
        for i in 0..a.shape.len() {
            let used = t
                .graph
                .nodes()
                .iter()
                .enumerate()
                .any(|(n, node)| *node == Node::Input((k + i) as u32) && live.live[n]);
            if used {
                any = true;
                let src = match a.shape {
                    Shape::Scalar => a.name.to_string(),
                    Shape::Vector(_) | Shape::Matrix(..) => format!("{}[{i}]", a.name),
                };
                let _ = writeln!(body, "    const {ty} {} = {src};", names[k + i]);
            }
        }
        if !any {
            let _ = writeln!(body, "    (void){};", a.name);
        }
        k += a.shape.len();
    }
    let printer = Printer {
        g: &t.graph,
        live,
        syntax: CSyntax(p),
    };
    for (i, n) in t.graph.nodes().iter().enumerate() {
        let e = Expr(i as u32);
        if printer.live.live[i] && printer.bound(e) && !matches!(n, Node::Const(_) | Node::Input(_))
        {
            let _ = writeln!(body, "    const {ty} t{i} = {};", printer.definition(e));
        }
    }
    for ((shape, v), name) in t.outputs.iter().zip(output_names(t)) {
        for (j, e) in v.iter().enumerate() {
            let dst = match shape {
                Shape::Scalar => format!("*{name}"),
                Shape::Vector(_) | Shape::Matrix(..) => format!("{name}[{j}]"),
            };
            let _ = writeln!(body, "    {dst} = {};", printer.term(*e));
        }
    }
    format!("{}{} {{\n{body}}}\n", comment(t, p), signature(t, p))
}

/// The header and the source for one precision: `(kirchhoff_generated_f64.h, .c)`.
pub fn files(functions: &[Traced], p: Precision) -> (String, String) {
    let guard = format!("KIRCHHOFF_GENERATED_{}_H", p.name().to_uppercase());
    let stem = crate::export_file_stem(p);
    let intro = format!(
        "/* Kirchhoff's generated controller code ({}), written by kirchhoff-codegen from the\n \
         * generic code of kirchhoff-dynamics: C99, no allocation, no globals, no library calls.\n \
         * Do not edit; regenerate with `cargo run -p kirchhoff-codegen -- export --lang c`. */\n",
        c_type(p)
    );
    let mut h = format!(
        "{intro}#ifndef {guard}\n#define {guard}\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n"
    );
    for t in functions {
        h.push_str(&comment(t, p));
        let _ = writeln!(h, "{};\n", signature(t, p));
    }
    h.push_str("#ifdef __cplusplus\n}\n#endif\n\n#endif\n");
    let mut c = format!("{intro}#include \"{stem}.h\"\n\n");
    for t in functions {
        c.push_str(&function(t, p));
        c.push('\n');
    }
    (h, c)
}
