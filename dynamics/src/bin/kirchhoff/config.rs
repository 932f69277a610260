//! Command-line flags and config files, merged over the default scenario (flags win).
//!
//! Every flag is global: it may stand before or after the subcommand.

use clap::Args;
use kirchhoff_dynamics::config;
use kirchhoff_dynamics::scenario::{Method, Scenario};
use std::path::PathBuf;

/// The output folder when `--out` is not given.
pub const DEFAULT_OUT: &str = "out/bluerov2-helix";

/// Every flag of a run. Matrices take 3 numbers (a diagonal) or 9 (row-major).
#[derive(Args, Clone, Debug, Default)]
#[command(next_help_heading = "Run")]
pub struct RunArgs {
    /// A TOML scenario (`.toml`), or the `manifest.json` of an earlier run (`.json`).
    #[arg(long, value_name = "FILE", global = true)]
    pub config: Option<PathBuf>,
    /// Output directory [default: out/bluerov2-helix]. It is replaced as a whole when the run
    /// ends; an existing folder that is not a kirchhoff output is never replaced.
    #[arg(long, value_name = "DIR", global = true)]
    pub out: Option<PathBuf>,
    /// Skip the PNG/SVG plots.
    #[arg(long, global = true)]
    pub no_plots: bool,
    /// Refuse to start a run whose CSV would exceed this many megabytes (estimated).
    #[arg(long, value_name = "MB", default_value_t = 2000.0, global = true)]
    pub max_output_mb: f64,
    /// Refuse to start a run of more integration steps than this.
    #[arg(long, value_name = "N", default_value_t = 1e10, global = true)]
    pub max_steps: f64,
    /// Integration step (s).
    #[arg(long, allow_hyphen_values = true, global = true)]
    pub step: Option<f64>,
    /// Simulated time (s).
    #[arg(long, allow_hyphen_values = true, global = true)]
    pub horizon: Option<f64>,
    /// Write every n-th step.
    #[arg(long, global = true)]
    pub output_every: Option<usize>,
    /// Integration method: rkmk4 (fixed step) or rkmk45 (error-controlled).
    #[arg(long, value_parser = ["rkmk4", "rkmk45"], global = true)]
    pub method: Option<String>,
    /// Relative tolerance of rkmk45.
    #[arg(long, allow_hyphen_values = true, global = true)]
    pub rtol: Option<f64>,
    /// Absolute tolerance of rkmk45.
    #[arg(long, allow_hyphen_values = true, global = true)]
    pub atol: Option<f64>,
    /// Rotational inertia J (kg m²).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub j: Option<Vec<f64>>,
    /// Coupling D (kg m), 9 numbers.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub d: Option<Vec<f64>>,
    /// Mass with added mass M (kg).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub m: Option<Vec<f64>>,
    /// Gain K^R_p.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub k_rp: Option<Vec<f64>>,
    /// Gain K^R_d.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub k_rd: Option<Vec<f64>>,
    /// Gain K^x_p.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub k_xp: Option<Vec<f64>>,
    /// Gain K^x_d.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub k_xd: Option<Vec<f64>>,
    /// Helix radius (m).
    #[arg(long, allow_hyphen_values = true, global = true)]
    pub radius: Option<f64>,
    /// Helix angular rate (rad/s).
    #[arg(long, allow_hyphen_values = true, global = true)]
    pub rate: Option<f64>,
    /// Helix vertical rate (m/s, z down).
    #[arg(long, allow_hyphen_values = true, global = true)]
    pub climb_rate: Option<f64>,
    /// Heading offset (rad).
    #[arg(long, allow_hyphen_values = true, global = true)]
    pub heading_offset: Option<f64>,
    /// Initial position offset x, y, z (m).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub perturb_position: Option<Vec<f64>>,
    /// Initial rotation offset (rotation vector, rad), applied on the right.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub perturb_rotation: Option<Vec<f64>>,
    /// Initial body momentum π, p (6 numbers).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub initial_momentum: Option<Vec<f64>>,
    /// Linear damping (6 numbers, rotation first).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub linear_damping: Option<Vec<f64>>,
    /// Quadratic damping (6 numbers, rotation first).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub quadratic_damping: Option<Vec<f64>>,
    /// Use Wu's BlueROV2 damping (unknown to the controller).
    #[arg(long, global = true)]
    pub wu_damping: bool,
    /// Inertial current (m/s).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub current: Option<Vec<f64>>,
    /// Inertial disturbance force (N).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub disturbance_force: Option<Vec<f64>>,
    /// Inertial disturbance torque (N m).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, global = true)]
    pub disturbance_torque: Option<Vec<f64>>,
}

fn matrix(what: &str, v: &[f64]) -> Result<[[f64; 3]; 3], String> {
    match v.len() {
        3 => Ok([[v[0], 0.0, 0.0], [0.0, v[1], 0.0], [0.0, 0.0, v[2]]]),
        9 => Ok([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]),
        n => Err(format!(
            "--{what} takes 3 numbers (a diagonal) or 9 (row-major), got {n}"
        )),
    }
}

fn array<const N: usize>(what: &str, v: &[f64]) -> Result<[f64; N], String> {
    v.try_into()
        .map_err(|_| format!("--{what} takes {N} numbers, got {}", v.len()))
}

/// The flags that only a run uses, refused by other subcommands.
pub fn run_only_flags(args: &RunArgs) -> Option<&'static str> {
    if args.out.is_some() {
        Some("--out")
    } else if args.no_plots {
        Some("--no-plots")
    } else {
        None
    }
}

/// Loads the config (if any) and applies the flags.
pub fn scenario(args: &RunArgs) -> Result<Scenario, String> {
    let mut s = match &args.config {
        None => Scenario::paper(),
        Some(path) => config::load(path).map_err(|e| e.to_string())?,
    };
    let a = args;
    let set_m = |dst: &mut [[f64; 3]; 3], what: &str, v: &Option<Vec<f64>>| -> Result<(), String> {
        if let Some(v) = v {
            *dst = matrix(what, v)?;
        }
        Ok(())
    };
    set_m(&mut s.vehicle.j, "j", &a.j)?;
    set_m(&mut s.vehicle.d, "d", &a.d)?;
    set_m(&mut s.vehicle.m, "m", &a.m)?;
    set_m(&mut s.gains.k_rp, "k-rp", &a.k_rp)?;
    set_m(&mut s.gains.k_rd, "k-rd", &a.k_rd)?;
    set_m(&mut s.gains.k_xp, "k-xp", &a.k_xp)?;
    set_m(&mut s.gains.k_xd, "k-xd", &a.k_xd)?;
    let h = &mut s.helix;
    for (dst, v) in [
        (&mut h.radius, a.radius),
        (&mut h.rate, a.rate),
        (&mut h.climb_rate, a.climb_rate),
        (&mut h.heading_offset, a.heading_offset),
    ] {
        if let Some(v) = v {
            *dst = v;
        }
    }
    let i = &mut s.integrator;
    if let Some(v) = a.step {
        i.step = v;
    }
    if let Some(v) = a.horizon {
        i.horizon = v;
    }
    if let Some(v) = &a.method {
        i.method = if v == "rkmk45" {
            Method::Rkmk45
        } else {
            Method::Rkmk4
        };
    }
    if let Some(v) = a.rtol {
        i.rtol = v;
    }
    if let Some(v) = a.atol {
        i.atol = v;
    }
    if i.method == Method::Rkmk4 && (a.rtol.is_some() || a.atol.is_some()) {
        return Err(
            "--rtol and --atol set the error control of --method rkmk45; the fixed-step rkmk4 \
             does not use them"
                .into(),
        );
    }
    if let Some(v) = a.output_every {
        i.output_every = v;
    }
    let p = &mut s.perturbation;
    if let Some(v) = &a.perturb_position {
        p.position = array("perturb-position", v)?;
    }
    if let Some(v) = &a.perturb_rotation {
        p.rotation = array("perturb-rotation", v)?;
    }
    if let Some(v) = &a.initial_momentum {
        p.momentum = array("initial-momentum", v)?;
    }
    let t = &mut s.model_terms;
    if a.wu_damping {
        t.linear_damping = kirchhoff_dynamics::vehicle::LINEAR_DAMPING;
        t.quadratic_damping = kirchhoff_dynamics::vehicle::QUADRATIC_DAMPING;
    }
    if let Some(v) = &a.linear_damping {
        t.linear_damping = array("linear-damping", v)?;
    }
    if let Some(v) = &a.quadratic_damping {
        t.quadratic_damping = array("quadratic-damping", v)?;
    }
    if let Some(v) = &a.current {
        t.current = array("current", v)?;
    }
    if let Some(v) = &a.disturbance_force {
        t.disturbance_force = array("disturbance-force", v)?;
    }
    if let Some(v) = &a.disturbance_torque {
        t.disturbance_torque = array("disturbance-torque", v)?;
    }
    Ok(s)
}
