//! The `kirchhoff` binary: outputs of a short run, and every error path exits non-zero and
//! writes nothing.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_kirchhoff"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("kirchhoff-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn fails_without_writing(args: &[&str], config: Option<(&str, &str)>, expect: &str) {
    let out = scratch(&args.join("_").replace(['/', '.', ','], "-"));
    let mut cmd = bin();
    cmd.args(["simulate", "--out"]).arg(&out).args(args);
    let cfg_path;
    if let Some((ext, text)) = config {
        cfg_path = std::env::temp_dir().join(format!(
            "kirchhoff-cli-{}-{}.{ext}",
            std::process::id(),
            expect.replace(" ", "-")
        ));
        std::fs::write(&cfg_path, text).unwrap();
        cmd.arg("--config").arg(&cfg_path);
    }
    let o = cmd.output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{args:?} should fail");
    assert!(
        stderr.contains(expect),
        "{args:?}: stderr {stderr:?} does not mention {expect:?}"
    );
    assert!(
        !Path::new(&out).exists(),
        "{args:?} wrote {}",
        out.display()
    );
}

#[test]
fn bad_configurations_fail_cleanly() {
    fails_without_writing(&["--step", "0"], None, "step");
    fails_without_writing(&["--step", "-0.001"], None, "step");
    fails_without_writing(&["--horizon", "nan"], None, "horizon");
    fails_without_writing(&["--k-rp", "1,1,-2"], None, "K^R_p");
    fails_without_writing(&["--k-xd", "1,0,1"], None, "K^x_d");
    fails_without_writing(&["--k-rd", "1,2"], None, "3 numbers");
    fails_without_writing(&["--m", "17,24.2,-26"], None, "positive definite");
    fails_without_writing(&["--d", "0,-5,0,5,0,0,0,0,0"], None, "positive definite");
    fails_without_writing(
        &[],
        Some(("toml", "[helix]\nradius = 2.0\nspeed = 3.0\n")),
        "unknown field",
    );
    fails_without_writing(&[], Some(("toml", "[integrator]\nstep = -1.0\n")), "step");
    fails_without_writing(&[], Some(("toml", "not toml at all [[[")), "kirchhoff-cli");
}

#[test]
fn a_short_run_writes_every_output_and_repeats_from_its_manifest() {
    let out = scratch("short");
    let o = bin()
        .args(["--horizon", "0.5", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    for word in [
        "final position error",
        "orders of magnitude",
        "non-increasing",
        "peak",
        "wall time",
    ] {
        assert!(stdout.contains(word), "summary lacks {word:?}: {stdout}");
    }
    for f in [
        "trajectory.csv",
        "manifest.json",
        "lyapunov.png",
        "trajectory3d.png",
        "momenta.png",
        "inputs.png",
        "lyapunov.svg",
    ] {
        let m = std::fs::metadata(out.join(f)).unwrap_or_else(|_| panic!("{f} missing"));
        assert!(m.len() > 100, "{f} is empty");
    }
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), 1 + 9 + 3 + 3 + 3 + 9 + 3 + 3 + 3 + 3 + 3 + 1);
    assert_eq!(&header[..3], ["t", "R11", "R12"]);
    assert_eq!(header[10], "x1");
    assert_eq!(header[header.len() - 1], "L");
    assert_eq!(lines.count(), 51); // t = 0, 0.01, ..., 0.5
    // the manifest repeats the run exactly
    let again = scratch("again");
    let o = bin()
        .arg("simulate")
        .arg("--config")
        .arg(out.join("manifest.json"))
        .arg("--no-plots")
        .arg("--out")
        .arg(&again)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        std::fs::read_to_string(again.join("trajectory.csv")).unwrap(),
        csv
    );
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&again);
}

#[test]
fn default_config_round_trips() {
    let o = bin().arg("default-config").output().unwrap();
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("[gains]") && text.contains("k_rp"));
    let cfg =
        std::env::temp_dir().join(format!("kirchhoff-cli-{}-default.toml", std::process::id()));
    std::fs::write(&cfg, &text).unwrap();
    let out = scratch("default-config");
    let o = bin()
        .args(["simulate", "--horizon", "0.05", "--no-plots", "--config"])
        .arg(&cfg)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let _ = std::fs::remove_dir_all(&out);
}

/// `--method rkmk45` writes the same sample times as the fixed step, records the method and its
/// tolerances in the manifest, and the manifest replays the run exactly.
#[test]
fn error_controlled_run_and_replay() {
    let out = scratch("rkmk45");
    let o = bin()
        .args([
            "simulate",
            "--method",
            "rkmk45",
            "--rtol",
            "1e-8",
            "--horizon",
            "0.5",
        ])
        .args(["--no-plots", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let times: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(times.len(), 51);
    assert_eq!(times[50].parse::<f64>().unwrap(), 0.5);
    let manifest = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(
        manifest.contains("\"rkmk45\"") && manifest.contains("1e-8"),
        "{manifest}"
    );
    let again = scratch("rkmk45-again");
    let o = bin()
        .arg("simulate")
        .arg("--config")
        .arg(out.join("manifest.json"))
        .args(["--no-plots", "--out"])
        .arg(&again)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        std::fs::read_to_string(again.join("trajectory.csv")).unwrap(),
        csv
    );
    // impossible tolerances are a clear error, not a panic
    let o = bin()
        .args([
            "simulate",
            "--method",
            "rkmk45",
            "--rtol",
            "0",
            "--horizon",
            "0.1",
        ])
        .args(["--no-plots", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("rtol"));
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&again);
}
