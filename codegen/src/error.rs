//! What the generator refuses, and why: [`Error`], and the rules for the names it emits.

use std::fmt;

/// Why a function cannot be generated. Each names the function, and the argument where there
/// is one.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A name that cannot be used in generated Rust and C.
    InvalidName {
        /// The function.
        function: String,
        /// The name.
        name: String,
        /// Why.
        reason: &'static str,
    },
    /// Two fields whose entries get the same local name in the generated code (`x: Vector3`
    /// gives `x_0`, `x_1`, `x_2`, which a scalar `x_0` would shadow).
    NameCollision {
        /// The function.
        function: String,
        /// The local both would define.
        local: String,
        /// The two fields.
        fields: (String, String),
    },
    /// Two functions, or two different argument structs, with the same name.
    Duplicate {
        /// The name.
        name: String,
    },
    /// A Jacobian or an affine recomposition asked for an argument the struct does not have.
    UnknownArgument {
        /// The function.
        function: String,
        /// The argument asked for.
        argument: String,
        /// The arguments there are.
        available: Vec<&'static str>,
    },
    /// An argument named twice in one request.
    RepeatedArgument {
        /// The function.
        function: String,
        /// The argument.
        argument: String,
    },
    /// A Jacobian with respect to no argument.
    EmptyJacobian {
        /// The function.
        function: String,
    },
    /// An affine recomposition that cannot apply: a group argument, an argument the Jacobian
    /// is not taken with respect to, no Jacobian, or columns that depend on the argument.
    NotAffine {
        /// The function.
        function: String,
        /// The argument.
        argument: String,
        /// Why.
        reason: &'static str,
    },
    /// A form (for the Jacobian or the recomposition) with other arguments or output.
    FormMismatch {
        /// The function.
        function: String,
        /// Which form.
        form: &'static str,
    },
    /// A branch on a symbolic value (`==` or `is_zero` of a traced scalar).
    SymbolicBranch {
        /// The function.
        function: String,
        /// The operation.
        operation: &'static str,
        /// The arguments the compared values depend on.
        arguments: Vec<&'static str>,
    },
    /// An operation with no generated form (`to_f64` of a traced value).
    Untraceable {
        /// The function.
        function: String,
        /// The operation.
        operation: &'static str,
        /// The arguments its operand depends on.
        arguments: Vec<&'static str>,
    },
    /// A division by the constant zero.
    DivisionByZero {
        /// The function.
        function: String,
        /// The arguments the numerator depends on.
        arguments: Vec<&'static str>,
    },
    /// A non-finite constant.
    NonFinite {
        /// The function.
        function: String,
        /// The value.
        value: f64,
    },
    /// The body panicked while it was traced.
    Panicked {
        /// The function.
        function: String,
        /// The panic's message.
        message: String,
    },
    /// The generated file cannot be written.
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
    /// The emitted code does not parse (a defect of the generator).
    Syntax {
        /// The parser's message.
        message: String,
    },
}

fn list(a: &[&str]) -> String {
    if a.is_empty() {
        "no argument (constants only)".into()
    } else {
        a.iter()
            .map(|s| format!("`{s}`"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidName {
                function,
                name,
                reason,
            } => write!(f, "{function}: the name `{name}` cannot be used: {reason}"),
            Error::NameCollision {
                function,
                local,
                fields,
            } => write!(
                f,
                "{function}: fields `{}` and `{}` both give the generated local `{local}` (an \
                 entry of a vector or matrix field is named `field_i`); rename one of them",
                fields.0, fields.1
            ),
            Error::Duplicate { name } => write!(
                f,
                "`{name}` is declared twice (functions and argument structs need distinct names)"
            ),
            Error::UnknownArgument {
                function,
                argument,
                available,
            } => write!(
                f,
                "{function}: no argument `{argument}` (the arguments are {})",
                list(available)
            ),
            Error::RepeatedArgument { function, argument } => {
                write!(f, "{function}: argument `{argument}` is named twice")
            }
            Error::EmptyJacobian { function } => {
                write!(f, "{function}: a Jacobian with respect to no argument")
            }
            Error::NotAffine {
                function,
                argument,
                reason,
            } => write!(
                f,
                "{function}: cannot recompose the value as affine in `{argument}`: {reason}"
            ),
            Error::FormMismatch { function, form } => write!(
                f,
                "{function}: the {form} form has other arguments or another output than the function"
            ),
            Error::SymbolicBranch {
                function,
                operation,
                arguments,
            } => write!(
                f,
                "{function}: the body branches on a traced value (`{operation}` of values depending on {}); generated code cannot take a branch decided by its inputs",
                list(arguments)
            ),
            Error::Untraceable {
                function,
                operation,
                arguments,
            } => write!(
                f,
                "{function}: the body calls `{operation}` on a value depending on {}, which the generated code would only know when it runs; keep the value traced (a comparison such as `x < y` is traced as a branch)",
                list(arguments)
            ),
            Error::DivisionByZero {
                function,
                arguments,
            } => write!(
                f,
                "{function}: division by zero (the numerator depends on {})",
                list(arguments)
            ),
            Error::NonFinite { function, value } => {
                write!(f, "{function}: the constant {value} is not finite")
            }
            Error::Panicked { function, message } => {
                write!(f, "{function}: the body panicked while traced: {message}")
            }
            Error::Io { path, message } => write!(f, "cannot write {path}: {message}"),
            Error::Syntax { message } => write!(f, "generated code does not parse: {message}"),
        }
    }
}

impl std::error::Error for Error {}

const KEYWORDS: &[&str] = &[
    // Rust
    "as",
    "async",
    "await",
    "break",
    "const",
    "continue",
    "crate",
    "dyn",
    "else",
    "enum",
    "extern",
    "false",
    "fn",
    "for",
    "gen",
    "if",
    "impl",
    "in",
    "let",
    "loop",
    "match",
    "mod",
    "move",
    "mut",
    "pub",
    "ref",
    "return",
    "self",
    "static",
    "struct",
    "super",
    "trait",
    "true",
    "type",
    "unsafe",
    "use",
    "where",
    "while",
    "abstract",
    "become",
    "box",
    "do",
    "final",
    "macro",
    "override",
    "priv",
    "try",
    "typeof",
    "unsized",
    "virtual",
    "yield", // C99
    "auto",
    "case",
    "char",
    "default",
    "double",
    "float",
    "goto",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "short",
    "signed",
    "sizeof",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "_Bool",
    "_Complex",
    "_Imaginary",
    "bool", // C++ (the C header is
    // included from C++ too)
    "alignas",
    "alignof",
    "and",
    "and_eq",
    "asm",
    "bitand",
    "bitor",
    "catch",
    "char8_t",
    "char16_t",
    "char32_t",
    "class",
    "co_await",
    "co_return",
    "co_yield",
    "compl",
    "concept",
    "consteval",
    "constexpr",
    "constinit",
    "const_cast",
    "decltype",
    "delete",
    "dynamic_cast",
    "explicit",
    "export",
    "friend",
    "mutable",
    "namespace",
    "new",
    "noexcept",
    "not",
    "not_eq",
    "nullptr",
    "operator",
    "or",
    "or_eq",
    "private",
    "protected",
    "public",
    "reinterpret_cast",
    "requires",
    "static_assert",
    "static_cast",
    "template",
    "this",
    "thread_local",
    "throw",
    "typeid",
    "typename",
    "using",
    "wchar_t",
    "xor",
    "xor_eq", // the generated code's own names
    "args",
    "out",
    "out0",
    "out1",
];

/// A function or field name: lower-case snake case, not a keyword of Rust or C, and not a name
/// the generated code uses itself (`t12` temporaries, `args`, `out`).
pub(crate) fn check_name(function: &str, name: &str) -> Result<(), Error> {
    let bad = |reason| {
        Err(Error::InvalidName {
            function: function.into(),
            name: name.into(),
            reason,
        })
    };
    let mut chars = name.chars();
    if !chars.next().is_some_and(|c| c.is_ascii_lowercase())
        || !name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
    {
        return bad("names are lower-case ASCII letters, digits and `_`, starting with a letter");
    }
    if KEYWORDS.contains(&name) {
        return bad("it is a keyword of Rust, C or C++, or a name of the generated code");
    }
    if name.len() > 1 && name.starts_with('t') && name[1..].chars().all(|c| c.is_ascii_digit()) {
        return bad("names `t<digits>` are the generated code's temporaries");
    }
    Ok(())
}

/// A struct name: CamelCase ASCII.
pub(crate) fn check_type_name(function: &str, name: &str) -> Result<(), Error> {
    if !name.chars().next().is_some_and(|c| c.is_ascii_uppercase())
        || !name.chars().all(|c| c.is_ascii_alphanumeric())
    {
        return Err(Error::InvalidName {
            function: function.into(),
            name: name.into(),
            reason: "argument structs are CamelCase ASCII",
        });
    }
    Ok(())
}
