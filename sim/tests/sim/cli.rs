//! The `kirchhoff` binary, run as a user would: outputs of short runs, exit codes, and what a
//! failed, diverged or concurrent run leaves behind.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

pub(crate) fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_kirchhoff"))
}

/// A scratch folder for one test, removed when the test ends (pass or fail); its name is unique
/// within the process, so that tests running in parallel never share one.
pub(crate) struct Scratch(pub(crate) PathBuf);

impl Scratch {
    pub(crate) fn new(name: &str) -> Self {
        static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let d =
            std::env::temp_dir().join(format!("kirchhoff-cli-{}-{k}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        Self(d)
    }
    pub(crate) fn join(&self, p: &str) -> PathBuf {
        self.0.join(p)
    }
    /// Writes a file in the scratch folder and returns its path.
    pub(crate) fn file(&self, name: &str, text: &str) -> PathBuf {
        let p = self.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

pub(crate) fn run(cmd: &mut Command) -> Output {
    cmd.output().unwrap()
}

pub(crate) fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

pub(crate) fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Every file of a folder with its bytes, sorted by name.
pub(crate) fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

/// The names in a folder, hidden ones included.
pub(crate) fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

pub(crate) fn csv_times(dir: &Path) -> Vec<f64> {
    std::fs::read_to_string(dir.join("trajectory.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect()
}

/// A run that must fail with `code` before writing anything, its stderr mentioning `expect`.
fn fails_without_writing(args: &[&str], config: Option<(&str, &str)>, code: i32, expect: &str) {
    let s = Scratch::new("fail");
    let out = s.join("out");
    let mut cmd = bin();
    cmd.args(["simulate", "--out"]).arg(&out).args(args);
    if let Some((name, text)) = config {
        cmd.arg("--config").arg(s.file(name, text));
    }
    let o = run(&mut cmd);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
    assert!(
        err.contains(expect),
        "{args:?}: stderr {err:?} does not mention {expect:?}"
    );
    assert!(err.len() < 1000, "{args:?}: a {} byte message", err.len());
    assert!(!out.exists(), "{args:?} wrote {}", out.display());
}

#[test]
fn bad_configurations_fail_cleanly() {
    fails_without_writing(&["--step", "0"], None, 2, "step");
    fails_without_writing(&["--step", "-0.001"], None, 2, "step");
    fails_without_writing(&["--horizon", "nan"], None, 2, "horizon");
    fails_without_writing(&["--k-rp", "1,1,-2"], None, 2, "K^R_p");
    fails_without_writing(&["--k-xd", "1,0,1"], None, 2, "K^x_d");
    fails_without_writing(&["--k-rd", "1,2"], None, 2, "3 numbers");
    fails_without_writing(&["--m", "17,24.2,-26"], None, 2, "positive definite");
    fails_without_writing(&["--d", "0,-5,0,5,0,0,0,0,0"], None, 2, "positive definite");
    let unknown = "[helix]\nradius = 2.0\nspeed = 3.0\n";
    fails_without_writing(&[], Some(("u.toml", unknown)), 2, "unknown field");
    // the key, and its line in the file
    fails_without_writing(&[], Some(("u.toml", unknown)), 2, "`helix.speed`");
    fails_without_writing(&[], Some(("u.toml", unknown)), 2, "at line 3, column 9");
    // a syntax error is located by line
    fails_without_writing(
        &[],
        Some(("l.toml", "[helix]\nradius = 2.0\nrate = = 1\n")),
        2,
        "line 3",
    );
    // any parameter by its path, and a mistyped path is refused
    fails_without_writing(
        &["--set", "helix.speed=3"],
        None,
        2,
        "unknown field `speed`",
    );
    fails_without_writing(
        &["--set", "gains.k_rp=[[1,0,0],[0,1,0],[0,0,-2]]"],
        None,
        2,
        "K^R_p",
    );
    fails_without_writing(&["--set", "helix.radius"], None, 2, "PATH=VALUE");
    let negative = "[integrator]\nstep = -1.0\n";
    fails_without_writing(&[], Some(("s.toml", negative)), 2, "step");
    fails_without_writing(&[], Some(("b.toml", "not toml at all [[[")), 2, "b.toml");
}

/// Item 8 of the reliability review: messages name what is wrong, at any scale.
#[test]
fn messages_say_what_is_wrong() {
    // ill-conditioned, not indefinite
    fails_without_writing(
        &["--m", "1e12,1e12,1e12"],
        None,
        2,
        "inertia is too ill-conditioned",
    );
    // a flag takes finite numbers only (1e309 overflows to infinity)
    for (flag, v) in [
        ("--perturb-rotation", "1,nan,0"),
        ("--disturbance-force", "0,0,inf"),
        ("--horizon", "1e309"),
    ] {
        fails_without_writing(&[flag, v], None, 2, "is not a finite number");
    }
    fails_without_writing(&["--radius", "1e309"], None, 2, "it overflows f64");
    // which entry is not finite, where a file or --set gives one
    fails_without_writing(
        &["--set", "perturbation.rotation=[1, nan, 0]"],
        None,
        2,
        "perturbation.rotation[1] = NaN",
    );
    fails_without_writing(
        &["--set", "model_terms.disturbance_force=[0, 0, inf]"],
        None,
        2,
        "model_terms.disturbance_force[2] = inf",
    );
    // a one-line 2 MB file is refused by its size; a long value is quoted shortly
    let big = format!("x = \"{}\"\n", "a".repeat(2 << 20));
    fails_without_writing(&[], Some(("big.toml", &big)), 2, "more than the");
    let long = format!("[helix]\nradius = {}\n", "1".repeat(5000));
    fails_without_writing(&[], Some(("long.toml", &long)), 2, "line 2");
    // the format is the extension's, in any case, and an unknown one is refused
    fails_without_writing(&[], Some(("s.yaml", "")), 2, "unknown format");
    fails_without_writing(&[], Some(("s.JSON", "{}")), 2, "JSON manifest");
    fails_without_writing(&[], Some(("s.TOML", "[x]")), 2, "TOML scenario");
}

/// Gains are judged relative to their own scale: a tiny positive-definite gain is valid.
#[test]
fn tiny_gains_are_valid() {
    let s = Scratch::new("tiny-gains");
    let o = run(bin()
        .args(["--k-rp", "1e-13,1e-13,1e-13", "--k-xd", "1e-13,1e-13,1e-13"])
        .args(["--horizon", "0.05", "--no-plots", "--out"])
        .arg(s.join("out")));
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_short_run_writes_every_output_and_repeats_from_its_manifest() {
    let s = Scratch::new("short");
    let out = s.join("out");
    let o = run(bin().args(["--horizon", "0.5", "--out"]).arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    // no progress bar or other noise on a stderr that is not a terminal
    assert_eq!(stderr(&o), "");
    let text = stdout(&o);
    for word in [
        "final position error",
        "orders of magnitude",
        "L non-increasing      yes",
        "theorem               covers this plant",
        "peak",
        "wall time",
    ] {
        assert!(text.contains(word), "summary lacks {word:?}: {text}");
    }
    for f in [
        "trajectory.csv",
        "manifest.json",
        "lyapunov.png",
        "tracking_error.png",
        "trajectory3d.png",
        "momenta.png",
        "inputs.png",
        "lyapunov.svg",
        "tracking_error.svg",
    ] {
        let m = std::fs::metadata(out.join(f)).unwrap_or_else(|_| panic!("{f} missing"));
        assert!(m.len() > 100, "{f} is empty");
    }
    // nothing but the outputs: no temporary folder is left beside them
    assert_eq!(names(&s.0), ["out"]);
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), 1 + 9 + 3 + 3 + 3 + 9 + 3 + 3 + 3 + 3 + 3 + 1);
    assert_eq!(&header[..3], ["t", "R11", "R12"]);
    assert_eq!(header[10], "x1");
    assert_eq!(header[header.len() - 1], "L");
    assert_eq!(lines.count(), 51); // t = 0, 0.01, ..., 0.5
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(manifest.contains("\"status\": \"complete\""), "{manifest}");
    // the manifest repeats the run exactly
    let again = s.join("again");
    let o = run(bin()
        .arg("simulate")
        .arg("--config")
        .arg(out.join("manifest.json"))
        .arg("--no-plots")
        .arg("--out")
        .arg(&again));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(again.join("trajectory.csv")).unwrap(),
        csv
    );
}

/// Flags stand before or after the subcommand alike.
#[test]
fn flags_before_the_subcommand_apply() {
    let s = Scratch::new("flags-first");
    let mine = s.join("mine");
    // each subcommand takes its own flags, after it; a run's flags without a subcommand
    let o = run(bin()
        .arg("--out")
        .arg(&mine)
        .args(["--horizon", "0.1", "--no-plots", "simulate"]));
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("the subcommand 'simulate' cannot be used with") && !mine.exists(),
        "{}",
        stderr(&o)
    );
    for args in [
        &["simulate", "--horizon", "0.1", "--no-plots", "--out"][..],
        &["--horizon", "0.1", "--no-plots", "--out"][..],
    ] {
        let o = run(bin().args(args).arg(&mine));
        assert!(o.status.success(), "{}", stderr(&o));
        assert_eq!(csv_times(&mine).len(), 11);
        assert_eq!(names(&mine), ["manifest.json", "trajectory.csv"]);
    }
    // default-config applies the scenario flags, and clap refuses those of a run by name
    let o = run(bin().args(["default-config", "--horizon", "5"]));
    assert!(o.status.success());
    assert!(stdout(&o).contains("horizon = 5.0"), "{}", stdout(&o));
    let o = run(bin().arg("default-config").arg("--out").arg(&mine));
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("unexpected argument '--out' found"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn default_config_round_trips() {
    let s = Scratch::new("default-config");
    let o = run(bin().arg("default-config"));
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("[gains]") && text.contains("k_rp"));
    let cfg = s.file("default.toml", &text);
    let o = run(bin()
        .args(["simulate", "--horizon", "0.05", "--no-plots", "--config"])
        .arg(&cfg)
        .arg("--out")
        .arg(s.join("out")));
    assert!(o.status.success(), "{}", stderr(&o));
}

/// "Final" is the state at the horizon, whatever the output interval and step.
#[test]
fn the_last_sample_is_at_the_horizon() {
    let s = Scratch::new("horizon");
    for (args, last, count) in [
        (&["--horizon", "0.2", "--output-every", "301"][..], 0.2, 2),
        (&["--horizon", "0.2", "--output-every", "7"][..], 0.2, 30),
        (
            &[
                "--horizon",
                "0.001",
                "--step",
                "0.0007",
                "--output-every",
                "1",
            ][..],
            0.001,
            3,
        ),
        (&["--horizon", "0.001", "--step", "0.001"][..], 0.001, 2),
    ] {
        let out = s.join("out");
        let o = run(bin().args(args).args(["--no-plots", "--out"]).arg(&out));
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        let t = csv_times(&out);
        assert_eq!(t.len(), count, "{args:?}: {t:?}");
        assert_eq!(*t.last().unwrap(), last, "{args:?}");
        assert!(
            stdout(&o).contains(&format!("{count} samples, {last} s simulated")),
            "{}",
            stdout(&o)
        );
    }
    // the final errors printed are those at the horizon, not the initial ones
    let out = s.join("out");
    let every = run(bin()
        .args(["--horizon", "0.3", "--no-plots", "--out"])
        .arg(&out));
    let once = run(bin()
        .args([
            "--horizon",
            "0.3",
            "--output-every",
            "1000",
            "--no-plots",
            "--out",
        ])
        .arg(&out));
    let final_lines = |o: &Output| {
        stdout(o)
            .lines()
            .filter(|l| l.contains("final"))
            .map(String::from)
            .collect::<Vec<_>>()
    };
    assert_eq!(final_lines(&every), final_lines(&once));
    assert_eq!(final_lines(&every).len(), 3);
}

/// A finite blow-up is a divergence: exit 1, the time said, the samples up to it kept and
/// marked incomplete.
#[test]
fn divergence_is_reported_and_keeps_what_was_computed() {
    let s = Scratch::new("diverge");
    let out = s.join("out");
    // the paper's loop at the default 1 ms step goes unstable near 78 s (the inertial lever arm)
    let o = run(bin().args(["--horizon", "78.38", "--out"]).arg(&out));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let (err, text) = (stderr(&o), stdout(&o));
    assert!(err.contains("diverged at t = "), "{err}");
    assert!(err.contains("smaller --step"), "{err}");
    assert!(text.contains("STOPPED at t = "), "{text}");
    assert!(text.contains("last (t = "), "{text}");
    assert!(!text.contains("final"), "{text}");
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(manifest.contains("\"incomplete\""), "{manifest}");
    let t = csv_times(&out);
    assert!(t.len() > 7000 && *t.last().unwrap() > 70.0, "{}", t.len());
    assert!(out.join("lyapunov.png").exists());
    // a rise that starts below round-off is still a rise, and past the bound a divergence
    let o = run(bin()
        .args([
            "--horizon",
            "78",
            "--output-every",
            "1000",
            "--no-plots",
            "--out",
        ])
        .arg(&out));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("L non-increasing      NO: rose between"),
        "{text}"
    );
    assert!(!text.contains("yes"), "{text}");
}

/// Options that would be silently ignored are refused.
#[test]
fn ignored_options_are_refused() {
    fails_without_writing(&["--current", "1,0,0"], None, 2, "only through the damping");
    fails_without_writing(&["--rtol", "1e-3"], None, 2, "--method rkmk45");
    fails_without_writing(&["--method", "rkmk45", "--rtol", "nan"], None, 2, "rtol");
    fails_without_writing(
        &[],
        Some(("t.toml", "[integrator]\natol = -1.0\n")),
        2,
        "atol",
    );
    // a current with damping is accepted
    let s = Scratch::new("current");
    let o = run(bin()
        .args(["--current", "0.1,0,0", "--wu-damping", "--horizon", "0.05"])
        .args(["--no-plots", "--out"])
        .arg(s.join("out")));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("does not cover this run: it has damping"));
    assert!(stdout(&o).contains("L along the run       measured (not guaranteed)"));
}

/// `--method rkmk45` writes the same sample times as the fixed step, records the method and its
/// tolerances in the manifest, and the manifest replays the run exactly.
#[test]
fn error_controlled_run_and_replay() {
    let s = Scratch::new("rkmk45");
    let out = s.join("out");
    let o = run(bin()
        .args(["simulate", "--method", "rkmk45", "--rtol", "1e-8"])
        .args(["--horizon", "0.5", "--no-plots", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let times = csv_times(&out);
    assert_eq!(times.len(), 51);
    assert_eq!(times[50], 0.5);
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(
        manifest.contains("\"rkmk45\"") && manifest.contains("1e-8"),
        "{manifest}"
    );
    let again = s.join("again");
    let o = run(bin()
        .arg("simulate")
        .arg("--config")
        .arg(out.join("manifest.json"))
        .args(["--no-plots", "--out"])
        .arg(&again));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(again.join("trajectory.csv")).unwrap(),
        csv
    );
    fails_without_writing(&["--method", "rkmk45", "--rtol", "0"], None, 2, "rtol");
    // a first step far too large for the stiff loop is shortened, not fatal
    let o = run(bin()
        .args(["--method", "rkmk45", "--step", "1", "--output-every", "1"])
        .args(["--horizon", "2", "--no-plots", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("rejected"));
}

/// A stdout that cannot take the summary (a pipe closed for reading, a full device) is an error
/// with exit 3, not a panic, and like every exit 3 it leaves the previous results as they were:
/// the summary is printed before the new results are moved into place.
#[test]
fn closed_or_full_stdout_is_an_error() {
    let s = Scratch::new("stdout");
    let out = s.join("out");
    // a pipe whose reading end is closed before the run starts: every write fails
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let o = bin()
        .args(["--horizon", "0.2", "--no-plots", "--out"])
        .arg(&out)
        .stdout(writer)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("cannot write to stdout"),
        "{}",
        stderr(&o)
    );
    assert!(
        !out.exists(),
        "a run whose summary was lost replaced its output"
    );
    let o = run(bin()
        .args(["--horizon", "0.1", "--no-plots", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let before = snapshot(&out);
    let full = File::options().write(true).open("/dev/full").unwrap();
    let o = bin()
        .args(["--horizon", "0.2", "--no-plots", "--out"])
        .arg(&out)
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("No space left"), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("keeps its previous contents"),
        "{}",
        stderr(&o)
    );
    assert_eq!(snapshot(&out), before);
    assert_eq!(names(&s.0), ["out"]);
}

/// Runs whose output would be unreasonably large are refused before they start.
#[test]
fn oversized_runs_are_refused_before_starting() {
    fails_without_writing(&["--horizon", "1e9"], None, 2, "--max-output-mb");
    fails_without_writing(&["--step", "1e-308"], None, 2, "steps");
    fails_without_writing(
        &["--step", "1e-9", "--output-every", "1000000"],
        None,
        2,
        "--max-steps",
    );
    // the limit can be raised
    let s = Scratch::new("limits");
    let o = run(bin()
        .args([
            "--horizon",
            "0.1",
            "--max-output-mb",
            "0.01",
            "--no-plots",
            "--out",
        ])
        .arg(s.join("out")));
    assert_eq!(o.status.code(), Some(2));
    let o = run(bin()
        .args([
            "--horizon",
            "0.1",
            "--max-output-mb",
            "1",
            "--no-plots",
            "--out",
        ])
        .arg(s.join("out")));
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Runs `kirchhoff` under a file-size limit (KiB), with `SIGXFSZ` ignored so that writes past
/// it fail with `EFBIG` as on a full disk.
pub(crate) fn run_with_file_limit(kib: u32, args: &[&str], out: &Path) -> Output {
    Command::new("bash")
        .arg("-c")
        .arg(format!("trap '' XFSZ; ulimit -f {kib}; exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_kirchhoff"))
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// A failed write leaves the previous complete results as they were, and no temporary folder.
#[test]
fn failed_writes_leave_the_previous_results_intact() {
    let s = Scratch::new("integrity");
    let out = s.join("out");
    let o = run(bin().args(["--horizon", "0.5", "--out"]).arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let before = snapshot(&out);
    // the CSV does not fit
    let o = run_with_file_limit(100, &["--horizon", "5", "--no-plots"], &out);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("trajectory.csv"), "{}", stderr(&o));
    assert_eq!(snapshot(&out), before);
    assert_eq!(names(&s.0), ["out"]);
    // the CSV fits, a plot does not: the error names the plot
    let o = run_with_file_limit(100, &["--horizon", "0.4"], &out);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains(".png"), "{}", stderr(&o));
    assert_eq!(snapshot(&out), before);
    assert_eq!(names(&s.0), ["out"]);
    // a complete run without plots replaces the whole set: no old plots beside new data
    let o = run(bin()
        .args(["--horizon", "0.3", "--no-plots", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(names(&out), ["manifest.json", "trajectory.csv"]);
}

/// One run at a time per output folder, and a folder that is not a kirchhoff output is never
/// replaced.
#[test]
fn output_folders_are_locked_and_protected() {
    let s = Scratch::new("lock");
    let out = s.join("out");
    let o = run(bin()
        .args(["--horizon", "0.1", "--no-plots", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let before = snapshot(&out);
    // a run removes its lock file when it ends
    assert_eq!(names(&s.0), ["out"]);
    // another run holds the lock
    let lock = File::options()
        .create(true)
        .truncate(false)
        .write(true)
        .open(s.join(".out.lock"))
        .unwrap();
    lock.try_lock().unwrap();
    let o = run(bin()
        .args(["--horizon", "0.2", "--no-plots", "--out"])
        .arg(&out));
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("another run is writing"),
        "{}",
        stderr(&o)
    );
    assert_eq!(snapshot(&out), before);
    lock.unlock().unwrap();
    let o = run(bin()
        .args(["--horizon", "0.2", "--no-plots", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    // a folder of the user's own is left alone
    let theirs = s.join("theirs");
    std::fs::create_dir(&theirs).unwrap();
    std::fs::write(theirs.join("notes.txt"), "mine").unwrap();
    let o = run(bin()
        .args(["--horizon", "0.1", "--no-plots", "--out"])
        .arg(&theirs));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("refusing to replace"), "{}", stderr(&o));
    assert_eq!(names(&theirs), ["notes.txt"]);
}

/// Concurrent runs into one folder: each ends complete or refused, and the folder always holds
/// one run's CSV with that same run's manifest.
#[test]
fn concurrent_runs_never_mix_their_outputs() {
    let s = Scratch::new("concurrent");
    let out = s.join("out");
    for round in 0..5 {
        let horizons = ["0.3", "0.4"];
        let children: Vec<_> = horizons
            .iter()
            .map(|h| {
                bin()
                    .args(["--horizon", h, "--no-plots", "--out"])
                    .arg(&out)
                    .stdout(Stdio::null())
                    .stderr(Stdio::null())
                    .spawn()
                    .unwrap()
            })
            .collect();
        for mut c in children {
            let code = c.wait().unwrap().code();
            assert!(matches!(code, Some(0) | Some(4)), "round {round}: {code:?}");
        }
        let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
        let t = csv_times(&out);
        let last = *t.last().unwrap();
        assert!(
            manifest.contains(&format!("\"horizon\": {last}")),
            "round {round}: CSV ends at {last}, manifest {manifest}"
        );
    }
}

/// The planar vessel as a named scenario: its own CSV columns, a manifest that records the group
/// and replays exactly, a path plot from above; options of the other scenario are refused.
#[test]
fn the_planar_scenario_runs_from_the_cli() {
    let o = run(bin().arg("scenarios"));
    assert!(o.status.success());
    assert_eq!(
        stdout(&o),
        "bluerov2-helix\ncybership2-figure-eight\nbluerov2-realistic\n"
    );
    let s = Scratch::new("planar");
    let out = s.join("out");
    let o = run(bin()
        .args(["simulate", "--scenario", "cybership2-figure-eight", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("CyberShip II tracking a figure-eight"),
        "{text}"
    );
    assert!(text.contains("L non-increasing      yes"), "{text}");
    let i = text.find(" orders of magnitude").unwrap();
    let j = text[..i].rfind('(').unwrap();
    let orders: f64 = text[j + 1..i].parse().unwrap();
    assert!(orders >= 15.0, "{text}");
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert_eq!(
        header,
        "t,psi,x1,x2,pi,p1,p2,psid,xd1,xd2,pid,pd1,pd2,tau,f1,f2,L"
    );
    assert_eq!(csv_times(&out).last(), Some(&160.0));
    for f in [
        "path.png",
        "path.svg",
        "lyapunov.png",
        "tracking_error.png",
        "inputs.png",
        "momenta.png",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(
        manifest.contains("\"name\": \"cybership2-figure-eight\"")
            && manifest.contains("\"group\": \"SE(2)\""),
        "{manifest}"
    );
    let again = s.join("again");
    let o = run(bin()
        .arg("--config")
        .arg(out.join("manifest.json"))
        .args(["--no-plots", "--out"])
        .arg(&again));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(again.join("trajectory.csv")).unwrap(),
        csv
    );
    // its parameters by path; those of the other scenario refused
    let o = run(bin()
        .args([
            "--scenario",
            "cybership2-figure-eight",
            "--set",
            "figure_eight.rate=0.1",
        ])
        .args(["--horizon", "1", "--no-plots", "--out"])
        .arg(&again));
    assert!(o.status.success(), "{}", stderr(&o));
    fails_without_writing(
        &["--scenario", "cybership2-figure-eight", "--radius", "3"],
        None,
        2,
        "--radius is a parameter of the bluerov2-helix scenario",
    );
    fails_without_writing(&["--scenario", "nope"], None, 2, "unknown scenario");
    let o = run(bin().args(["default-config", "--scenario", "cybership2-figure-eight"]));
    assert!(stdout(&o).contains("\nscenario = \"cybership2-figure-eight\"\n"));
    // without --out, each scenario writes to out/NAME (here below the scratch folder)
    let o = run(bin()
        .args([
            "--scenario",
            "cybership2-figure-eight",
            "--horizon",
            "0.5",
            "--no-plots",
        ])
        .current_dir(&s.0));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        s.join("out/cybership2-figure-eight/trajectory.csv")
            .exists()
    );
    assert!(!s.join("out/bluerov2-helix").exists());
}

/// On a terminal a progress bar is drawn (here at once, `KIRCHHOFF_PROGRESS_AFTER_MS=0`, under
/// a pseudo-terminal from `script`); on a pipe nothing is (see the short-run test).
#[test]
fn a_progress_bar_shows_on_a_terminal() {
    let s = Scratch::new("progress");
    let cmd = format!(
        "{} --horizon 2 --no-plots --out {}",
        env!("CARGO_BIN_EXE_kirchhoff"),
        s.join("out").display()
    );
    let o = Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .env("KIRCHHOFF_PROGRESS_AFTER_MS", "0")
        .output()
        .expect("`script` (util-linux) runs the binary under a pseudo-terminal");
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("% simulated"),
        "no progress bar on a terminal: {text:?}"
    );
    assert!(text.contains("final position error"), "{text}");
}

/// A sweep shows its progress on a terminal (and nothing on a redirected stderr: the sweep
/// tests above check that stderr is empty).
#[test]
fn a_sweep_shows_progress_on_a_terminal() {
    let s = Scratch::new("sweep-progress");
    let cmd = format!(
        "{} sweep --samples 40 --horizon 3 --out {}",
        env!("CARGO_BIN_EXE_kirchhoff"),
        s.join("out").display()
    );
    let o = Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .output()
        .expect("`script` (util-linux) runs the binary under a pseudo-terminal");
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("/40 samples"),
        "no progress bar on a terminal: {text:?}"
    );
    assert!(text.contains("converged"), "{text}");
}

/// `bluerov2-realistic` for an hour (the helix descending 180 m): it completes on the path
/// within its thrusters' bounds, the CSV adds the thrusts and the commanded wrench, the summary
/// says the theorem does not cover the run and reports saturation and peak thrusts, and the
/// manifest repeats it.
#[test]
fn the_realistic_scenario_flies_an_hour_on_the_path() {
    let s = Scratch::new("realistic");
    let out = s.join("out");
    let o = run(bin()
        .args([
            "simulate",
            "--scenario",
            "bluerov2-realistic",
            "--horizon",
            "3600",
            "--no-plots",
            "--out",
        ])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for word in [
        "3600 s simulated",
        "theorem               does not cover this run: thruster saturation",
        "L along the run       measured (not guaranteed)",
        "time in saturation",
        "peak thrust / bound    T1=",
    ] {
        assert!(text.contains(word), "summary lacks {word:?}: {text}");
    }
    assert!(
        !text.contains("L non-increasing"),
        "no guarantee is claimed: {text}"
    );
    let final_error = |what: &str| -> f64 {
        text.lines()
            .find(|l| l.contains(what))
            .and_then(|l| l.split_whitespace().nth(3))
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("no {what} in {text}"))
    };
    assert!(final_error("final position error") < 0.01, "{text}");
    assert!(final_error("final attitude error") < 0.01, "{text}");
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let k = header
        .iter()
        .position(|h| *h == "T1")
        .expect("thrust columns");
    assert_eq!(
        &header[k..k + 8],
        ["T1", "T2", "T3", "T4", "T5", "T6", "T7", "T8"]
    );
    assert_eq!(
        header[header.len() - 6..],
        ["tauc1", "tauc2", "tauc3", "fc1", "fc2", "fc3"]
    );
    // every recorded thrust within the 16 V bounds (the CSV prints every bit)
    use kirchhoff_dynamics::vehicle::bluerov2::{T200_FORWARD_16V, T200_REVERSE_16V};
    let bounds = -T200_REVERSE_16V..=T200_FORWARD_16V;
    for line in csv.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        for t in &v[k..k + 8] {
            assert!(bounds.contains(t), "{t}");
        }
    }
    assert_eq!(csv.lines().count(), 1 + 36001);
    let again = s.join("again");
    let o = run(bin()
        .arg("simulate")
        .arg("--config")
        .arg(out.join("manifest.json"))
        .args(["--no-plots", "--horizon", "5", "--out"])
        .arg(&again));
    assert!(o.status.success(), "{}", stderr(&o));
    let short = std::fs::read_to_string(again.join("trajectory.csv")).unwrap();
    // the first 5 s of the hour, row for row
    let n = short.lines().count();
    assert_eq!(n, 1 + 51);
    assert!(
        csv.lines().take(n).eq(short.lines()),
        "the manifest replays the run"
    );
}

/// The realistic scenario is listed, prints its schema, and refuses the error-controlled method
/// and a plant step that does not divide the control period.
#[test]
fn the_realistic_scenario_is_listed_and_checked() {
    let o = run(bin().arg("scenarios"));
    assert!(stdout(&o).contains("bluerov2-realistic"), "{}", stdout(&o));
    let o = run(bin().args(["default-config", "--scenario", "bluerov2-realistic"]));
    let toml = stdout(&o);
    for t in [
        "[thrusters]",
        "[allocation]",
        "[sampling]",
        "method = \"box-least-squares\"",
    ] {
        assert!(toml.contains(t), "{t}: {toml}");
    }
    for (args, expect) in [
        (&["--method", "rkmk45"][..], "integrator.method"),
        (&["--step", "0.003"][..], "integrator.step"),
        (
            &["--set", "sampling.observer_gain=200"][..],
            "sampling.observer_gain = 200",
        ),
    ] {
        let s = Scratch::new("realistic-bad");
        let o = run(bin()
            .args([
                "simulate",
                "--scenario",
                "bluerov2-realistic",
                "--horizon",
                "1",
            ])
            .args(args)
            .arg("--out")
            .arg(s.join("out")));
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(expect), "{args:?}: {}", stderr(&o));
    }
}

/// `kirchhoff sweep`: the same rows on one thread and on two; shards merged equal the unsharded
/// sweep byte for byte (with its plots); a sample whose run fails is a row saying so.
#[test]
fn sweeps_are_deterministic_shardable_and_report_failures() {
    let s = Scratch::new("sweep");
    let sweep = |dir: &str, threads: &str, extra: &[&str]| {
        let o = run(bin()
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "sweep",
                "--samples",
                "9",
                "--seed",
                "7",
                "--horizon",
                "4",
                "--out",
            ])
            .arg(s.join(dir))
            .args(extra));
        assert!(o.status.success(), "{}", stderr(&o));
        // a 4 s horizon is shorter than the slowest mode needs: the one line on stderr says so
        let err = stderr(&o);
        assert!(
            err.starts_with("warning: the 4 s horizon is shorter than the ")
                && err.lines().count() == 1,
            "no progress bar when stderr is not a terminal, only the horizon's warning: {err}"
        );
        std::fs::read(s.join(dir).join("sweep.csv")).unwrap()
    };
    let one = sweep("one", "1", &[]);
    let two = sweep("two", "2", &[]);
    assert_eq!(one, two, "the thread count changes no byte");
    assert_eq!(String::from_utf8_lossy(&one).lines().count(), 1 + 9);
    let shards: Vec<_> = (0..3)
        .map(|k| {
            let name = format!("shard{k}");
            sweep(&name, "2", &["--shard", &format!("{k}/3")]);
            s.join(&name)
        })
        .collect();
    let o = run(bin()
        .arg("sweep-merge")
        .args(&shards)
        .arg("--out")
        .arg(s.join("merged")));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read(s.join("merged").join("sweep.csv")).unwrap(),
        one
    );
    for f in ["convergence.png", "settling.png", "manifest.json"] {
        assert!(s.join("merged").join(f).exists(), "{f}");
    }
    // a missing shard is refused
    let o = run(bin()
        .arg("sweep-merge")
        .args(&shards[..2])
        .arg("--out")
        .arg(s.join("bad")));
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("shard 2/3 is missing"),
        "{}",
        stderr(&o)
    );
    // so are a repeated shard, a shard of another sweep, and a manifest naming no shard of it
    let other = s.join("other");
    let o = run(bin()
        .args([
            "sweep",
            "--samples",
            "9",
            "--seed",
            "2",
            "--shard",
            "2/3",
            "--out",
        ])
        .arg(&other));
    assert!(o.status.success(), "{}", stderr(&o));
    let edited = s.join("edited");
    std::fs::create_dir_all(&edited).unwrap();
    std::fs::copy(shards[2].join("sweep.csv"), edited.join("sweep.csv")).unwrap();
    let manifest = std::fs::read_to_string(shards[2].join("manifest.json")).unwrap();
    let (before, after) = manifest.split_once("\"shard\"").unwrap();
    let rest = &after[after.find(']').unwrap()..];
    std::fs::write(
        edited.join("manifest.json"),
        format!("{before}\"shard\": [7, 3{rest}"),
    )
    .unwrap();
    for (set, expect) in [
        (
            vec![&shards[0], &shards[1], &shards[1]],
            "shard 1/3 is given twice",
        ),
        (vec![&shards[0], &shards[1], &other], "different sweeps"),
        (
            vec![&shards[0], &shards[1], &edited],
            "shard 7/3, which does not exist",
        ),
    ] {
        let o = run(bin()
            .arg("sweep-merge")
            .args(set)
            .arg("--out")
            .arg(s.join("bad")));
        assert_eq!(o.status.code(), Some(2), "{expect}: {}", stderr(&o));
        assert!(stderr(&o).contains(expect), "{expect}: {}", stderr(&o));
        assert!(!s.join("bad").exists());
    }
    // an uncompensated buoyancy error of up to 50 N against a divergence bound of 1.5 L(0):
    // the samples that start closest to the helix end above the bound, each a row saying so
    let spec = s.file(
        "spec.toml",
        "samples = 12\nhorizon = 5.0\nmax_angle = 1.0\nmax_position = 0.001\n\
         net_buoyancy_error = 50.0\n[base.ideal.model_terms.restoring]\nweight = 100.0\n\
         buoyancy = 100.0\n[base.ideal.integrator]\ndivergence_growth = 1.5\n\
         divergence_floor = 1e-12\n",
    );
    let o = run(bin()
        .arg("sweep")
        .arg("--spec")
        .arg(&spec)
        .arg("--out")
        .arg(s.join("failing")));
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(s.join("failing").join("sweep.csv")).unwrap();
    let failed = csv.lines().skip(1).filter(|l| !l.ends_with(',')).count();
    assert!(failed > 0 && failed < 12, "{csv}");
    assert!(csv.contains("diverged at t = "), "{csv}");
    assert!(stdout(&o).contains(&format!("failed runs           {failed}")));
    // a flag of simulate that a sweep would ignore is refused
    let o = run(bin()
        .args(["sweep", "--samples", "2", "--step", "0.01", "--out"])
        .arg(s.join("x")));
    assert_eq!(o.status.code(), Some(2), "{}", stdout(&o));
    assert!(
        stderr(&o).contains("unexpected argument '--step' found"),
        "{}",
        stderr(&o)
    );
}

/// A thruster layout from a scenario file: `default-config` prints the Heavy's, a file with
/// another is flown (and its manifest replays it), and one that cannot heave is refused
/// before anything is written.
#[test]
fn thruster_layouts_come_from_the_scenario_file() {
    let o = run(bin().args(["default-config", "--scenario", "bluerov2-realistic"]));
    let toml = stdout(&o);
    assert_eq!(toml.matches("[[thrusters.layout]]").count(), 8, "{toml}");
    let vertical = "direction = [0.0, 0.0, -1.0]";
    assert_eq!(toml.matches(vertical).count(), 4, "{toml}");
    // the vertical thrusters tilted forward by about 11°
    let tilted = toml.replace(vertical, "direction = [0.2, 0.0, -1.0]");
    let s = Scratch::new("layout");
    let o = run(bin()
        .args(["simulate", "--horizon", "2", "--no-plots", "--config"])
        .arg(s.file("tilted.toml", &tilted))
        .arg("--out")
        .arg(s.join("out")));
    assert!(o.status.success(), "{}", stderr(&o));
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(s.join("out/manifest.json")).unwrap())
            .unwrap();
    let layout = manifest
        .pointer("/scenario/thrusters/layout")
        .and_then(|l| l.as_array())
        .unwrap_or_else(|| panic!("the manifest has the layout: {manifest}"));
    assert_eq!(layout.len(), 8);
    assert_eq!(layout[7]["direction"], serde_json::json!([0.2, 0.0, -1.0]));
    let flat = toml.replace(vertical, "direction = [1.0, 0.0, 0.0]");
    fails_without_writing(
        &[],
        Some(("flat.toml", &flat)),
        2,
        "cannot produce every wrench direction",
    );
}

/// A sweep of one's own scenario: `--config`, `--scenario` and `--set` set the base scenario the
/// samples vary (kept in the manifest); a planar or invalid base is refused before anything is
/// written.
#[test]
fn sweeps_vary_the_scenario_given() {
    let s = Scratch::new("sweep-base");
    let sweep = |dir: &str, args: &[&str]| {
        let o = run(bin()
            .args(["sweep", "--samples", "3", "--horizon", "4"])
            .args(args)
            .arg("--out")
            .arg(s.join(dir)));
        (o.status.code(), stderr(&o), s.join(dir))
    };
    let manifest = |dir: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap()
    };
    let (code, err, paper) = sweep("paper", &[]);
    assert_eq!(code, Some(0), "{err}");
    // the paper's scenario with softer position gains, from a scenario file
    let o = run(bin().arg("default-config"));
    let soft = stdout(&o).replace(
        "k_xp = [[20.0, 0.0, 0.0], [0.0, 20.0, 0.0], [0.0, 0.0, 20.0]]",
        "k_xp = [[5.0, 0.0, 0.0], [0.0, 5.0, 0.0], [0.0, 0.0, 5.0]]",
    );
    assert_ne!(soft, stdout(&o), "the default gains are printed");
    let file = s.file("soft.toml", &soft);
    let (code, err, mine) = sweep("soft", &["--config", file.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    let m = manifest(&mine);
    assert_eq!(
        m.pointer("/spec/base/ideal/gains/k_xp/0/0"),
        Some(&serde_json::json!(5.0))
    );
    assert_eq!(
        m.pointer("/spec/realistic"),
        Some(&serde_json::json!(false))
    );
    let rows = |dir: &std::path::Path| std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    assert_ne!(
        rows(&paper),
        rows(&mine),
        "the softer gains change the outcome"
    );
    // the realistic vehicle with a faster thruster response, from --scenario and --set
    let (code, err, real) = sweep(
        "real",
        &[
            "--scenario",
            "bluerov2-realistic",
            "--set",
            "thrusters.time_constant=0.02",
        ],
    );
    assert_eq!(code, Some(0), "{err}");
    let m = manifest(&real);
    assert_eq!(m.pointer("/spec/realistic"), Some(&serde_json::json!(true)));
    assert_eq!(
        m.pointer("/spec/base/realistic/thrusters/time_constant"),
        Some(&serde_json::json!(0.02))
    );
    // refused: a planar base, an invalid one, a flag that does not apply
    for (dir, args, expect) in [
        (
            "planar",
            &["--scenario", "cybership2-figure-eight"][..],
            "not cybership2-figure-eight",
        ),
        (
            "bad",
            &[
                "--set",
                "gains.k_xd=[[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]",
            ][..],
            "K^x_d",
        ),
        (
            "range",
            &[
                "--spec",
                s.file("range.toml", "inertia_error = 1.5")
                    .to_str()
                    .unwrap(),
            ][..],
            "sweep inertia_error",
        ),
        (
            "method",
            &["--method", "rkmk4"][..],
            "unexpected argument '--method' found",
        ),
        (
            "replaced",
            &["--set", "perturbation.position=[1.0, 0.0, 0.0]"][..],
            "replaces the perturbation",
        ),
    ] {
        let (code, err, out) = sweep(dir, args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains(expect), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
    }
}

/// The plots name each component by its body axis, and cut the start of a run that begins far
/// from its trajectory (saying so) so that the rest is readable.
#[test]
fn plots_name_their_components_and_cut_the_start() {
    let s = Scratch::new("plots");
    let out = s.join("out");
    let o = run(bin().args(["--horizon", "3", "--out"]).arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let inputs = std::fs::read_to_string(out.join("inputs.svg")).unwrap();
    for axis in [
        "roll (x)",
        "pitch (y)",
        "yaw (z)",
        "surge (x)",
        "sway (y)",
        "heave (z)",
    ] {
        assert!(inputs.contains(axis), "inputs.svg has no {axis}");
    }
    assert!(
        !inputs.contains("component"),
        "inputs.svg still says component"
    );
    assert!(inputs.contains("start cut"), "the 4.8 rad start is not cut");
    let momenta = std::fs::read_to_string(out.join("momenta.svg")).unwrap();
    assert!(momenta.contains("roll (x)") && momenta.contains("heave (z)"));
    // the force panel's start is within four times the rest: it is not cut
    let force_caption = inputs
        .split("force f, limits dashed")
        .nth(1)
        .expect("the force panel's caption");
    assert!(!force_caption[..40.min(force_caption.len())].contains("start cut"));
    // every axis has its unit, every colour its legend, no tick reads -0
    let errors = std::fs::read_to_string(out.join("tracking_error.svg")).unwrap();
    let path = std::fs::read_to_string(out.join("trajectory3d.svg")).unwrap();
    for (svg, text) in [
        (&inputs, "τ (N m)"),
        (&inputs, "f (N)"),
        (&momenta, "π (kg m²/s)"),
        (&momenta, "p (kg m/s)"),
        (&errors, "position error |x - x_d| (m)"),
        (&errors, "attitude error |log(R_d^T R)| (rad)"),
        (&path, "body x axis (surge)"),
        (&path, "body z axis (heave)"),
        (&path, "desired position x_d"),
        (&path, "-z (m)"),
    ] {
        assert!(svg.contains(text), "no {text:?}");
    }
    for (name, svg) in [
        ("inputs", &inputs),
        ("momenta", &momenta),
        ("trajectory3d", &path),
    ] {
        let texts = svg_texts(svg);
        assert!(texts.len() > 10, "{name}: {texts:?}");
        assert!(
            !texts.iter().any(|t| t == "-0" || t == "-0.0"),
            "{name} has a -0 tick"
        );
    }
}

/// The texts of an SVG's `<text>` elements.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// Tick labels keep the decimals their spacing needs, and never read -0 or a round-off.
#[test]
fn tick_labels_read_well() {
    // the command's formatter is private to the binary; its rules, seen through a plot: a run
    // whose momentum axis crosses zero labels it 0
    let s = Scratch::new("ticks");
    let out = s.join("out");
    let o = run(bin().args(["--horizon", "2", "--out"]).arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let texts = svg_texts(&std::fs::read_to_string(out.join("momenta.svg")).unwrap());
    assert!(
        texts.iter().any(|t| t == "0"),
        "no 0 tick on the momenta: {texts:?}"
    );
    assert!(
        !texts.iter().any(|t| t.contains("e-1") || t == "-0"),
        "a round-off tick: {texts:?}"
    );
}
