//! Scenario files: TOML written by hand (`kirchhoff default-config` prints one) or the
//! `manifest.json` of an earlier run, parsed into [`Scenario`] with typed errors.
//!
//! The schema is the library's own types (`Inertia`, `SE3Gains`, `Helix`, `ModelTerms`) with
//! their serde forms; a file's tables are merged onto the default scenario, so any table or field
//! may be left out, and the command line sets values at paths of the same schema ([`set`]).
//! The format is chosen by the file's extension, `.toml` or `.json` in any case; anything else
//! is refused rather than guessed. Files over [`MAX_CONFIG_BYTES`] are refused before parsing,
//! and error messages quote at most [`MAX_QUOTE`] characters of the input.
//!
//! ```
//! use kirchhoff_sim::config::{Format, parse};
//! let s = parse("[helix]\nradius = 3.0\n", Format::Toml).unwrap();
//! assert_eq!(s.helix.radius, 3.0);
//! // a syntax error is located by line; a value of the wrong type names its key and line
//! let e = parse("[helix]\nradius = = 3\n", Format::Toml).unwrap_err();
//! assert!(e.to_string().contains("line 2"), "{e}");
//! let e = parse("[helix]\nradius = \"big\"\n", Format::Toml).unwrap_err();
//! assert!(e.to_string().contains("at line 2, column 10: `helix.radius`"), "{e}");
//! ```

use crate::planar::PlanarScenario;
use crate::realistic::RealisticScenario;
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
    ///
    /// # Errors
    ///
    /// [`ConfigError::UnknownFormat`] for an extension other than `.toml` or `.json`.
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

/// The scenarios the simulator knows, by name, with their group.
pub const SCENARIOS: [(&str, &str); 3] = [
    (HELIX, "SE(3)"),
    ("cybership2-figure-eight", "SE(2)"),
    (REALISTIC, "SE(3)"),
];

/// The paper's vehicle flown as a real one would be: thrusters, sampling, current.
pub const REALISTIC: &str = "bluerov2-realistic";

/// The paper's scenario, the default.
pub const HELIX: &str = "bluerov2-helix";

fn default_name() -> String {
    HELIX.to_string()
}

/// A scenario of either kind.
#[derive(Clone, Copy, Debug, PartialEq)]
// one value per run: a copyable value is worth more than the 700 bytes a box would save
#[allow(clippy::large_enum_variant)]
pub enum AnyScenario {
    /// `bluerov2-helix`: the paper's submersible on SE(3).
    Helix(Scenario),
    /// `cybership2-figure-eight`: a planar vessel on SE(2).
    Planar(PlanarScenario),
    /// `bluerov2-realistic`: the paper's vehicle with thrusters, sampled control and a current.
    Realistic(RealisticScenario),
}

impl AnyScenario {
    /// The scenario's name (one of [`SCENARIOS`]).
    pub fn name(&self) -> &'static str {
        match self {
            Self::Helix(_) => SCENARIOS[0].0,
            Self::Planar(_) => SCENARIOS[1].0,
            Self::Realistic(_) => SCENARIOS[2].0,
        }
    }
    /// The group its vehicle moves on.
    pub fn group(&self) -> &'static str {
        match self {
            Self::Helix(_) => SCENARIOS[0].1,
            Self::Planar(_) => SCENARIOS[1].1,
            Self::Realistic(_) => SCENARIOS[2].1,
        }
    }
    /// Whether the certificate's hypotheses hold for the run (the realistic vehicle is outside
    /// the theorem).
    pub fn hypotheses(&self) -> kirchhoff_dynamics::certified::Hypotheses {
        match self {
            Self::Helix(s) => s.hypotheses(),
            Self::Planar(s) => s.hypotheses(),
            Self::Realistic(_) => kirchhoff_dynamics::certified::Hypotheses::OutsideTheorem,
        }
    }
    /// The certified level `c*` of the controller's gains.
    pub fn certified_level(&self) -> f64 {
        use kirchhoff_dynamics::certified::CertifiedLevel;
        match self {
            Self::Helix(s) => s.gains.certified_level(),
            Self::Planar(s) => s.gains.certified_level(),
            Self::Realistic(s) => s.gains.certified_level(),
        }
    }
    /// The integrator's parameters.
    pub fn integrator(&self) -> &crate::scenario::IntegratorParams {
        match self {
            Self::Helix(s) => &s.integrator,
            Self::Planar(s) => &s.integrator,
            Self::Realistic(s) => &s.integrator,
        }
    }
    /// The scenario's parameters as a TOML table (without its name): what a scenario file's
    /// tables and the command line's values are merged onto.
    ///
    /// # Panics
    ///
    /// Never: every scenario serialises to TOML.
    pub fn to_table(&self) -> toml::Table {
        match self {
            Self::Helix(s) => toml::Table::try_from(s),
            Self::Planar(s) => toml::Table::try_from(s),
            Self::Realistic(s) => toml::Table::try_from(s),
        }
        .expect("a scenario serialises")
    }
    /// The scenario as TOML (what `default-config` prints), with its name.
    ///
    /// # Panics
    ///
    /// Never: every scenario serialises to TOML.
    pub fn to_toml(&self) -> String {
        // the struct itself, so that the tables keep the schema's order
        let body = match self {
            Self::Helix(s) => toml::to_string(s),
            Self::Planar(s) => toml::to_string(s),
            Self::Realistic(s) => toml::to_string(s),
        }
        .expect("a scenario serialises");
        format!("scenario = {:?}\n\n{body}", self.name())
    }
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
    /// The scenario's name (one of [`SCENARIOS`]).
    #[serde(default = "default_name")]
    pub name: String,
    /// The group its vehicle moves on.
    #[serde(default)]
    pub group: String,
    /// Every parameter, in the schema of the named scenario.
    pub scenario: serde_json::Value,
    /// Files written.
    pub files: Vec<String>,
    /// The theorem's certified level `c*` of the run's gains and its initial `L`: the run
    /// starts inside the certified set when `initial < level` (`docs/math.md`, section 13).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub certificate: Option<kirchhoff_dynamics::certified::Certificate>,
}

impl Manifest {
    /// The manifest of a run of `scenario`.
    ///
    /// # Panics
    ///
    /// Never: every scenario serialises.
    pub fn new(scenario: &AnyScenario, status: Status, files: Vec<String>) -> Self {
        let value = match scenario {
            AnyScenario::Helix(s) => serde_json::to_value(s),
            AnyScenario::Planar(s) => serde_json::to_value(s),
            AnyScenario::Realistic(s) => serde_json::to_value(s),
        }
        .expect("a scenario serialises");
        Self {
            generator: format!("kirchhoff {}", env!("CARGO_PKG_VERSION")),
            status,
            name: scenario.name().into(),
            group: scenario.group().into(),
            scenario: value,
            files,
            certificate: None,
        }
    }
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
    /// The file is larger than it may be ([`MAX_CONFIG_BYTES`] for a scenario or sweep file).
    TooLarge {
        /// The file.
        path: String,
        /// The most bytes it may have.
        limit: u64,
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
            Self::TooLarge { path, limit } => {
                write!(f, "{path} has more than the {limit} bytes it may have")
            }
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
/// The 1-based line and column of a byte offset.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// The default scenario of a name as a TOML table: what a scenario file's tables are merged
/// onto.
///
/// # Errors
///
/// [`ConfigError::Parse`] for a name that is not one of [`SCENARIOS`].
pub fn default_table(name: &str) -> Result<toml::Table, ConfigError> {
    let s = match name {
        HELIX => AnyScenario::Helix(Scenario::paper()),
        "cybership2-figure-eight" => AnyScenario::Planar(PlanarScenario::cybership2()),
        REALISTIC => AnyScenario::Realistic(RealisticScenario::bluerov2()),
        _ => return Err(unknown_scenario(name)),
    };
    Ok(s.to_table())
}

fn unknown_scenario(name: &str) -> ConfigError {
    ConfigError::Parse {
        path: None,
        format: Format::Toml,
        at: None,
        message: shorten(&format!(
            "unknown scenario {name:?}; the scenarios are {}",
            SCENARIOS.map(|s| s.0).join(", ")
        )),
    }
}

/// Merges `over` onto `base`, table by table (a value in `over` replaces the one in `base`).
pub fn merge(base: &mut toml::Table, over: toml::Table) {
    for (k, v) in over {
        // keys of files written before their spelling was settled
        let k = match RENAMED.iter().find(|(old, _)| *old == k) {
            Some((_, new)) => new.to_string(),
            None => k,
        };
        match (base.get_mut(&k), v) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge(b, o),
            (_, v) => {
                base.insert(k, v);
            }
        }
    }
}

/// Keys that older scenario files and manifests spell differently: `(old, new)`. [`merge`]
/// reads the old spelling as the new one.
pub const RENAMED: &[(&str, &str)] = &[
    ("center_of_gravity", "centre_of_gravity"),
    ("center_of_buoyancy", "centre_of_buoyancy"),
];

/// Sets the value at a dotted path (`helix.radius`), creating tables on the way.
///
/// # Errors
///
/// [`ConfigError::Parse`] when the path is not a dotted path of the table, or goes through a value
/// that is not a table.
pub fn set(table: &mut toml::Table, path: &str, value: toml::Value) -> Result<(), ConfigError> {
    let parse_error = |message: String| ConfigError::Parse {
        path: None,
        format: Format::Toml,
        at: None,
        message,
    };
    let mut keys = path.split('.').peekable();
    let mut t = table;
    while let Some(k) = keys.next() {
        if k.is_empty() {
            return Err(parse_error(format!(
                "`{path}` is not a dotted path of the scenario"
            )));
        }
        if keys.peek().is_none() {
            t.insert(k.to_string(), value);
            return Ok(());
        }
        let entry = t
            .entry(k.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        t = match entry {
            toml::Value::Table(inner) => inner,
            _ => {
                return Err(parse_error(format!(
                    "`{k}` in `{path}` is a value, not a table"
                )));
            }
        };
    }
    Err(parse_error(format!(
        "`{path}` is not a dotted path of the scenario"
    )))
}

/// The scenario of a merged table (every part of the schema is checked here: unknown keys,
/// types, and the inertia, which is validated when read).
///
/// # Errors
///
/// [`ConfigError::Parse`] naming the table and the field of a value that does not fit the schema,
/// or an unknown scenario.
pub fn scenario_of(name: &str, table: toml::Table) -> Result<AnyScenario, ConfigError> {
    let error = |message: String| ConfigError::Parse {
        path: None,
        format: Format::Toml,
        at: None,
        message: shorten(&message),
    };
    let whole = toml::Value::Table(table);
    match name {
        REALISTIC => typed(whole)
            .map(AnyScenario::Realistic)
            .map_err(|e| error(e.to_string())),
        HELIX => typed(whole)
            .map(AnyScenario::Helix)
            .map_err(|e| error(e.to_string())),
        "cybership2-figure-eight" => typed(whole)
            .map(AnyScenario::Planar)
            .map_err(|e| error(e.to_string())),
        _ => Err(unknown_scenario(name)),
    }
}

/// Why a value does not fit its type, and at which key.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyError {
    /// The dotted key where it fails (`helix.radius`), `None` at the top.
    pub key: Option<String>,
    /// What is wrong there.
    pub message: String,
}

impl fmt::Display for KeyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.key {
            Some(k) => write!(f, "`{k}`: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

/// Deserialises a TOML value, naming the key where it fails ("`helix.radius`: invalid type:
/// string \"x\", expected f64"; [`locate`] finds that key's line in a file).
///
/// # Errors
///
/// The message, with the dotted key when the failure is inside a table.
pub fn typed<T: serde::de::DeserializeOwned>(value: toml::Value) -> Result<T, KeyError> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        KeyError {
            key: (!path.is_empty() && path != ".").then_some(path),
            message: e.inner().message().to_string(),
        }
    })
}

/// The 1-based line and column of the value of a dotted key in a TOML text, where the text
/// gives it (`None` for a key that comes from the defaults or from a flag).
///
/// ```
/// use kirchhoff_sim::config::locate;
/// let text = "samples = 2\n[base.ideal.helix]\nradius = \"x\"\n";
/// assert_eq!(locate(text, "base.ideal.helix.radius"), Some((3, 10)));
/// assert_eq!(locate(text, "base.ideal.helix.rate"), None);
/// ```
pub fn locate(text: &str, dotted: &str) -> Option<(usize, usize)> {
    let doc = toml::de::DeTable::parse(text).ok()?;
    let mut table = doc.get_ref();
    let keys: Vec<&str> = dotted.split('.').collect();
    for (i, key) in keys.iter().enumerate() {
        let value = table.get(*key)?;
        if i + 1 == keys.len() {
            return Some(line_col(text, value.span().start));
        }
        match value.get_ref() {
            toml::de::DeValue::Table(t) => table = t,
            _ => return None,
        }
    }
    None
}

/// Parses the paper's scenario (TOML, merged onto the default: any table or field may be left
/// out) or a manifest of it (JSON).
///
/// # Errors
///
/// [`ConfigError::Parse`] naming the line and the field of what does not parse or fit the schema,
/// or a scenario that is not `bluerov2-helix`.
pub fn parse(text: &str, format: Format) -> Result<Scenario, ConfigError> {
    let (name, user) = parse_table(text, format)?;
    let name = name.unwrap_or_else(default_name);
    let mut table = default_table(&name)?;
    merge(&mut table, user);
    let located = |e: ConfigError| match (format, e.key(), e) {
        (
            Format::Toml,
            Some(key),
            ConfigError::Parse {
                path,
                format,
                at: None,
                message,
            },
        ) => ConfigError::Parse {
            path,
            format,
            at: locate(text, &key),
            message,
        },
        (_, _, e) => e,
    };
    match scenario_of(&name, table).map_err(located)? {
        AnyScenario::Helix(s) => Ok(s),
        other => Err(ConfigError::Parse {
            path: None,
            format,
            at: None,
            message: format!("a {} scenario, not {HELIX}", other.name()),
        }),
    }
}

/// The scenario name a file gives (a top-level `scenario = "…"` in TOML, `name` in a
/// manifest), and its tables, not yet merged onto a default.
///
/// # Errors
///
/// [`ConfigError::Parse`] with the line and column of what does not parse.
pub fn parse_table(
    text: &str,
    format: Format,
) -> Result<(Option<String>, toml::Table), ConfigError> {
    match format {
        Format::Toml => {
            let mut user = toml::from_str::<toml::Table>(text).map_err(|e| ConfigError::Parse {
                path: None,
                format,
                at: e.span().map(|s| line_col(text, s.start)),
                message: shorten(e.message()),
            })?;
            let name = match user.remove("scenario") {
                None => None,
                Some(toml::Value::String(n)) => Some(n),
                Some(_) => {
                    return Err(ConfigError::Parse {
                        path: None,
                        format,
                        at: None,
                        message: "`scenario` must be a name, for example \"bluerov2-helix\"".into(),
                    });
                }
            };
            Ok((name, user))
        }
        Format::Json => {
            let m = json_without_duplicates::<Manifest>(text).map_err(|e| {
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
            })?;
            let table = toml::Table::try_from(&m.scenario).map_err(|e| ConfigError::Parse {
                path: None,
                format,
                at: None,
                message: shorten(&format!("the manifest's scenario: {e}")),
            })?;
            Ok((Some(m.name), table))
        }
    }
}

/// Reads and parses a file of the paper's scenario, its format chosen by [`Format::of_path`].
///
/// # Errors
///
/// [`ConfigError`]: the file cannot be read (missing, not a regular file, over the size limit), has
/// no known format, or does not parse or fit the schema.
pub fn load(path: &Path) -> Result<Scenario, ConfigError> {
    let text = read(path)?;
    parse(&text, Format::of_path(path)?).map_err(|e| with_path(e, path))
}

/// The scenario name and the tables of a file ([`parse_table`]).
///
/// # Errors
///
/// [`ConfigError`]: the file cannot be read, has no known format, or does not parse.
pub fn load_table(path: &Path) -> Result<(Option<String>, toml::Table), ConfigError> {
    let format = Format::of_path(path)?;
    let text = read(path)?;
    parse_table(&text, format).map_err(|e| with_path(e, path))
}

fn read(path: &Path) -> Result<String, ConfigError> {
    Format::of_path(path)?;
    read_limited(path)
}

impl ConfigError {
    /// The dotted key a schema error names (its message starts with it, in backticks).
    pub fn key(&self) -> Option<String> {
        let ConfigError::Parse { message, .. } = self else {
            return None;
        };
        let rest = message.strip_prefix('`')?;
        Some(rest[..rest.find('`')?].to_string())
    }
}

impl From<crate::files::FileError> for ConfigError {
    fn from(e: crate::files::FileError) -> Self {
        match e {
            crate::files::FileError::Io { path, message } => Self::Io { path, message },
            crate::files::FileError::TooLarge { path, limit } => Self::TooLarge { path, limit },
        }
    }
}

/// Parses JSON into `T`, refusing an object that gives a key twice (where `T` holds a
/// free-form value, `serde_json` would keep the last one silently).
///
/// ```
/// use kirchhoff_sim::config::json_without_duplicates;
/// let e = json_without_duplicates::<serde_json::Value>(r#"{"a": 1, "a": 2}"#).unwrap_err();
/// assert!(e.to_string().contains("the key `a` is given twice"));
/// ```
///
/// # Errors
///
/// What does not parse as `T`, or a key given twice, with its line and column.
pub fn json_without_duplicates<T: serde::de::DeserializeOwned>(
    text: &str,
) -> Result<T, serde_json::Error> {
    serde_json::from_str::<NoDuplicates>(text)?;
    serde_json::from_str(text)
}

/// Any JSON value, checked for keys given twice in its objects.
struct NoDuplicates;

impl<'de> serde::Deserialize<'de> for NoDuplicates {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NoDuplicates)
    }
}

impl<'de> serde::de::Visitor<'de> for NoDuplicates {
    type Value = NoDuplicates;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, _: bool) -> Result<Self, E> {
        Ok(self)
    }
    fn visit_i64<E>(self, _: i64) -> Result<Self, E> {
        Ok(self)
    }
    fn visit_u64<E>(self, _: u64) -> Result<Self, E> {
        Ok(self)
    }
    fn visit_f64<E>(self, _: f64) -> Result<Self, E> {
        Ok(self)
    }
    fn visit_str<E>(self, _: &str) -> Result<Self, E> {
        Ok(self)
    }
    fn visit_unit<E>(self) -> Result<Self, E> {
        Ok(self)
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut a: A) -> Result<Self, A::Error> {
        while a.next_element::<NoDuplicates>()?.is_some() {}
        Ok(self)
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut a: A) -> Result<Self, A::Error> {
        let mut seen = std::collections::BTreeSet::new();
        while let Some(k) = a.next_key::<String>()? {
            if !seen.insert(k.clone()) {
                return Err(serde::de::Error::custom(format!(
                    "the key `{k}` is given twice"
                )));
            }
            a.next_value::<NoDuplicates>()?;
        }
        Ok(self)
    }
}

/// Reads a scenario or sweep file: a regular file of at most [`MAX_CONFIG_BYTES`], as UTF-8
/// text ([`crate::files::Bounded`]).
///
/// # Errors
///
/// [`ConfigError::Io`] when the file cannot be read or is not a regular file,
/// [`ConfigError::TooLarge`] over the limit.
pub fn read_limited(path: &Path) -> Result<String, ConfigError> {
    Ok(crate::files::Bounded::open(path, MAX_CONFIG_BYTES)?.text()?)
}

fn with_path(e: ConfigError, path: &Path) -> ConfigError {
    match e {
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
    }
}
