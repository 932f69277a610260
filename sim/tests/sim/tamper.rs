//! Properties of the output folders and of `sweep-merge` under random interference: entries
//! added while a run is going are never lost, and a merge exits 0 only with the unsharded
//! sweep's table, whatever was tampered with and whichever `--out` is chosen.

use super::cli::{Scratch, bin, run, snapshot, stderr};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use std::path::{Path, PathBuf};

/// Every file under a folder (recursively) with its bytes, and every folder, by relative path.
fn tree(dir: &Path) -> Vec<(String, Option<Vec<u8>>)> {
    fn walk(root: &Path, at: &Path, out: &mut Vec<(String, Option<Vec<u8>>)>) {
        let Ok(entries) = std::fs::read_dir(at) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            let rel = p.strip_prefix(root).unwrap().display().to_string();
            if p.is_dir() {
                out.push((rel, None));
                walk(root, &p, out);
            } else {
                out.push((rel, Some(std::fs::read(&p).unwrap())));
            }
        }
    }
    let mut v = Vec::new();
    walk(dir, dir, &mut v);
    v.sort();
    v
}

/// What a user puts into the output folder: a file, a folder, or a file in a folder.
#[derive(Clone, Debug)]
enum Entry {
    File(String),
    Folder(String),
    Nested(String),
}

fn entry() -> impl Strategy<Value = Entry> {
    let name = "[a-z]{1,6}(\\.txt)?";
    prop_oneof![
        name.prop_map(Entry::File),
        name.prop_map(Entry::Folder),
        name.prop_map(Entry::Nested),
        // the names a run writes: a user's file of that name is still theirs
        Just(Entry::File("trajectory.csv".into())),
        Just(Entry::File("sweep.csv".into())),
    ]
}

fn add(out: &Path, e: &Entry) -> PathBuf {
    std::fs::create_dir_all(out).unwrap();
    match e {
        Entry::File(n) => {
            let p = out.join(format!("user-{n}"));
            std::fs::write(&p, "mine").unwrap();
            p
        }
        Entry::Folder(n) => {
            let p = out.join(format!("dir-{n}"));
            std::fs::create_dir_all(&p).unwrap();
            p
        }
        Entry::Nested(n) => {
            let d = out.join(format!("nest-{n}"));
            std::fs::create_dir_all(&d).unwrap();
            std::fs::write(d.join("notes"), "mine").unwrap();
            d
        }
    }
}

/// Random entries added at a random moment of a run (before it starts writing, while it runs,
/// or after it ends), into a folder that held a previous run or did not exist: every entry is
/// there afterwards with its contents, and the run either replaced nothing (exit 2) or finished
/// before the entries came (exit 0).
#[test]
fn a_foreign_entry_is_never_lost() {
    let s = Scratch::new("prop-foreign");
    let mut runner = TestRunner::new(Config {
        cases: 12,
        failure_persistence: None,
        ..Config::default()
    });
    let case = std::cell::Cell::new(0usize);
    runner
        .run(
            &(
                proptest::collection::vec(entry(), 1..4),
                0u64..300,
                any::<bool>(),
                any::<bool>(),
            ),
            |(entries, delay_ms, previous, sweep)| {
                let k = case.get();
                case.set(k + 1);
                let out = s.join(&format!("out{k}"));
                let args: &[&str] = if sweep {
                    &[
                        "sweep",
                        "--samples",
                        "16",
                        "--horizon",
                        "30",
                        "--no-plots",
                        "--out",
                    ]
                } else {
                    &["--horizon", "30", "--step", "1e-4", "--no-plots", "--out"]
                };
                if previous {
                    let o = run(bin().args(args).arg(&out));
                    prop_assert!(o.status.success(), "{}", stderr(&o));
                }
                let child = bin()
                    .args(args)
                    .arg(&out)
                    .stdout(std::process::Stdio::null())
                    .stderr(std::process::Stdio::piped())
                    .spawn()
                    .unwrap();
                std::thread::sleep(std::time::Duration::from_millis(delay_ms));
                let added: Vec<PathBuf> = entries.iter().map(|e| add(&out, e)).collect();
                let expected: Vec<_> = tree(&out)
                    .into_iter()
                    .filter(|(n, _)| added.iter().any(|a| out.join(n).starts_with(a)))
                    .collect();
                let o = child.wait_with_output().unwrap();
                prop_assert!(matches!(o.status.code(), Some(0 | 2)), "{}", stderr(&o));
                if o.status.code() == Some(2) {
                    prop_assert!(
                        stderr(&o).contains("refusing to replace")
                            || stderr(&o).contains("was not replaced"),
                        "{}",
                        stderr(&o)
                    );
                }
                let after = tree(&out);
                for e in &expected {
                    prop_assert!(after.contains(e), "{} was lost: {}", e.0, stderr(&o));
                }
                Ok(())
            },
        )
        .unwrap();
}

/// One way to tamper with a set of shards.
#[derive(Clone, Debug)]
enum Tamper {
    None,
    /// A `yes` and `no` swapped in an outcome column of one row.
    FlipOutcome {
        shard: usize,
        row: usize,
    },
    /// One digit of a number in a row's outcome columns changed.
    Digit {
        shard: usize,
        row: usize,
        at: usize,
    },
    /// The shard's table replaced by the same shard of a sweep with another horizon.
    OtherHorizonTable {
        shard: usize,
    },
    /// The horizon edited in one manifest, or in all.
    ManifestHorizon {
        all: bool,
    },
    /// A count in a manifest's statistics edited.
    ManifestCount {
        shard: usize,
    },
}

fn tamper() -> impl Strategy<Value = Tamper> {
    prop_oneof![
        Just(Tamper::None),
        (0..3usize, 0..2usize).prop_map(|(shard, row)| Tamper::FlipOutcome { shard, row }),
        (0..3usize, 0..2usize, any::<usize>()).prop_map(|(shard, row, at)| Tamper::Digit {
            shard,
            row,
            at
        }),
        (0..3usize).prop_map(|shard| Tamper::OtherHorizonTable { shard }),
        any::<bool>().prop_map(|all| Tamper::ManifestHorizon { all }),
        (0..3usize).prop_map(|shard| Tamper::ManifestCount { shard }),
    ]
}

/// Where the merge is asked to write.
#[derive(Clone, Debug)]
enum Out {
    Fresh,
    Shard(usize),
    InsideShard(usize),
    Parent,
}

fn out() -> impl Strategy<Value = Out> {
    prop_oneof![
        3 => Just(Out::Fresh),
        1 => (0..3usize).prop_map(Out::Shard),
        1 => (0..3usize).prop_map(Out::InsideShard),
        1 => Just(Out::Parent),
    ]
}

fn sweep(args: &[&str], out: &Path) {
    let o = run(bin()
        .args(["sweep", "--samples", "6", "--no-plots"])
        .args(args)
        .arg("--out")
        .arg(out));
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Index of the first byte of the outcome columns in a row (after the variation's columns).
fn outcomes_start(line: &str) -> usize {
    let converged = kirchhoff_sim::sweep::SweepRow::header()
        .split(',')
        .position(|c| c == "converged")
        .unwrap();
    line.match_indices(',').nth(converged - 1).unwrap().0 + 1
}

fn apply(t: &Tamper, shards: &[PathBuf], other: &[PathBuf]) -> bool {
    let edit_row = |shard: usize, row: usize, f: &dyn Fn(&str) -> Option<String>| -> bool {
        let p = shards[shard].join("sweep.csv");
        let text = std::fs::read_to_string(&p).unwrap();
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        let Some(new) = f(&lines[row + 1]) else {
            return false;
        };
        lines[row + 1] = new;
        std::fs::write(&p, lines.join("\n") + "\n").unwrap();
        true
    };
    let edit_manifest = |shard: usize, f: &dyn Fn(&mut serde_json::Value)| {
        let p = shards[shard].join("manifest.json");
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
        f(&mut v);
        std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    };
    match *t {
        Tamper::None => false,
        Tamper::FlipOutcome { shard, row } => edit_row(shard, row, &|l| {
            let (head, tail) = l.split_at(outcomes_start(l));
            let swapped = if tail.contains(",no,") || tail.starts_with("no,") {
                tail.replacen("no,", "yes,", 1)
            } else {
                tail.replacen("yes,", "no,", 1)
            };
            (swapped != tail).then(|| format!("{head}{swapped}"))
        }),
        Tamper::Digit { shard, row, at } => edit_row(shard, row, &|l| {
            let start = outcomes_start(l);
            let digits: Vec<usize> = l[start..]
                .char_indices()
                .filter(|(_, c)| c.is_ascii_digit())
                .map(|(i, _)| start + i)
                .collect();
            let i = *digits.get(at % digits.len().max(1))?;
            let mut b = l.as_bytes().to_vec();
            b[i] = if b[i] == b'7' { b'3' } else { b'7' };
            Some(String::from_utf8(b).unwrap())
        }),
        Tamper::OtherHorizonTable { shard } => {
            let (from, to) = (
                other[shard].join("sweep.csv"),
                shards[shard].join("sweep.csv"),
            );
            // same samples, same variations: only the outcome columns differ
            assert_ne!(std::fs::read(&from).unwrap(), std::fs::read(&to).unwrap());
            std::fs::copy(from, to).unwrap();
            true
        }
        Tamper::ManifestHorizon { all } => {
            for k in 0..if all { 3 } else { 1 } {
                edit_manifest(k, &|v| v["spec"]["horizon"] = serde_json::json!(3.5));
            }
            true
        }
        Tamper::ManifestCount { shard } => {
            edit_manifest(shard, &|v| {
                let c = v["statistics"]["converged"].as_u64().unwrap();
                v["statistics"]["converged"] = serde_json::json!(c + 1);
            });
            true
        }
    }
}

/// Random tamperings of a set of three shards (outcome columns, tables of another sweep,
/// manifests) and random `--out` choices among the inputs: a merge that exits 0 wrote exactly
/// the unsharded sweep's `sweep.csv` and left every shard as it was; anything tampered with, or
/// an `--out` among the inputs, is refused.
#[test]
fn a_merge_exits_0_only_with_the_unsharded_result() {
    let s = Scratch::new("prop-merge");
    let whole = s.join("whole");
    sweep(&["--horizon", "2"], &whole);
    let expected = std::fs::read(whole.join("sweep.csv")).unwrap();
    let pristine: Vec<PathBuf> = (0..3)
        .map(|k| {
            let d = s.join(&format!("pristine/s{k}"));
            sweep(&["--horizon", "2", "--shard", &format!("{k}/3")], &d);
            d
        })
        .collect();
    let other: Vec<PathBuf> = (0..3)
        .map(|k| {
            let d = s.join(&format!("other/s{k}"));
            sweep(&["--horizon", "3", "--shard", &format!("{k}/3")], &d);
            d
        })
        .collect();
    let case = std::cell::Cell::new(0usize);
    let check = |(t, o): (Tamper, Out)| -> Result<(), TestCaseError> {
        let k = case.get();
        case.set(k + 1);
        let set = s.join(&format!("case{k}"));
        let shards: Vec<PathBuf> = (0..3).map(|i| set.join(format!("s{i}"))).collect();
        for (from, to) in pristine.iter().zip(&shards) {
            std::fs::create_dir_all(to).unwrap();
            for (name, bytes) in snapshot(from) {
                std::fs::write(to.join(name), bytes).unwrap();
            }
        }
        let tampered = apply(&t, &shards, &other);
        let target = match o {
            Out::Fresh => set.join("merged"),
            Out::Shard(i) => shards[i].clone(),
            Out::InsideShard(i) => shards[i].join("merged"),
            Out::Parent => set.clone(),
        };
        let inputs: Vec<_> = shards.iter().map(|d| tree(d)).collect();
        let r = run(bin()
            .arg("sweep-merge")
            .args(&shards)
            .args(["--no-plots", "--out"])
            .arg(&target));
        let after: Vec<_> = shards.iter().map(|d| tree(d)).collect();
        prop_assert_eq!(&after, &inputs, "a shard changed: {}", stderr(&r));
        if r.status.success() {
            prop_assert!(!tampered && matches!(o, Out::Fresh), "{t:?} {o:?} merged");
            prop_assert_eq!(
                std::fs::read(target.join("sweep.csv")).unwrap(),
                expected.clone()
            );
        } else {
            prop_assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
            prop_assert!(tampered || !matches!(o, Out::Fresh), "{}", stderr(&r));
        }
        Ok(())
    };
    // each kind once, then random ones
    for t in [
        Tamper::None,
        Tamper::FlipOutcome { shard: 1, row: 0 },
        Tamper::Digit {
            shard: 2,
            row: 1,
            at: 5,
        },
        Tamper::OtherHorizonTable { shard: 0 },
        Tamper::ManifestHorizon { all: false },
        Tamper::ManifestHorizon { all: true },
        Tamper::ManifestCount { shard: 2 },
    ] {
        check((t, Out::Fresh)).unwrap();
    }
    for o in [Out::Shard(0), Out::InsideShard(1), Out::Parent] {
        check((Tamper::None, o)).unwrap();
    }
    let mut runner = TestRunner::new(Config {
        cases: 24,
        failure_persistence: None,
        ..Config::default()
    });
    runner.run(&(tamper(), out()), check).unwrap();
}
