//! Command-line flags and config files, merged over the default scenario (flags win).
//!
//! Each subcommand takes its own flags (clap refuses the others, naming them): a run takes
//! [`RunArgs`], `default-config` the scenario's [`ScenarioArgs`], a sweep the base scenario's
//! [`BaseArgs`] and the [`OutputArgs`].

use clap::Args;
use kirchhoff_sim::config;
use kirchhoff_sim::config::AnyScenario;
use kirchhoff_sim::scenario::Method;

use std::path::PathBuf;

/// The folder the outputs go to when `--out` is not given: `out/NAME` for scenario `NAME`.
pub const DEFAULT_OUT_PARENT: &str = "out";

/// The flags that name a scenario and set it as a whole: a run's, and a sweep's base scenario.
#[derive(Args, Clone, Debug, Default)]
#[command(next_help_heading = "Scenario")]
pub struct BaseArgs {
    /// The scenario: bluerov2-helix (the paper's, the default), cybership2-figure-eight or
    /// bluerov2-realistic (`kirchhoff scenarios` lists them).
    #[arg(long, value_name = "NAME")]
    pub scenario: Option<String>,
    /// A TOML scenario (`.toml`), or the `manifest.json` of an earlier run (`.json`).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Any parameter by its path in the scenario file, `PATH=VALUE` with a TOML value, for
    /// example `--set helix.radius=3` or `--set gains.k_rp=[[400,0,0],[0,300,0],[0,0,200]]`
    /// (repeatable; applied after the other flags).
    #[arg(long, value_name = "PATH=VALUE")]
    pub set: Vec<String>,
    /// Simulated time (s).
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub horizon: Option<f64>,
}

/// Where a command writes, and how much it may.
#[derive(Args, Clone, Debug)]
#[command(next_help_heading = "Output")]
pub struct OutputArgs {
    /// Output directory [simulate: out/NAME for scenario NAME; sweep: out/sweep; sweep --replay: out/sweep-replay-INDEX]. It is
    /// replaced as a whole when the run ends; an existing folder that is not a kirchhoff output
    /// is never replaced.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Skip the PNG/SVG plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Refuse to start a run whose CSV would exceed this many megabytes (estimated).
    #[arg(long, value_name = "MB", default_value_t = 2000.0, value_parser = number)]
    pub max_output_mb: f64,
}

impl Default for OutputArgs {
    /// The flags' defaults.
    fn default() -> Self {
        Self {
            out: None,
            no_plots: false,
            max_output_mb: 2000.0,
        }
    }
}

/// The flags that set a scenario's parameters. Matrices take 3 numbers (a diagonal) or 9
/// (row-major).
#[derive(Args, Clone, Debug, Default)]
#[command(next_help_heading = "Scenario parameters")]
pub struct ScenarioArgs {
    #[command(flatten)]
    pub base: BaseArgs,
    /// Integration step (s).
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub step: Option<f64>,
    /// Write every n-th step.
    #[arg(long)]
    pub output_every: Option<usize>,
    /// Integration method: rkmk4 (fixed step) or rkmk45 (error-controlled).
    #[arg(long, value_parser = ["rkmk4", "rkmk45"])]
    pub method: Option<String>,
    /// Relative tolerance of rkmk45.
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub rtol: Option<f64>,
    /// Absolute tolerance of rkmk45.
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub atol: Option<f64>,
    /// [bluerov2-helix] Rotational inertia J (kg m²).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub j: Option<Vec<f64>>,
    /// [bluerov2-helix] Coupling D (kg m), 9 numbers.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub d: Option<Vec<f64>>,
    /// [bluerov2-helix] Mass with added mass M (kg).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub m: Option<Vec<f64>>,
    /// [bluerov2-helix] Gain K^R_p.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub k_rp: Option<Vec<f64>>,
    /// [bluerov2-helix] Gain K^R_d.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub k_rd: Option<Vec<f64>>,
    /// [bluerov2-helix] Gain K^x_p.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub k_xp: Option<Vec<f64>>,
    /// [bluerov2-helix] Gain K^x_d.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub k_xd: Option<Vec<f64>>,
    /// [bluerov2-helix] Helix radius (m).
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub radius: Option<f64>,
    /// [bluerov2-helix] Helix angular rate (rad/s).
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub rate: Option<f64>,
    /// [bluerov2-helix] Helix vertical rate (m/s, z down).
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub climb_rate: Option<f64>,
    /// [bluerov2-helix] Heading offset (rad).
    #[arg(long, allow_hyphen_values = true, value_parser = number)]
    pub heading_offset: Option<f64>,
    /// [bluerov2-helix] Initial position offset x, y, z (m).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub perturb_position: Option<Vec<f64>>,
    /// [bluerov2-helix] Initial rotation offset (rotation vector, rad), applied on the right.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub perturb_rotation: Option<Vec<f64>>,
    /// [bluerov2-helix] Initial body momentum π, p (6 numbers).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub initial_momentum: Option<Vec<f64>>,
    /// [bluerov2-helix] Linear damping (6 numbers, rotation first).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub linear_damping: Option<Vec<f64>>,
    /// [bluerov2-helix] Quadratic damping (6 numbers, rotation first).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub quadratic_damping: Option<Vec<f64>>,
    /// [bluerov2-helix] Use Wu's BlueROV2 damping (unknown to the controller).
    #[arg(long)]
    pub wu_damping: bool,
    /// [bluerov2-helix] Inertial current (m/s).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub current: Option<Vec<f64>>,
    /// [bluerov2-helix] Inertial disturbance force (N).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub disturbance_force: Option<Vec<f64>>,
    /// [bluerov2-helix] Inertial disturbance torque (N m).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number)]
    pub disturbance_torque: Option<Vec<f64>>,
}

/// Every flag of a run (`simulate`, and `kirchhoff` without a subcommand).
#[derive(Args, Clone, Debug)]
pub struct RunArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    /// Refuse to start a run of more integration steps than this.
    #[arg(long, value_name = "N", default_value_t = 1e10, value_parser = number)]
    pub max_steps: f64,
}

impl Default for RunArgs {
    /// The flags' defaults.
    fn default() -> Self {
        Self {
            scenario: ScenarioArgs::default(),
            output: OutputArgs::default(),
            max_steps: 1e10,
        }
    }
}

/// A matrix flag's value: 3 numbers (a diagonal) or 9 (row-major), as TOML rows.
fn matrix(flag: &str, v: &[f64]) -> Result<toml::Value, String> {
    let rows: Vec<Vec<f64>> = match v.len() {
        3 => (0..3)
            .map(|i| (0..3).map(|j| if i == j { v[i] } else { 0.0 }).collect())
            .collect(),
        9 => v.chunks(3).map(<[f64]>::to_vec).collect(),
        n => {
            return Err(format!(
                "--{flag} takes 3 numbers (a diagonal) or 9 (row-major), got {n}"
            ));
        }
    };
    Ok(toml::Value::try_from(rows).expect("rows of numbers"))
}

/// A vector flag's value: exactly `n` numbers.
fn vector(flag: &str, v: &[f64], n: usize) -> Result<toml::Value, String> {
    if v.len() != n {
        return Err(format!("--{flag} takes {n} numbers, got {}", v.len()));
    }
    Ok(toml::Value::try_from(v.to_vec()).expect("numbers"))
}

/// `--set PATH=VALUE`: a dotted path of the scenario and a TOML value.
fn assignment(s: &str) -> Result<(String, toml::Value), String> {
    let (path, value) = s
        .split_once('=')
        .ok_or_else(|| format!("--set {s}: expected PATH=VALUE (for example helix.radius=3)"))?;
    let doc = format!("v = {value}");
    let mut table = toml::from_str::<toml::Table>(&doc).map_err(|e| {
        format!(
            "--set {path}: {value:?} is not a TOML value ({})",
            e.message()
        )
    })?;
    // one value: a line break followed by more TOML would set other keys, which are refused
    if table.len() != 1 {
        return Err(format!(
            "--set {path}: {value:?} is more than one TOML value (give one value per --set)"
        ));
    }
    let v = table
        .remove("v")
        .ok_or_else(|| format!("--set {path}: {value:?} is not a TOML value"))?;
    Ok((path.trim().to_string(), v))
}

/// Loads the config (if any) and applies the flags, each a value at a path of the one schema
/// (the library's types); the result is read, and so checked, once.
pub fn scenario(args: &ScenarioArgs) -> Result<AnyScenario, String> {
    scenario_over(args, None)
}

/// The scenario file's name and tables, `--scenario` checked against it.
fn named_config(args: &BaseArgs) -> Result<(Option<String>, toml::Table), String> {
    let (file_name, user) = match &args.config {
        None => (None, toml::Table::new()),
        Some(path) => config::load_table(path).map_err(|e| e.to_string())?,
    };
    match (&args.scenario, file_name) {
        (Some(flag), Some(file)) if *flag != file => Err(format!(
            "--scenario {flag} disagrees with the configuration, which is a {file} scenario"
        )),
        (Some(flag), _) => Ok((Some(flag.clone()), user)),
        (None, file) => Ok((file, user)),
    }
}

/// The name of the scenario the flags (`--scenario`, or the file's own) give, if any.
pub fn named_scenario(args: &BaseArgs) -> Result<Option<String>, String> {
    named_config(args).map(|(name, _)| name)
}

/// As [`scenario`], but merged onto `base` instead of the named scenario's defaults (a sweep's
/// base scenario); the file and the flags must name `base`'s scenario, if they name one.
pub fn scenario_over(
    args: &ScenarioArgs,
    base: Option<&AnyScenario>,
) -> Result<AnyScenario, String> {
    let (named, user) = named_config(&args.base)?;
    let name = match (named, base) {
        (Some(n), Some(b)) if n != b.name() => {
            return Err(format!(
                "the configuration is a {n} scenario, where a {} one is needed here",
                b.name()
            ));
        }
        (Some(n), _) => n,
        (None, Some(b)) => b.name().to_string(),
        (None, None) => config::HELIX.to_string(),
    };
    let mut table = match base {
        Some(b) => b.to_table(),
        None => config::default_table(&name).map_err(|e| e.to_string())?,
    };
    config::merge(&mut table, user);
    let a = args;
    let mut sets: Vec<(String, toml::Value)> = Vec::new();
    let mut put = |path: &str, v: toml::Value| sets.push((path.to_string(), v));
    let num = |v: f64| toml::Value::Float(v);
    // flags of every scenario
    for (path, v) in [
        ("integrator.step", a.step),
        ("integrator.horizon", a.base.horizon),
        ("integrator.rtol", a.rtol),
        ("integrator.atol", a.atol),
    ] {
        if let Some(v) = v {
            put(path, num(v));
        }
    }
    if let Some(v) = a.output_every {
        let v = i64::try_from(v)
            .map_err(|_| format!("--output-every {v} is too large (at most {})", i64::MAX))?;
        put("integrator.output_every", toml::Value::Integer(v));
    }
    if let Some(v) = &a.method {
        put("integrator.method", toml::Value::String(v.clone()));
    }
    // flags of the SE(3) scenario
    // the realistic scenario has the paper's schema, so the paper's flags apply to it too
    let helix = name == config::HELIX || name == config::REALISTIC;
    let only_helix = |flag: &str| -> Result<(), String> {
        if helix {
            Ok(())
        } else {
            Err(format!(
                "--{flag} is a parameter of the {} scenario; set those of {name} with --set \
                 (kirchhoff default-config --scenario {name} lists them)",
                config::HELIX
            ))
        }
    };
    for (flag, path, v) in [
        ("j", "vehicle.j", &a.j),
        ("d", "vehicle.d", &a.d),
        ("m", "vehicle.m", &a.m),
        ("k-rp", "gains.k_rp", &a.k_rp),
        ("k-rd", "gains.k_rd", &a.k_rd),
        ("k-xp", "gains.k_xp", &a.k_xp),
        ("k-xd", "gains.k_xd", &a.k_xd),
    ] {
        if let Some(v) = v {
            only_helix(flag)?;
            put(path, matrix(flag, v)?);
        }
    }
    for (flag, path, v) in [
        ("radius", "helix.radius", a.radius),
        ("rate", "helix.rate", a.rate),
        ("climb-rate", "helix.climb_rate", a.climb_rate),
        ("heading-offset", "helix.heading_offset", a.heading_offset),
    ] {
        if let Some(v) = v {
            only_helix(flag)?;
            put(path, num(v));
        }
    }
    if a.wu_damping {
        only_helix("wu-damping")?;
        put(
            "model_terms.linear_damping",
            vector(
                "wu-damping",
                &kirchhoff_dynamics::vehicle::bluerov2::LINEAR_DAMPING,
                6,
            )?,
        );
        put(
            "model_terms.quadratic_damping",
            vector(
                "wu-damping",
                &kirchhoff_dynamics::vehicle::bluerov2::QUADRATIC_DAMPING,
                6,
            )?,
        );
    }
    for (flag, path, v, n) in [
        (
            "perturb-position",
            "perturbation.position",
            &a.perturb_position,
            3,
        ),
        (
            "perturb-rotation",
            "perturbation.rotation",
            &a.perturb_rotation,
            3,
        ),
        (
            "initial-momentum",
            "perturbation.momentum",
            &a.initial_momentum,
            6,
        ),
        (
            "linear-damping",
            "model_terms.linear_damping",
            &a.linear_damping,
            6,
        ),
        (
            "quadratic-damping",
            "model_terms.quadratic_damping",
            &a.quadratic_damping,
            6,
        ),
        ("current", "model_terms.current", &a.current, 3),
        (
            "disturbance-force",
            "model_terms.disturbance_force",
            &a.disturbance_force,
            3,
        ),
        (
            "disturbance-torque",
            "model_terms.disturbance_torque",
            &a.disturbance_torque,
            3,
        ),
    ] {
        if let Some(v) = v {
            only_helix(flag)?;
            put(path, vector(flag, v, n)?);
        }
    }
    for s in &a.base.set {
        let (path, v) = assignment(s)?;
        put(&path, v);
    }
    for (path, v) in sets {
        config::set(&mut table, &path, v).map_err(|e| e.to_string())?;
    }
    let s = config::scenario_of(&name, table).map_err(|e| match &args.base.config {
        Some(path) => {
            // the key's line, where the file gives it (it may come from a flag)
            let at = e
                .key()
                .zip(config::read_limited(path).ok())
                .and_then(|(key, text)| config::locate(&text, &key))
                .map_or(String::new(), |(l, c)| format!(" at line {l}, column {c}"));
            format!("{}{at} (with the flags): {e}", path.display())
        }
        None => e.to_string(),
    })?;
    let set_tolerance = a.base.set.iter().any(|s| {
        let path = s.split('=').next().unwrap_or("").trim();
        path == "integrator.rtol" || path == "integrator.atol"
    });
    if s.integrator().method == Method::Rkmk4
        && (a.rtol.is_some() || a.atol.is_some() || set_tolerance)
    {
        return Err(
            "--rtol and --atol (and --set integrator.rtol or integrator.atol) set the error \
             control of --method rkmk45; the fixed-step rkmk4 does not use them"
                .into(),
        );
    }
    Ok(s)
}

/// A number as a flag takes it: finite. `1e309` overflows f64 to infinity, and is refused here
/// as what it is rather than reported later as an infinite horizon or step.
pub fn number(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|e| format!("{s:?} is not a number ({e})"))?;
    if v.is_finite() {
        return Ok(v);
    }
    let written = s.to_ascii_lowercase();
    Err(if written.contains("inf") || written.contains("nan") {
        format!("{s} is not a finite number")
    } else {
        format!("{s} is not a finite number (it overflows f64, whose largest is 1.8e308)")
    })
}
