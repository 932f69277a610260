//! The simulator: the scenarios in the CLI's schema (as dicts), a run's columns, manifest and
//! summary, and sweeps. The same library calls as the `kirchhoff` command, so the numbers are
//! the command's to the bit.

use crate::batch::array;
use kirchhoff_dynamics::closed_loop::IntegrationError;
use kirchhoff_sim::config::{
    AnyScenario, ConfigError, Manifest, SCENARIOS, Status, default_table, merge, scenario_of,
};
use kirchhoff_sim::record::{Record, Summary};
use kirchhoff_sim::report::RunReport;
use kirchhoff_sim::sweep::{ColumnType, SweepRow, SweepSpec, Value};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rayon::prelude::*;
use std::ops::ControlFlow;

/// A configuration argument as JSON text: a dict of the CLI's schema's keys (what
/// `kirchhoff.default_config(name)` returns, or only the keys to change), checked by the
/// package's `_json` (a `TypeError` for anything but a dict, a `ValueError` naming the key of a
/// NaN or an infinity); or that dict's JSON text; `None` for the defaults.
pub fn config_arg(config: Option<&Bound<'_, PyAny>>) -> PyResult<Option<String>> {
    match config {
        None => Ok(None),
        Some(c) if c.is_none() => Ok(None),
        Some(c) => match c.extract::<String>() {
            Ok(text) => Ok(Some(text)),
            Err(_) => c
                .py()
                .import("kirchhoff")?
                .getattr("_json")?
                .call1((c,))?
                .extract(),
        },
    }
}

/// A configuration error as the package states it: the key and what is wrong with it.
fn config_error(e: &ConfigError) -> PyErr {
    match e {
        ConfigError::Parse { message, .. } => PyValueError::new_err(format!("config: {message}")),
        e => PyValueError::new_err(format!("config: {e}")),
    }
}

/// A scenario from a JSON object in the CLI's TOML schema (`scenario` names it, by default
/// `bluerov2-helix`; every other key is merged onto that scenario's defaults).
pub fn scenario_of_json(json: Option<&str>) -> PyResult<AnyScenario> {
    let mut user: toml::Table = match json {
        Some(j) => {
            serde_json::from_str(j).map_err(|e| PyValueError::new_err(format!("config: {e}")))?
        }
        None => toml::Table::new(),
    };
    let name = match user.remove("scenario") {
        None => SCENARIOS[0].0.to_string(),
        Some(toml::Value::String(s)) => s,
        Some(v) => {
            return Err(PyValueError::new_err(format!(
                "config: `scenario` must be a name, not {v}"
            )));
        }
    };
    let mut table = default_table(&name).map_err(|e| config_error(&e))?;
    merge(&mut table, user);
    scenario_of(&name, table).map_err(|e| config_error(&e))
}

/// The scenarios' names and the groups their vehicles move on.
#[pyfunction]
pub fn scenarios() -> Vec<(&'static str, &'static str)> {
    SCENARIOS.to_vec()
}

/// A scenario's defaults as JSON in the CLI's schema, with its name.
#[pyfunction]
pub fn default_config_json(name: &str) -> PyResult<String> {
    let table = default_table(name).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let mut v = serde_json::to_value(&table).map_err(|e| PyValueError::new_err(e.to_string()))?;
    if let serde_json::Value::Object(m) = &mut v {
        m.insert("scenario".into(), serde_json::Value::String(name.into()));
    }
    Ok(v.to_string())
}

/// What a run returns to Python.
struct Recorded {
    header: Vec<String>,
    rows: Vec<f64>,
    manifest: String,
    summary: serde_json::Value,
    stopped: Option<String>,
    /// The run never started: its initial state overflows ([`kirchhoff_sim::report::unrepresentable_start`]).
    unrepresentable: Option<String>,
}

/// The most fixed steps a run may take unless `max_steps` says otherwise (the command's
/// `--max-steps` default).
const MAX_STEPS: f64 = 1e10;

/// Refuses a run of more than `max_steps` fixed steps, and reserves its rows (`MemoryError`
/// when they cannot fit), before it starts.
fn sized<R: Record>(
    expected_samples: usize,
    steps: Option<usize>,
    max_steps: f64,
) -> PyResult<Vec<f64>> {
    if !(max_steps.is_finite() && max_steps >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "max_steps: {max_steps} is not a finite number, at least 0"
        )));
    }
    if let Some(n) = steps
        && n as f64 > max_steps
    {
        return Err(PyValueError::new_err(format!(
            "the run would take {:e} steps, more than max_steps = {max_steps:e}; raise it, or \
             lengthen the step",
            n as f64
        )));
    }
    crate::batch::reserved(crate::batch::count(&[expected_samples], R::header().len())?)
}

fn record<R: Record>(
    scenario: &AnyScenario,
    mut rows: Vec<f64>,
    stop: &std::sync::atomic::AtomicBool,
    simulate: impl FnOnce(&mut dyn FnMut(&R) -> ControlFlow<()>) -> Result<(), IntegrationError>,
) -> Recorded {
    let header = R::header();
    let mut summary = Summary::<R>::new();
    let result = simulate(&mut |s: &R| {
        if stop.load(std::sync::atomic::Ordering::Relaxed) {
            return ControlFlow::Break(());
        }
        s.values(&mut rows);
        summary.push(s);
        ControlFlow::Continue(())
    });
    let stopped = result.err();
    let unrepresentable = stopped
        .as_ref()
        .and_then(|e| kirchhoff_sim::report::unrepresentable_start(e, summary.samples));
    let status = match &stopped {
        None => Status::Complete,
        Some(e) => Status::Incomplete {
            t: summary.last.map_or(0.0, |s| s.t()),
            reason: e.to_string(),
        },
    };
    let report = RunReport::new(
        scenario,
        &summary,
        stopped.as_ref().map(|e| e as &dyn std::fmt::Display),
    );
    let mut manifest = Manifest::new(scenario, status, vec![]);
    manifest.certificate = report.certificate;
    let manifest = serde_json::to_string(&manifest).expect("a manifest serialises");
    let json = serde_json::to_value(&report).expect("a report serialises");
    Recorded {
        header,
        rows,
        manifest,
        summary: json,
        stopped: stopped.map(|e| e.to_string()),
        unrepresentable,
    }
}

/// Runs a scenario (JSON in the CLI's schema): `(columns, manifest JSON, summary JSON, why it
/// stopped early or None)`. The columns are those of the command's `trajectory.csv`. Refuses a
/// run of more than `max_steps` fixed steps, raises `MemoryError` before starting a run whose
/// rows cannot fit, and `KeyboardInterrupt` on Ctrl-C (checked every 20 ms).
#[pyfunction]
#[pyo3(signature = (config_json = None, max_steps = MAX_STEPS))]
pub fn simulate_json<'py>(
    py: Python<'py>,
    config_json: Option<&str>,
    max_steps: f64,
) -> PyResult<(Bound<'py, PyDict>, String, String, Option<String>)> {
    let scenario = scenario_of_json(config_json)?;
    let invalid = |e: kirchhoff_dynamics::validation::ParameterError| {
        PyValueError::new_err(format!("invalid configuration: {e}"))
    };
    let fixed = |run_adaptive: bool, steps: usize| (!run_adaptive).then_some(steps);
    let r = match &scenario {
        AnyScenario::Helix(s) => {
            let run = s.build().map_err(invalid)?;
            let rows = sized::<kirchhoff_sim::scenario::SE3Sample>(
                run.expected_samples(),
                fixed(run.adaptive.is_some(), run.settings.steps()),
                max_steps,
            )?;
            crate::batch::interruptible(py, |stop| {
                record(&scenario, rows, stop, |rec| run.simulate(rec).map(|_| ()))
            })?
        }
        AnyScenario::Planar(s) => {
            let run = s.build().map_err(invalid)?;
            let rows = sized::<kirchhoff_sim::planar::SE2Sample>(
                run.expected_samples(),
                fixed(run.adaptive.is_some(), run.settings.steps()),
                max_steps,
            )?;
            crate::batch::interruptible(py, |stop| {
                record(&scenario, rows, stop, |rec| run.simulate(rec).map(|_| ()))
            })?
        }
        AnyScenario::Realistic(s) => {
            let run = s.build().map_err(invalid)?;
            let rows = sized::<kirchhoff_sim::realistic::RealisticSample>(
                run.expected_samples(),
                Some(run.samples.saturating_mul(run.settings.substeps)),
                max_steps,
            )?;
            crate::batch::interruptible(py, |stop| {
                record(&scenario, rows, stop, |rec| {
                    run.simulate(|s| rec(s).is_break()).map(|_| ())
                })
            })?
        }
    };
    if let Some(why) = r.unrepresentable {
        return Err(PyValueError::new_err(why));
    }
    let columns = PyDict::new(py);
    let width = r.header.len();
    let n = r.rows.len() / width;
    for (j, name) in r.header.iter().enumerate() {
        let col: Vec<f64> = (0..n).map(|i| r.rows[i * width + j]).collect();
        columns.set_item(name, array(py, col, &[n], &[])?)?;
    }
    Ok((columns, r.manifest, r.summary.to_string(), r.stopped))
}

/// Runs a sweep (JSON in the schema of a sweep file): the table of `sweep.csv` as columns
/// (numbers as float arrays, absent values as NaN; `converged` as bools, `failure` as strings).
#[pyfunction]
pub fn sweep_json<'py>(py: Python<'py>, spec_json: &str) -> PyResult<Bound<'py, PyDict>> {
    let value: serde_json::Value =
        serde_json::from_str(spec_json).map_err(|e| PyValueError::new_err(format!("spec: {e}")))?;
    if !value.is_object() {
        return Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "spec: a sweep is a dict of its fields (samples, seed, ...), not {value}"
        )));
    }
    // merged onto the default sweep: any field or table may be left out
    let user =
        toml::Table::try_from(value).map_err(|e| PyValueError::new_err(format!("spec: {e}")))?;
    let spec =
        SweepSpec::over_defaults(user).map_err(|e| PyValueError::new_err(format!("spec: {e}")))?;
    spec.check()
        .map_err(|e| PyValueError::new_err(format!("spec: {e}")))?;
    // the rows, and each column as Python receives it, must fit
    let mut rows: Vec<SweepRow> = crate::batch::reserved(spec.samples)?;
    crate::batch::reserved::<f64>(crate::batch::count(&[spec.samples], 2)?)?;
    crate::batch::interruptible(py, |stop| {
        // a few samples per thread at a time, each starting only if Ctrl-C has not come: the
        // call stops within about one sample's time (a 30 s horizon takes tens of ms)
        let block = 4 * rayon::current_num_threads();
        let stopped = || stop.load(std::sync::atomic::Ordering::Relaxed);
        for start in (0..spec.samples).step_by(block) {
            let end = (start + block).min(spec.samples);
            let part: Vec<Option<SweepRow>> = (start..end)
                .into_par_iter()
                .map(|i| (!stopped()).then(|| spec.sample(i)))
                .collect();
            if part.iter().any(Option::is_none) {
                return;
            }
            rows.extend(part.into_iter().flatten());
        }
    })?;
    let table = PyDict::new(py);
    for column in SweepRow::COLUMNS {
        let values = rows.iter().map(|r| column.value(r));
        match column.ty() {
            ColumnType::Text => {
                let v: Vec<String> = values
                    .map(|x| match x {
                        Value::Text(t) => t,
                        _ => String::new(),
                    })
                    .collect();
                table.set_item(column.name, PyList::new(py, v)?)?;
            }
            ColumnType::Flag => {
                let v: Vec<bool> = values.map(|x| x == Value::Flag(true)).collect();
                table.set_item(column.name, numpy::PyArray::from_vec(py, v))?;
            }
            ColumnType::Number => {
                let v: Vec<f64> = values
                    .map(|x| match x {
                        Value::Number(n) => n,
                        _ => f64::NAN,
                    })
                    .collect();
                let n = v.len();
                table.set_item(column.name, array(py, v, &[n], &[])?)?;
            }
        }
    }
    Ok(table)
}

/// Adds the simulator's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(scenarios, m)?)?;
    m.add_function(wrap_pyfunction!(default_config_json, m)?)?;
    m.add_function(wrap_pyfunction!(simulate_json, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_json, m)?)?;
    Ok(())
}
