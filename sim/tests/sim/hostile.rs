//! Inputs a hostile user tries: each refused before anything is written,
//! or honoured, never silently misread.

use super::cli::{Scratch, bin, run, stderr};
use super::trust::refused;
use std::path::Path;

/// More shards than samples would leave empty shards that exit 0 and a set the merge refuses:
/// refused at the start.
#[test]
fn shards_the_sweep_cannot_fill_are_refused() {
    let s = Scratch::new("shards");
    for k in 0..5 {
        let out = s.join(&format!("k{k}"));
        let o = run(bin()
            .args([
                "sweep",
                "--samples",
                "3",
                "--horizon",
                "1",
                "--shard",
                &format!("{k}/5"),
                "--out",
            ])
            .arg(&out));
        refused(&o, "the sweep has 3 samples, so 5 shards leave some empty");
        assert!(!out.exists());
    }
    let o = run(bin()
        .args([
            "sweep",
            "--samples",
            "3",
            "--horizon",
            "1",
            "--no-plots",
            "--shard",
            "2/3",
            "--out",
        ])
        .arg(s.join("ok")));
    assert!(o.status.success(), "{}", stderr(&o));
}

/// A sweep flies its own method: `--set integrator.rtol` applies to an rkmk45 sweep (the
/// default), and is refused for an rkmk4 one.
#[test]
fn a_sweep_takes_the_tolerances_of_its_method() {
    let s = Scratch::new("sweep-rtol");
    let o = run(bin()
        .args([
            "sweep",
            "--samples",
            "1",
            "--horizon",
            "1",
            "--no-plots",
            "--set",
            "integrator.rtol=1e-3",
            "--out",
        ])
        .arg(s.join("a")));
    assert!(o.status.success(), "{}", stderr(&o));
    let spec = s.file(
        "rk4.toml",
        "samples = 1\nhorizon = 1.0\nmethod = \"rkmk4\"\n",
    );
    let o = run(bin()
        .args([
            "sweep",
            "--no-plots",
            "--set",
            "integrator.rtol=1e-3",
            "--spec",
        ])
        .arg(&spec)
        .arg("--out")
        .arg(s.join("b")));
    refused(&o, "the fixed-step rkmk4 does not use them");
}

/// `sweep-merge` refuses an `--out` that is one of its shards, lies inside one or holds one,
/// and leaves the shards as they were.
#[test]
fn a_merge_never_replaces_its_own_input() {
    let s = Scratch::new("merge-into-input");
    let shard = |k: usize| {
        let d = s.join(&format!("u/a{k}"));
        let o = run(bin()
            .args([
                "sweep",
                "--samples",
                "4",
                "--horizon",
                "1",
                "--no-plots",
                "--shard",
                &format!("{k}/2"),
                "--out",
            ])
            .arg(&d));
        assert!(o.status.success(), "{}", stderr(&o));
        d
    };
    let (a0, a1) = (shard(0), shard(1));
    let before = std::fs::read(a0.join("sweep.csv")).unwrap();
    for out in [
        a0.clone(),
        a0.join("inner"),
        s.join("u"),
        s.join("u/a1/../a0"),
    ] {
        let o = run(bin()
            .arg("sweep-merge")
            .arg(&a0)
            .arg(&a1)
            .arg("--out")
            .arg(&out));
        refused(&o, "the merge would replace its own input");
    }
    assert_eq!(std::fs::read(a0.join("sweep.csv")).unwrap(), before);
    let o = run(bin()
        .arg("sweep-merge")
        .arg(&a0)
        .arg(&a1)
        .args(["--no-plots", "--out"])
        .arg(s.join("merged")));
    assert!(o.status.success(), "{}", stderr(&o));
}

/// The job file's guards: without SPEC or SHARDS it stops at once, saying which.
#[test]
fn the_slurm_job_file_checks_its_variables() {
    let job = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/sweep.sbatch");
    for (env, missing) in [(vec![], "SPEC"), (vec![("SPEC", "x.toml")], "SHARDS")] {
        let o = std::process::Command::new("bash")
            .arg(&job)
            .env_clear()
            .env("PATH", std::env::var("PATH").unwrap_or_default())
            .envs(env)
            .output()
            .unwrap();
        assert!(!o.status.success());
        assert!(
            stderr(&o).contains(&format!("set {missing} to")),
            "{}",
            stderr(&o)
        );
    }
}

/// The planar vessel's damping is validated like the SE(3) one: a negative or
/// non-dissipative linear damping is refused before the run, naming the field.
#[test]
fn the_planar_damping_must_dissipate() {
    let s = Scratch::new("planar-damping");
    for damping in [
        "[[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]",
        "[[1.0, 5.0, 0.0], [-5.0, 1.0, 0.0], [0.0, 0.0, -0.5]]",
    ] {
        let o = run(bin()
            .args([
                "--scenario",
                "cybership2-figure-eight",
                "--horizon",
                "1",
                "--set",
            ])
            .arg(format!("model_terms.linear_damping={damping}"))
            .arg("--out")
            .arg(s.join("x")));
        refused(&o, "model_terms.linear_damping");
        assert!(!s.join("x").exists());
    }
    // a coupling that does not dissipate (a skew part) beside a positive diagonal is accepted
    let o = run(bin()
        .args([
            "--scenario",
            "cybership2-figure-eight",
            "--horizon",
            "1",
            "--no-plots",
            "--set",
        ])
        .arg("model_terms.linear_damping=[[1.0, 5.0, 0.0], [-5.0, 1.0, 0.0], [0.0, 0.0, 1.0]]")
        .arg("--out")
        .arg(s.join("y")));
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Waits until the run writing `out` has created its temporary folder beside it (the run is
/// under way), or panics after a minute.
fn wait_for_staging(out: &Path) {
    let parent = out.parent().unwrap();
    let prefix = format!(".{}.tmp-", out.file_name().unwrap().to_str().unwrap());
    let start = std::time::Instant::now();
    while !std::fs::read_dir(parent)
        .unwrap()
        .flatten()
        .any(|e| e.file_name().to_str().unwrap().starts_with(&prefix))
    {
        assert!(start.elapsed().as_secs() < 60, "the run never started");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
}

/// A file or folder put into `--out` while a run is going, whether the folder held a previous
/// run or did not exist yet, and whether the run is a simulation or a sweep, is never deleted:
/// the run exits 2 naming it, the folder keeps it (and the previous results), and the new
/// results are kept beside it.
#[test]
fn entries_added_during_a_run_are_never_deleted() {
    let s = Scratch::new("mid-run");
    let simulation = ["--horizon", "20", "--step", "1e-4", "--no-plots", "--out"];
    let sweep = [
        "sweep",
        "--samples",
        "8",
        "--horizon",
        "30",
        "--no-plots",
        "--out",
    ];
    for (k, (args, previous)) in [
        (&simulation[..], true),
        (&simulation[..], false),
        (&sweep[..], true),
        (&sweep[..], false),
    ]
    .into_iter()
    .enumerate()
    {
        let out = s.join(&format!("out{k}"));
        if previous {
            let o = run(bin().args(args).arg(&out));
            assert!(o.status.success(), "{}", stderr(&o));
        }
        let before = if previous {
            super::cli::snapshot(&out)
        } else {
            Vec::new()
        };
        let child = bin()
            .args(args)
            .arg(&out)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        wait_for_staging(&out);
        std::fs::create_dir_all(out.join("d")).unwrap();
        std::fs::write(out.join("notes.txt"), "mine").unwrap();
        let o = child.wait_with_output().unwrap();
        refused(&o, "changed while the run was going and was not replaced");
        // it names what it found: the new folder (no manifest yet) or one of the entries
        let e = stderr(&o);
        assert!(
            e.contains("notes.txt") || e.contains("/d,") || e.contains("no kirchhoff manifest"),
            "{e}"
        );
        assert_eq!(
            std::fs::read_to_string(out.join("notes.txt")).unwrap(),
            "mine"
        );
        assert!(out.join("d").is_dir());
        std::fs::remove_dir(out.join("d")).unwrap();
        std::fs::remove_file(out.join("notes.txt")).unwrap();
        let after = super::cli::snapshot(&out);
        assert_eq!(after, before, "the previous results changed");
        let kept = s.join(&format!("out{k}.new-{}", o_pid(&o)));
        assert!(kept.join("manifest.json").is_file(), "{}", stderr(&o));
    }
}

/// The process id in a refusal's "the new results ... are in NAME.new-PID".
fn o_pid(o: &std::process::Output) -> String {
    let e = stderr(o);
    let at = e.rfind(".new-").expect("names where the results are");
    e[at + 5..]
        .chars()
        .take_while(char::is_ascii_digit)
        .collect()
}

/// A run killed before it finished leaves its temporary folder `.NAME.tmp-PID`; the next run
/// into the same folder removes such orphans (it holds the lock, so none belongs to a live run)
/// and leaves every other entry, and its own lock file, alone.
#[test]
fn orphaned_temporary_folders_are_removed_by_the_next_run() {
    let s = Scratch::new("orphans");
    for d in [
        ".out.tmp-4000000",
        ".out.tmp-77.old",
        ".out.tmp-x",
        ".other.tmp-5",
    ] {
        std::fs::create_dir(s.join(d)).unwrap();
        std::fs::write(s.join(d).join("trajectory.csv"), "t\n").unwrap();
    }
    let o = run(bin()
        .args(["--horizon", "0.1", "--no-plots", "--out"])
        .arg(s.join("out")));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        super::cli::names(&s.0),
        [".other.tmp-5", ".out.tmp-x", "out"]
    );
}

/// Every file the command reads goes through one bounded reader: a link to `/dev/zero`, a FIFO
/// and an oversized file or line are refused, for a scenario file (TOML or a JSON manifest), a
/// sweep file, and a shard's manifest and table given to `sweep-merge`, without hanging or
/// reading them whole.
#[test]
fn every_input_is_read_within_a_limit() {
    let s = Scratch::new("bounded-inputs");
    let fifo = |p: &Path| {
        assert!(
            std::process::Command::new("mkfifo")
                .arg(p)
                .status()
                .unwrap()
                .success()
        );
    };
    let zero = |p: &Path| std::os::unix::fs::symlink("/dev/zero", p).unwrap();
    // a JSON manifest as a scenario file
    let z = s.join("zero.json");
    zero(&z);
    let f = s.join("fifo.json");
    fifo(&f);
    let big = s.file(
        "big.json",
        &format!("{{\"generator\": \"{}\"}}", "x".repeat(2 << 20)),
    );
    for (p, why) in [
        (&z, "not a regular file"),
        (&f, "not a regular file"),
        (&big, "more than the 1048576 bytes"),
    ] {
        refused(
            &run(bin().arg("--config").arg(p).arg("--out").arg(s.join("x"))),
            why,
        );
    }
    // a shard's manifest and table
    let shard = |k: usize| {
        let d = s.join(&format!("s{k}"));
        let o = run(bin()
            .args([
                "sweep",
                "--samples",
                "4",
                "--horizon",
                "1",
                "--no-plots",
                "--shard",
            ])
            .arg(format!("{k}/2"))
            .arg("--out")
            .arg(&d));
        assert!(o.status.success(), "{}", stderr(&o));
        d
    };
    let (s0, s1) = (shard(0), shard(1));
    let merge = |d: &Path| {
        let start = std::time::Instant::now();
        let o = run(bin()
            .arg("sweep-merge")
            .arg(d)
            .arg(&s1)
            .args(["--no-plots", "--out"])
            .arg(s.join("merged")));
        assert!(start.elapsed().as_secs() < 20, "the merge took too long");
        o
    };
    let line = |n: usize| "1".repeat(n);
    for (file, make, why) in [
        ("manifest.json", 0, "not a regular file"),
        ("manifest.json", 1, "not a regular file"),
        ("manifest.json", 2, "more than the 1048576 bytes"),
        ("sweep.csv", 0, "not a regular file"),
        ("sweep.csv", 1, "not a regular file"),
        ("sweep.csv", 2, "bytes it may have"),
        ("sweep.csv", 3, "bytes it may have"),
    ] {
        let d = s.join(&format!("t-{file}-{make}"));
        std::fs::create_dir_all(&d).unwrap();
        for (name, bytes) in super::cli::snapshot(&s0) {
            std::fs::write(d.join(name), bytes).unwrap();
        }
        let p = d.join(file);
        std::fs::remove_file(&p).unwrap();
        match make {
            0 => zero(&p),
            1 => fifo(&p),
            // far more bytes than the manifest's rows can take (50 MB), in short lines
            2 => std::fs::write(
                &p,
                format!("{}\n", line(100)).repeat(if file == "sweep.csv" {
                    500_000
                } else {
                    20_000
                }),
            )
            .unwrap(),
            // one 300 MB line would be read whole by an unbounded reader; 20 MB shows it
            _ => {
                let header = std::fs::read_to_string(s0.join("sweep.csv")).unwrap();
                let header = header.lines().next().unwrap().to_string();
                std::fs::write(&p, format!("{header}\n{}\n", line(20 << 20))).unwrap();
            }
        }
        refused(&merge(&d), why);
    }
    assert!(merge(&s0).status.success());
}

/// `--help` and `--version` into a device that cannot take them exit 3, as a summary does.
#[test]
fn help_that_cannot_be_printed_is_a_failure() {
    for args in [&["--help"][..], &["--version"], &["sweep", "--help"]] {
        let o = bin()
            .args(args)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(3), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("cannot write to stdout"),
            "{}",
            stderr(&o)
        );
    }
    let o = run(bin().arg("--version"));
    assert!(o.status.success() && super::cli::stdout(&o).starts_with("kirchhoff "));
}

/// An `--out` ending in `.` or `..` names no folder of its own: refused before the run.
#[test]
fn an_out_that_ends_in_a_dot_is_refused_at_the_start() {
    let s = Scratch::new("out-dot");
    for out in ["base/.", "base/..", "base/./", "."] {
        let o = run(bin()
            .args(["--horizon", "0.1", "--no-plots", "--out"])
            .arg(s.join(out)));
        refused(&o, "which names no folder of its own");
        assert!(
            super::cli::stdout(&o).is_empty(),
            "it ran: {}",
            super::cli::stdout(&o)
        );
    }
}

/// A gain error of 1 or more would make some gains negative: refused like the inertia error.
#[test]
fn a_gain_error_of_one_or_more_is_refused() {
    let s = Scratch::new("gain-error");
    for (key, v) in [
        ("gain_error", "1.0"),
        ("gain_error", "2.5"),
        ("inertia_error", "1.0"),
    ] {
        let spec = s.file(&format!("{key}-{v}.toml"), &format!("{key} = {v}\n"));
        let o = run(bin()
            .args(["sweep", "--spec"])
            .arg(&spec)
            .arg("--out")
            .arg(s.join("x")));
        refused(&o, &format!("sweep {key}"));
        refused(&o, "below 1 (the scales stay positive)");
    }
}

/// Messages that name what is wrong: the key and its line in a sweep file, the method a
/// scenario does not take, an empty sweep's replay; and what was accepted silently before: a
/// sweep file of another extension, `--print-spec` with flags of a run, a buoyancy error that
/// makes the plant's buoyancy negative, a JSON key given twice.
#[test]
fn refusals_name_the_key_the_line_and_the_rule() {
    let s = Scratch::new("messages");
    let sweep_with = |name: &str, text: &str, extra: &[&str]| {
        let spec = s.file(name, text);
        run(bin()
            .args(["sweep", "--spec"])
            .arg(&spec)
            .args(extra)
            .arg("--out")
            .arg(s.join("x")))
    };
    let o = sweep_with(
        "t.toml",
        "samples = 2\n[base.ideal.helix]\nradius = \"x\"\n",
        &[],
    );
    refused(
        &o,
        "t.toml: line 3, column 10: `base.ideal.helix.radius`: invalid type",
    );
    let o = sweep_with("h.toml", "samples = 2\nhorizon = \"x\"\n", &[]);
    refused(&o, "line 2, column 11: `horizon`");
    let o = sweep_with("syntax.toml", "samples = 2\nhorizon = \n", &[]);
    refused(&o, "line 2");
    // a table given in part is merged onto the default sweep's
    let spec = s.file(
        "partial.toml",
        "samples = 2\n[base.ideal.helix]\nradius = 3.0\n",
    );
    let o = run(bin().args(["sweep", "--print-spec", "--spec"]).arg(&spec));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(super::cli::stdout(&o).contains("radius = 3.0"));
    assert!(super::cli::stdout(&o).contains("rate = "));
    let o = sweep_with("spec.txt", "samples = 2\n", &[]);
    refused(&o, "a sweep file is TOML and its name ends in .toml");
    for flags in [
        &["--no-plots"][..],
        &["--progress"],
        &["--max-output-mb", "5"],
        &["--replay", "0"],
    ] {
        let o = run(bin().args(["sweep", "--print-spec"]).args(flags));
        refused(&o, "--print-spec prints the sweep and runs nothing");
    }
    let o = run(bin().args(["sweep", "--samples", "0", "--replay", "0"]));
    refused(&o, "--replay 0: the sweep has no samples");
    let o = run(bin().args(["sweep", "--samples", "1", "--replay", "3"]));
    refused(&o, "--replay 3: the sweep has one sample, 0");
    let o = sweep_with("b.toml", "samples = 2\nnet_buoyancy_error = 0.5\n", &[]);
    refused(
        &o,
        "sweep net_buoyancy_error = 0.5 is invalid: it must be at most the base",
    );
    let o = run(bin()
        .args([
            "--scenario",
            "bluerov2-realistic",
            "--method",
            "rkmk45",
            "--out",
        ])
        .arg(s.join("x")));
    refused(
        &o,
        "integrator.method: rkmk45 does not apply to the realistic vehicle",
    );
    assert!(!stderr(&o).contains("NaN"), "{}", stderr(&o));
    let json = s.file(
        "dup.json",
        r#"{"generator": "kirchhoff 1", "generator": "x"}"#,
    );
    let o = run(bin()
        .arg("--config")
        .arg(&json)
        .arg("--out")
        .arg(s.join("x")));
    refused(&o, "the key `generator` is given twice");
    assert!(!s.join("x").exists());
}

/// An initial state or reference too large for f64 is refused as an input (exit 2, nothing
/// written), not blamed on the integrator's step as a run that stopped at t = 0.
#[test]
fn an_initial_state_that_overflows_is_refused_not_blamed_on_the_step() {
    let s = Scratch::new("overflow");
    for (flag, v, why) in [
        (
            "--radius",
            "1e150",
            "the initial state at t = 0 s is not finite in f64",
        ),
        (
            "--initial-momentum",
            "1e154,0,0,0,0,0",
            "the initial state at t = 0 s",
        ),
        (
            "--perturb-position",
            "1e154,0,0",
            "the initial state at t = 0 s",
        ),
        (
            "--radius",
            "1e308",
            "the desired trajectory at t = 0 s is not finite in f64",
        ),
    ] {
        let out = s.join("x");
        let o = run(bin()
            .args([flag, v, "--horizon", "1", "--no-plots", "--out"])
            .arg(&out));
        refused(&o, why);
        assert!(!stderr(&o).contains("--step"), "{}", stderr(&o));
        assert!(!out.exists());
        assert!(super::cli::stdout(&o).is_empty());
    }
}

/// A flag a subcommand does not take is refused by the parser, naming it: `default-config`
/// takes no run limits.
#[test]
fn default_config_takes_no_run_flags() {
    for flag in ["--max-steps", "--out", "--max-output-mb"] {
        let o = run(bin().args(["default-config", flag, "5"]));
        assert_eq!(o.status.code(), Some(2), "{flag}: {}", stderr(&o));
        assert!(
            stderr(&o).contains(&format!("unexpected argument '{flag}' found")),
            "{}",
            stderr(&o)
        );
    }
}
