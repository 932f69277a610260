//! Studies a user can trust with their data, through the binary: output folders that hold
//! anything a run did not write are never replaced, merges check every row they join, every
//! input is honoured or refused, and every failure says what happened, with the exit code that
//! says what is on disk.

use super::cli::{Scratch, bin, names, run, run_with_file_limit, snapshot, stderr, stdout};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A sweep of `samples` short runs into `dir`, with extra flags.
fn sweep(dir: &Path, samples: usize, extra: &[&str]) -> Output {
    run(bin()
        .args(["sweep", "--samples", &samples.to_string(), "--horizon", "1"])
        .args(extra)
        .arg("--out")
        .arg(dir))
}

fn merge(out: &Path, shards: &[&PathBuf], extra: &[&str]) -> Output {
    run(bin()
        .arg("sweep-merge")
        .args(shards)
        .args(extra)
        .arg("--out")
        .arg(out))
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap()
}

/// Refused with exit 2 before anything is written, the message containing `expect`.
pub(crate) fn refused(o: &Output, expect: &str) {
    assert_eq!(o.status.code(), Some(2), "{}", stderr(o));
    assert!(
        stderr(o).contains(expect),
        "stderr {:?} does not mention {expect:?}",
        stderr(o)
    );
}

#[test]
fn a_folder_with_files_a_run_did_not_write_is_never_replaced() {
    let s = Scratch::new("foreign");
    let out = s.join("run");
    assert!(
        run(bin()
            .args(["--horizon", "0.1", "--no-plots", "--out"])
            .arg(&out))
        .status
        .success()
    );
    // a copied manifest does not make a folder of the user's a kirchhoff output
    let thesis = s.join("thesis");
    std::fs::create_dir(&thesis).unwrap();
    std::fs::write(thesis.join("thesis.tex"), "x").unwrap();
    std::fs::copy(out.join("manifest.json"), thesis.join("manifest.json")).unwrap();
    let before = snapshot(&thesis);
    let o = run(bin()
        .arg("--config")
        .arg(thesis.join("manifest.json"))
        .args(["--horizon", "0.1", "--out"])
        .arg(&thesis));
    refused(&o, "thesis.tex");
    assert_eq!(snapshot(&thesis), before);
    // nor does a folder inside an output, or a file added to one
    std::fs::create_dir(out.join("notes")).unwrap();
    let o = run(bin()
        .args(["--horizon", "0.1", "--no-plots", "--out"])
        .arg(&out));
    refused(&o, "notes");
    assert!(out.join("notes").is_dir());
    std::fs::remove_dir(out.join("notes")).unwrap();
    std::fs::write(out.join("extra.csv"), "mine").unwrap();
    let o = run(bin()
        .args(["--horizon", "0.1", "--no-plots", "--out"])
        .arg(&out));
    refused(&o, "extra.csv");
    assert_eq!(read(&out.join("extra.csv")), "mine");
    std::fs::remove_file(out.join("extra.csv")).unwrap();
    // what a run wrote, and only that, is replaced; so is a sweep's output by a sweep
    let o = run(bin().args(["--horizon", "0.1", "--out"]).arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let sw = s.join("sweep");
    assert!(sweep(&sw, 2, &[]).status.success());
    std::fs::write(sw.join("draft.md"), "mine").unwrap();
    refused(&sweep(&sw, 2, &[]), "draft.md");
    assert_eq!(read(&sw.join("draft.md")), "mine");
}

/// Shards 0/3, 1/3 and 2/3 of a six-sample sweep, and the unsharded sweep.
fn shards(s: &Scratch, extra: &[&str]) -> (Vec<PathBuf>, PathBuf) {
    let whole = s.join("whole");
    let o = sweep(&whole, 6, extra);
    assert!(o.status.success(), "{}", stderr(&o));
    let dirs: Vec<PathBuf> = (0..3)
        .map(|k| {
            let d = s.join(&format!("s{k}"));
            let o = sweep(&d, 6, &[extra, &["--shard", &format!("{k}/3")]].concat());
            assert!(o.status.success(), "{}", stderr(&o));
            d
        })
        .collect();
    (dirs, whole)
}

#[test]
fn sweep_merge_checks_every_row_it_joins() {
    let s = Scratch::new("merge-rows");
    let (d, whole) = shards(&s, &[]);
    let merged = s.join("merged");
    let o = merge(&merged, &[&d[0], &d[1], &d[2]], &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        read(&merged.join("sweep.csv")),
        read(&whole.join("sweep.csv"))
    );
    let tamper = |name: &str, edit: &dyn Fn(&str) -> String| -> PathBuf {
        let t = s.join(name);
        std::fs::create_dir(&t).unwrap();
        for f in ["manifest.json", "sweep.csv"] {
            std::fs::copy(d[1].join(f), t.join(f)).unwrap();
        }
        let csv = read(&t.join("sweep.csv"));
        std::fs::write(t.join("sweep.csv"), edit(&csv)).unwrap();
        t
    };
    let lines = |csv: &str| csv.lines().map(str::to_string).collect::<Vec<_>>();
    // shard 0's rows under shard 1's manifest: the indices say so
    let copied = tamper("copied", &|_| read(&d[0].join("sweep.csv")));
    // a row twice (the count kept), rows swapped, a row cut, a row added, a changed header
    let duplicated = tamper("duplicated", &|c| {
        let l = lines(c);
        format!("{}\n{}\n{}\n", l[0], l[1], l[1])
    });
    let swapped = tamper("swapped", &|c| {
        let l = lines(c);
        format!("{}\n{}\n{}\n", l[0], l[2], l[1])
    });
    let cut = tamper("cut", &|c| {
        let l = lines(c);
        format!("{}\n{}\n", l[0], l[1])
    });
    let added = tamper("added", &|c| format!("{c}{}\n", lines(c)[1]));
    let header = tamper("header", &|c| c.replacen("index,", "sample,", 1));
    let outcome_edited = tamper("garbled", &|c| {
        assert!(c.contains(",no,"), "{c}");
        c.replacen(",no,", ",maybe,", 1)
    });
    for (bad, expect) in [
        (&copied, "has index"),
        (&duplicated, "has index"),
        (&swapped, "has index"),
        (&cut, "ends before sample"),
        (&added, "more rows"),
        (&header, "header"),
        (&outcome_edited, "not a sweep row"),
    ] {
        let out = s.join("bad-merge");
        let o = merge(&out, &[&d[0], bad, &d[2]], &[]);
        refused(&o, expect);
        assert!(!out.exists(), "{}", bad.display());
    }
    // the rows of another sweep with the same indices: their variations say so
    let other = s.join("other");
    let o = sweep(&other, 6, &["--shard", "1/3", "--seed", "9"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let foreign = tamper("foreign-rows", &|_| read(&other.join("sweep.csv")));
    refused(
        &merge(&s.join("bad-merge"), &[&d[0], &foreign, &d[2]], &[]),
        "another sweep",
    );
    // a manifest whose row count disagrees with the shard's
    let miscounted = tamper("miscounted", &|c| c.to_string());
    let m = read(&miscounted.join("manifest.json")).replace("\"rows\": 2", "\"rows\": 3");
    std::fs::write(miscounted.join("manifest.json"), m).unwrap();
    refused(
        &merge(&s.join("bad-merge"), &[&d[0], &miscounted, &d[2]], &[]),
        "the manifest says 3 rows",
    );
    // a flag merge would ignore
    refused(
        &merge(
            &s.join("bad-merge"),
            &[&d[0], &d[1], &d[2]],
            &["--horizon", "5"],
        ),
        "unexpected argument '--horizon' found",
    );
}

/// The JSON manifest of a sweep's output.
fn manifest(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&read(&dir.join("manifest.json"))).unwrap()
}

#[test]
fn a_sweep_flies_the_settings_it_is_given() {
    let s = Scratch::new("sweep-settings");
    // --set with --realistic sets the realistic vehicle's base, which the sweep flies
    let real = s.join("real");
    let o = sweep(
        &real,
        1,
        &[
            "--realistic",
            "--set",
            "gains.k_rp=[[7,0,0],[0,7,0],[0,0,7]]",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let m = manifest(&real);
    assert_eq!(m["spec"]["base"]["realistic"]["gains"]["k_rp"][0][0], 7.0);
    assert_eq!(m["spec"]["base"]["ideal"]["gains"]["k_rp"][0][0], 400.0);
    // and differs from the default realistic sweep
    let default = s.join("real-default");
    assert!(sweep(&default, 1, &["--realistic"]).status.success());
    assert_ne!(
        read(&real.join("sweep.csv")),
        read(&default.join("sweep.csv"))
    );
    // a helix scenario file with --realistic is refused, not written into the other base
    let helix = s.file("helix.toml", "[helix]\nradius = 3.0\n");
    let o = sweep(
        &s.join("mixed"),
        1,
        &["--realistic", "--config", helix.to_str().unwrap()],
    );
    refused(&o, "bluerov2-helix scenario");
    // a spec file's base is kept under the flags, which apply on top of it
    let spec = s.file(
        "spec.toml",
        "samples = 2\nhorizon = 1.0\n[base.ideal.helix]\nradius = 3.0\nrate = 0.2\n\
         climb_rate = 0.05\nheading_offset = 1.5707963267948966\n",
    );
    let kept = s.join("kept");
    let o = run(bin()
        .args(["sweep", "--spec"])
        .arg(&spec)
        .args(["--set", "gains.k_xp=[[30,0,0],[0,30,0],[0,0,30]]", "--out"])
        .arg(&kept));
    assert!(o.status.success(), "{}", stderr(&o));
    let m = manifest(&kept);
    assert_eq!(m["spec"]["base"]["ideal"]["helix"]["radius"], 3.0);
    assert_eq!(m["spec"]["base"]["ideal"]["gains"]["k_xp"][1][1], 30.0);
    // a --set of what each sample replaces, a whole table holding it included, is refused
    for set in [
        "integrator={method=\"rkmk4\",step=0.001,horizon=3.0,output_every=10,rtol=1e-7,\
         atol=1e-9,divergence_growth=1000.0,divergence_floor=1.0}",
        "perturbation.position=[0,0,0]",
        "integrator.horizon=3",
    ] {
        refused(&sweep(&s.join("x"), 1, &["--set", set]), "replaces");
    }
    refused(
        &sweep(
            &s.join("x"),
            1,
            &["--realistic", "--set", "sampling.seed=3"],
        ),
        "replaces",
    );
    // ranges a sweep cannot honour
    refused(&sweep(&s.join("x"), 1, &["--max-angle", "10"]), "at most π");
    let short = |args: &[&str]| {
        run(bin()
            .args(["sweep", "--samples", "1"])
            .args(args)
            .arg("--out")
            .arg(s.join("x")))
    };
    refused(&short(&["--horizon", "0.0001"]), "at least one step");
    refused(
        &short(&["--realistic", "--horizon", "0.015"]),
        "whole number",
    );
    // --print-spec runs nothing, so --shard and --out are refused with it
    let o = run(bin().args(["sweep", "--print-spec", "--shard", "0/2"]));
    refused(&o, "--print-spec");
    assert!(stdout(&o).is_empty());
    let o = run(bin()
        .args(["sweep", "--print-spec", "--out"])
        .arg(s.join("x")));
    refused(&o, "--print-spec");
    assert!(!s.join("x").exists());
}

#[test]
fn the_realistic_vehicle_ends_exactly_at_its_horizon_or_refuses_it() {
    let s = Scratch::new("realistic-horizon");
    for h in ["1.005", "0.0049"] {
        let o = run(bin()
            .args(["--scenario", "bluerov2-realistic", "--horizon", h, "--out"])
            .arg(s.join("x")));
        refused(&o, "integrator.horizon");
        assert!(!s.join("x").exists());
    }
    let out = s.join("exact");
    let o = run(bin()
        .args([
            "--scenario",
            "bluerov2-realistic",
            "--horizon",
            "0.7",
            "--no-plots",
            "--out",
        ])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let times = super::cli::csv_times(&out);
    assert_eq!(*times.last().unwrap(), 0.7);
    assert!(stdout(&o).contains("0.7 s simulated"), "{}", stdout(&o));
}

#[test]
fn every_scenario_stops_when_it_diverges() {
    let s = Scratch::new("realistic-diverge");
    let out = s.join("out");
    // thrusters of 0.01 N cannot hold the vehicle on the helix: L_E grows past twice its start
    let o = run(bin()
        .args([
            "--scenario",
            "bluerov2-realistic",
            "--horizon",
            "30",
            "--no-plots",
            "--set",
            "thrusters.max_forward=0.01",
            "--set",
            "thrusters.max_reverse=0.01",
            "--set",
            "integrator.divergence_growth=2",
            "--out",
        ])
        .arg(&out));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("diverged"), "{}", stderr(&o));
    assert!(read(&out.join("manifest.json")).contains("incomplete"));
}

#[test]
fn scenario_and_sweep_files_are_read_within_their_limit() {
    let s = Scratch::new("special-files");
    let zero = s.join("zero.toml");
    std::os::unix::fs::symlink("/dev/zero", &zero).unwrap();
    let fifo = s.join("fifo.toml");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let large = s.file("large.toml", &"# padding\n".repeat(110_000));
    for f in [&zero, &fifo] {
        refused(
            &run(bin().arg("--config").arg(f).arg("--out").arg(s.join("x"))),
            "not a regular file",
        );
        refused(
            &run(bin()
                .args(["sweep", "--spec"])
                .arg(f)
                .arg("--out")
                .arg(s.join("x"))),
            "not a regular file",
        );
    }
    refused(
        &run(bin()
            .arg("--config")
            .arg(&large)
            .arg("--out")
            .arg(s.join("x"))),
        "more than the 1048576 bytes",
    );
    refused(
        &run(bin()
            .args(["sweep", "--spec"])
            .arg(&large)
            .arg("--out")
            .arg(s.join("x"))),
        "more than the 1048576 bytes",
    );
    assert!(!s.join("x").exists());
}

/// Peak resident memory (KiB) of a command, from GNU time.
fn peak_kib(args: &[&str], out: &Path) -> u64 {
    let o = Command::new("/usr/bin/time")
        .args(["-f", "peak %M"])
        .arg(env!("CARGO_BIN_EXE_kirchhoff"))
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    e.lines()
        .find_map(|l| l.strip_prefix("peak "))
        .unwrap()
        .trim()
        .parse()
        .unwrap()
}

#[test]
fn sweeps_stream_their_rows_with_memory_flat_in_the_samples() {
    let s = Scratch::new("sweep-memory");
    let short = |n: usize| {
        vec![
            "sweep".to_string(),
            "--samples".into(),
            n.to_string(),
            "--horizon".into(),
            "0.002".into(),
        ]
    };
    fn args(v: &[String]) -> Vec<&str> {
        v.iter().map(String::as_str).collect()
    }
    let small = peak_kib(&args(&short(500)), &s.join("small"));
    let large = peak_kib(&args(&short(50_000)), &s.join("large"));
    // 50,000 rows are about 40 MB of CSV: kept in memory they would show
    assert!(
        large < small + 8 * 1024,
        "peak {large} KiB for 50,000 samples against {small} KiB for 500"
    );
    let csv = read(&s.join("large").join("sweep.csv"));
    assert_eq!(csv.lines().count(), 50_001);
    // the first rows are those of the small sweep, byte for byte
    let small_csv = read(&s.join("small").join("sweep.csv"));
    assert!(csv.starts_with(&small_csv));
    // a sweep too large to write is refused before it starts, leaving nothing behind
    let o = run(bin()
        .args(["sweep", "--samples", "1000000000", "--out"])
        .arg(s.join("huge")));
    refused(&o, "--max-output-mb");
    assert!(!names(&s.0).iter().any(|n| n.contains("huge")));
}

#[test]
fn a_file_size_limit_is_a_failed_write() {
    let s = Scratch::new("xfsz");
    let out = s.join("out");
    let o = run(bin()
        .args(["--horizon", "0.5", "--no-plots", "--out"])
        .arg(&out));
    assert!(o.status.success());
    let before = snapshot(&out);
    // without the test's own `trap '' XFSZ`: the run handles the signal itself
    let o = Command::new("bash")
        .arg("-c")
        .arg("ulimit -f 100; exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_kirchhoff"))
        .args(["--horizon", "5", "--no-plots", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(3), "{:?} {}", o.status, stderr(&o));
    assert!(stderr(&o).contains("trajectory.csv"), "{}", stderr(&o));
    assert_eq!(snapshot(&out), before);
    assert_eq!(names(&s.0), ["out"]);
    // and a sweep's table
    let o = run_with_file_limit(
        4,
        &["sweep", "--samples", "40", "--horizon", "0.01"],
        &s.join("sw"),
    );
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(!s.join("sw").exists());
}

#[test]
fn limits_and_exit_codes_say_what_is_on_disk() {
    let s = Scratch::new("limits");
    for flag in ["--max-output-mb", "--max-steps"] {
        for v in ["nan", "inf", "-1"] {
            refused(
                &run(bin()
                    .args(["--horizon", "0.1", &format!("{flag}={v}"), "--out"])
                    .arg(s.join("x"))),
                flag,
            );
        }
    }
    assert!(!s.join("x").exists());
    // a diverging run whose summary cannot be printed: exit 3, and the folder is untouched
    let out = s.join("out");
    assert!(
        run(bin()
            .args(["--horizon", "0.1", "--no-plots", "--out"])
            .arg(&out))
        .status
        .success()
    );
    let before = snapshot(&out);
    let full = std::fs::File::options()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = bin()
        .args(["--horizon", "3", "--step", "0.05", "--no-plots", "--out"])
        .arg(&out)
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("stopped early"), "{}", stderr(&o));
    assert_eq!(snapshot(&out), before);
}

#[test]
fn stop_reasons_say_what_happened() {
    let s = Scratch::new("reasons");
    // a tolerance f64 cannot meet: the error control gives up, the state is finite
    let o = run(bin()
        .args([
            "--horizon",
            "1",
            "--method",
            "rkmk45",
            "--atol",
            "1e-300",
            "--no-plots",
            "--out",
        ])
        .arg(s.join("atol")));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(!e.contains("not finite"), "{e}");
    assert!(e.contains("tolerances"), "{e}");
    assert!(!e.contains("--method rkmk45"), "{e}");
    // an input too large for f64 is blamed on the input, not the integrator
    let o = run(bin()
        .args([
            "--horizon",
            "1",
            "--set",
            "helix.radius=1e308",
            "--no-plots",
            "--out",
        ])
        .arg(s.join("radius")));
    refused(&o, "the desired trajectory at t = 0 s is not finite in f64");
    let e = stderr(&o);
    assert!(!e.contains("the integrator did"), "{e}");
    // an integrator that diverges on the ideal plant: the advice fits the method
    let o = run(bin()
        .args(["--horizon", "3", "--step", "0.05", "--no-plots", "--out"])
        .arg(s.join("step")));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("a smaller --step"), "{}", stderr(&o));
}

#[test]
fn inputs_are_honoured_or_refused() {
    let s = Scratch::new("inputs");
    let x = s.join("x");
    let sim = |args: &[&str]| {
        run(bin()
            .args(["--horizon", "0.1", "--no-plots"])
            .args(args)
            .arg("--out")
            .arg(&x))
    };
    refused(
        &sim(&["--set", "helix.radius=3\nhelix.rate=1"]),
        "more than one TOML value",
    );
    refused(&sim(&["--set", "integrator.rtol=1e-3"]), "rkmk45");
    refused(
        &run(bin()
            .args([
                "--scenario",
                "bluerov2-realistic",
                "--horizon",
                "0.1",
                "--set",
                "allocation.method=\"pseudo-inverse\"",
                "--set",
                "allocation.torque_weight=-5",
                "--out",
            ])
            .arg(&x)),
        "allocation.torque_weight = -5",
    );
    refused(
        &run(bin().args(["scenarios", "--horizon", "3"])),
        "unexpected argument '--horizon' found",
    );
    assert!(!x.exists());
}

#[test]
fn messages_name_the_field_and_the_value() {
    let s = Scratch::new("messages");
    let x = s.join("x");
    let realistic = |set: &str| {
        run(bin()
            .args([
                "--scenario",
                "bluerov2-realistic",
                "--horizon",
                "0.1",
                "--set",
                set,
                "--out",
            ])
            .arg(&x))
    };
    let o = realistic("sampling.delay=65");
    refused(&o, "sampling.delay = 65");
    assert!(!stderr(&o).contains("NaN"), "{}", stderr(&o));
    // a thruster far beyond f64's reach, from the default scenario file edited
    let o = run(bin().args(["default-config", "--scenario", "bluerov2-realistic"]));
    let mut t: toml::Table = toml::from_str(&stdout(&o)).unwrap();
    t["thrusters"]["layout"][0]["position"] = toml::Value::try_from([1e300, 0.0, 0.0]).unwrap();
    let far = s.file("far.toml", &toml::to_string(&t).unwrap());
    let o = run(bin()
        .args(["--horizon", "0.1", "--config"])
        .arg(&far)
        .arg("--out")
        .arg(&x));
    refused(&o, "thrusters.layout[0].position = 1e300");
    refused(
        &run(bin()
            .args(["--output-every", "18446744073709551615", "--out"])
            .arg(&x)),
        "--output-every 18446744073709551615",
    );
    let o = run(bin().args(["--horizon", "1e-300", "--out"]).arg(&x));
    refused(&o, "horizon = 1e-300");
    assert!(stderr(&o).len() < 200, "{}", stderr(&o));
    // the last sample lands exactly on the horizon (0.7 / 0.001 steps is 700.0000000000001)
    for method in ["rkmk4", "rkmk45"] {
        let out = s.join(method);
        let o = run(bin()
            .args([
                "--horizon",
                "0.7",
                "--method",
                method,
                "--no-plots",
                "--out",
            ])
            .arg(&out));
        assert!(o.status.success(), "{}", stderr(&o));
        assert_eq!(
            *super::cli::csv_times(&out).last().unwrap(),
            0.7,
            "{method}"
        );
    }
    assert!(!x.exists());
}

/// A random sweep setting: a spec file (its fields valid, out of range, of the wrong type or
/// unknown), flags, a shard count, which shard folders are handed to the merge and how one of
/// them is tampered with.
#[derive(Clone, Debug)]
struct Case {
    spec: Vec<(&'static str, String)>,
    flags: Vec<&'static str>,
    shards: usize,
    /// Indices into the shard folders; an index past the last is a shard of another sweep.
    given: Vec<usize>,
    tamper: Option<(usize, u8)>,
}

fn case() -> impl proptest::strategy::Strategy<Value = Case> {
    use proptest::prelude::*;
    let field = prop_oneof![
        3 => (1usize..7).prop_map(|n| ("samples", n.to_string())),
        3 => (0u64..4).prop_map(|n| ("seed", n.to_string())),
        3 => prop_oneof![Just("1.0"), Just("3.0")].prop_map(|v| ("max_angle", v.to_string())),
        2 => Just(("max_position", "0.2".to_string())),
        2 => Just(("inertia_error", "0.1".to_string())),
        2 => prop_oneof![Just("0.3"), Just("0.5")].prop_map(|v| ("horizon", v.to_string())),
        2 => prop_oneof![Just("\"rkmk4\""), Just("\"rkmk45\"")]
            .prop_map(|v| ("method", v.to_string())),
        // refused: out of range, of the wrong type, unknown
        1 => prop_oneof![
            Just(("max_angle", "4.0".to_string())),
            Just(("max_position", "-0.5".to_string())),
            Just(("inertia_error", "1.5".to_string())),
            Just(("horizon", "\"long\"".to_string())),
            Just(("method", "\"euler\"".to_string())),
            Just(("unknown_field", "1".to_string())),
        ],
    ];
    let flag = prop_oneof![
        3 => prop_oneof![
            Just("--samples=4"),
            Just("--seed=2"),
            Just("--max-angle=2"),
            Just("--horizon=0.4"),
            Just("--set=gains.k_xp=[[30,0,0],[0,30,0],[0,0,30]]"),
        ],
        // refused
        1 => prop_oneof![
            Just("--max-angle=7"),
            Just("--set=perturbation.position=[0,0,0]"),
            Just("--set=helix.radius=-"),
            Just("--step=0.01"),
            Just("--scenario=cybership2-figure-eight"),
        ],
    ];
    let given = prop_oneof![
        // every shard, in some order
        2 => Just(Vec::new()),
        1 => proptest::collection::vec(0usize..5, 1..5),
    ];
    (
        proptest::collection::vec(field, 0..4),
        proptest::collection::vec(flag, 0..3),
        1usize..4,
        given,
        proptest::option::weighted(0.3, (0usize..4, 0u8..4)),
        any::<bool>(),
    )
        .prop_map(|(spec, flags, shards, given, tamper, reverse)| Case {
            spec,
            flags,
            shards,
            given: if given.is_empty() {
                let mut all: Vec<usize> = (0..shards).collect();
                if reverse {
                    all.reverse();
                }
                all
            } else {
                given
            },
            tamper,
        })
}

/// Runs `kirchhoff` with args; a panic or a signal fails the property.
fn kirchhoff(args: &[String]) -> Output {
    let o = run(bin().args(args));
    assert!(
        matches!(o.status.code(), Some(0..=4)),
        "{args:?}: {:?} {}",
        o.status,
        stderr(&o)
    );
    o
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig {
        cases: std::env::var("KIRCHHOFF_SWEEP_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(24),
        ..proptest::prelude::ProptestConfig::default()
    })]
    /// Whatever spec file, flags and shard folders are given, `sweep` and `sweep-merge` never
    /// panic, and a merge that exits 0 wrote exactly the unsharded sweep's table.
    #[test]
    fn sweeps_and_merges_exit_0_only_with_the_unsharded_result(c in case()) {
        let s = Scratch::new("prop");
        // later fields replace earlier ones (a key twice is not TOML)
        let mut fields = std::collections::BTreeMap::from([
            ("horizon", "0.3".to_string()),
            ("samples", "3".to_string()),
        ]);
        fields.extend(c.spec.iter().cloned());
        let spec: String = fields.iter().map(|(k, v)| format!("{k} = {v}\n")).collect();
        let file = s.file("spec.toml", &spec);
        let base: Vec<String> = ["sweep", "--spec", file.to_str().unwrap()]
            .iter()
            .map(|x| x.to_string())
            .chain(c.flags.iter().map(|f| f.to_string()))
            .collect();
        let with = |extra: &[String]| [base.clone(), extra.to_vec()].concat();
        let whole = s.join("whole");
        let o = kirchhoff(&with(&["--out".into(), whole.display().to_string()]));
        let unsharded = o.status.success().then(|| read(&whole.join("sweep.csv")));
        let mut dirs = Vec::new();
        for k in 0..c.shards {
            let d = s.join(&format!("s{k}"));
            let o = kirchhoff(&with(&[
                format!("--shard={k}/{}", c.shards),
                "--out".into(),
                d.display().to_string(),
            ]));
            if o.status.success() {
                dirs.push(d);
            }
        }
        // a shard of another sweep (another seed)
        let foreign = s.join("foreign");
        let o = kirchhoff(&with(&[
            "--seed=99".into(),
            format!("--shard=0/{}", c.shards),
            "--out".into(),
            foreign.display().to_string(),
        ]));
        // the foreign sweep whole: what a merge of its shards alone must equal
        let foreign_whole = s.join("foreign-whole");
        let fw = kirchhoff(&with(&[
            "--seed=99".into(),
            "--out".into(),
            foreign_whole.display().to_string(),
        ]));
        let foreign_unsharded = fw.status.success().then(|| read(&foreign_whole.join("sweep.csv")));
        let mut given: Vec<PathBuf> = c
            .given
            .iter()
            .filter_map(|&i| if i < dirs.len() { Some(dirs[i].clone()) } else if o.status.success() { Some(foreign.clone()) } else { None })
            .collect();
        if given.is_empty() {
            given = dirs.clone();
        }
        // the shards of one sweep: the foreign one's alone, or else this one's (a tampered copy
        // stands for the shard it copies)
        let all_foreign = given.iter().all(|d| *d == foreign);
        if let Some((which, how)) = c.tamper
            && let Some(d) = given.get(which % given.len().max(1)).cloned()
        {
            {
                let t = s.join(&format!("tampered{which}"));
                std::fs::create_dir_all(&t).unwrap();
                for f in ["manifest.json", "sweep.csv"] {
                    let _ = std::fs::copy(d.join(f), t.join(f));
                }
                if let Ok(csv) = std::fs::read_to_string(t.join("sweep.csv")) {
                    let mut l: Vec<&str> = csv.lines().collect();
                    match how {
                        0 if l.len() > 1 => { l.push(l[1]); }
                        1 if l.len() > 2 => l.swap(1, 2),
                        2 if l.len() > 1 => { l.pop(); }
                        _ => {}
                    }
                    std::fs::write(t.join("sweep.csv"), l.join("\n") + "\n").unwrap();
                }
                let k = which % given.len();
                given[k] = t;
            }
        }
        let merged = s.join("merged");
        let mut args = vec!["sweep-merge".to_string()];
        args.extend(given.iter().map(|d| d.display().to_string()));
        args.extend(["--out".to_string(), merged.display().to_string()]);
        let o = kirchhoff(&args);
        if o.status.success() {
            let u = if all_foreign { foreign_unsharded.as_ref() } else { unsharded.as_ref() };
            proptest::prop_assert!(u.is_some(), "merged a sweep that cannot run unsharded: {c:?}");
            proptest::prop_assert_eq!(&read(&merged.join("sweep.csv")), u.unwrap(), "{:?}", c);
        } else {
            proptest::prop_assert!(!merged.exists(), "a refused merge wrote {}", merged.display());
        }
    }
}
