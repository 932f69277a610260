//! Scenario files: TOML written by hand (`kirchhoff default-config` prints one) or the
//! `manifest.json` of an earlier run, parsed into [`Scenario`] with typed errors.
//!
//! The format is chosen by the file's extension, `.toml` or `.json` in any case; anything else
//! is refused rather than guessed. Files over [`MAX_CONFIG_BYTES`] are refused before parsing,
//! and error messages quote at most [`MAX_QUOTE`] characters of the input.
//!
//! ```
//! use kirchhoff_dynamics::config::{Format, parse};
//! let s = parse("[helix]\nradius = 3.0\n", Format::Toml).unwrap();
//! assert_eq!(s.helix.radius, 3.0);
//! let e = parse("[helix]\nradius = \"big\"\n", Format::Toml).unwrap_err();
//! assert!(e.to_string().contains("line 2"), "{e}");
//! ```

use crate::scenario::Scenario;
use core::fmt;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The largest scenario file read (1 MiB; a scenario is a few KB).
pub const MAX_CONFIG_BYTES: u64 = 1 << 20;
/// The most characters of the input an error message quotes.
pub const MAX_QUOTE: usize = 200;

/// A scenario file's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// TOML: a [`Scenario`] (every table and field optional, defaults from the paper).
    Toml,
    /// JSON: a [`Manifest`] written by a run.
    Json,
}

impl Format {
    /// The format named by a path's extension (`.toml`, `.json`, any case).
    pub fn of_path(path: &Path) -> Result<Self, ConfigError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("toml") => Ok(Self::Toml),
            Some("json") => Ok(Self::Json),
            _ => Err(ConfigError::UnknownFormat {
                path: path.display().to_string(),
            }),
        }
    }
}

/// How a run ended, as recorded in its manifest.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Every sample up to the horizon was computed and written.
    #[default]
    Complete,
    /// The run stopped early (diverged, or the integrator gave up); the files hold the samples
    /// up to `t`.
    Incomplete {
        /// Time of the last sample written (s).
        t: f64,
        /// Why it stopped.
        reason: String,
    },
}

/// What a run writes as `manifest.json`: everything needed to repeat it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// The program and version that wrote it.
    pub generator: String,
    /// Whether the run reached its horizon.
    #[serde(default)]
    pub status: Status,
    /// Every parameter.
    pub scenario: Scenario,
    /// Files written.
    pub files: Vec<String>,
}

/// Why a scenario file was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ConfigError {
    /// The file could not be read.
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
    /// The file is larger than [`MAX_CONFIG_BYTES`].
    TooLarge {
        /// The file.
        path: String,
        /// Its size.
        bytes: u64,
    },
    /// The extension is neither `.toml` nor `.json`.
    UnknownFormat {
        /// The file.
        path: String,
    },
    /// The text is not a valid scenario.
    Parse {
        /// The file, when read from one.
        path: Option<String>,
        /// The format it was read as.
        format: Format,
        /// 1-based line and column, where the parser says.
        at: Option<(usize, usize)>,
        /// The parser's message, shortened to [`MAX_QUOTE`] characters.
        message: String,
    },
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, message } => write!(f, "cannot read {path}: {message}"),
            Self::TooLarge { path, bytes } => write!(
                f,
                "{path} has {bytes} bytes, more than the {MAX_CONFIG_BYTES} a scenario file may have"
            ),
            Self::UnknownFormat { path } => write!(
                f,
                "{path}: unknown format; a scenario file ends in .toml (a scenario) or .json (a \
                 run's manifest)"
            ),
            Self::Parse {
                path,
                format,
                at,
                message,
            } => {
                if let Some(p) = path {
                    write!(f, "{p}: ")?;
                }
                let kind = match format {
                    Format::Toml => "TOML scenario",
                    Format::Json => "JSON manifest",
                };
                match at {
                    Some((line, col)) => {
                        write!(f, "invalid {kind} at line {line}, column {col}: {message}")
                    }
                    None => write!(f, "invalid {kind}: {message}"),
                }
            }
        }
    }
}

impl std::error::Error for ConfigError {}

/// `s` cut to [`MAX_QUOTE`] characters (an ellipsis marks the cut).
fn shorten(s: &str) -> String {
    let s = s.trim();
    match s.char_indices().nth(MAX_QUOTE) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s.to_string(),
    }
}

/// 1-based line and column of a byte offset.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// Parses a scenario (TOML) or a manifest (JSON, whose scenario is returned).
pub fn parse(text: &str, format: Format) -> Result<Scenario, ConfigError> {
    match format {
        Format::Toml => toml::from_str::<Scenario>(text).map_err(|e| ConfigError::Parse {
            path: None,
            format,
            at: e.span().map(|s| line_col(text, s.start)),
            message: shorten(e.message()),
        }),
        Format::Json => serde_json::from_str::<Manifest>(text)
            .map(|m| m.scenario)
            .map_err(|e| {
                // serde_json's Display appends " at line L column C"; keep only the message
                let full = e.to_string();
                let message = match full.rfind(" at line ") {
                    Some(i) if e.line() > 0 => &full[..i],
                    _ => &full,
                };
                ConfigError::Parse {
                    path: None,
                    format,
                    at: (e.line() > 0).then(|| (e.line(), e.column())),
                    message: shorten(message),
                }
            }),
    }
}

/// Reads and parses a scenario file, its format chosen by [`Format::of_path`].
pub fn load(path: &Path) -> Result<Scenario, ConfigError> {
    let format = Format::of_path(path)?;
    let io = |e: std::io::Error| ConfigError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let bytes = std::fs::metadata(path).map_err(io)?.len();
    if bytes > MAX_CONFIG_BYTES {
        return Err(ConfigError::TooLarge {
            path: path.display().to_string(),
            bytes,
        });
    }
    let text = std::fs::read_to_string(path).map_err(io)?;
    parse(&text, format).map_err(|e| match e {
        ConfigError::Parse {
            format,
            at,
            message,
            ..
        } => ConfigError::Parse {
            path: Some(path.display().to_string()),
            format,
            at,
            message,
        },
        e => e,
    })
}
