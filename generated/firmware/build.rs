//! Links with cortex-m-rt's `link.x` and this board's `memory.x`, and embeds the cases
//! (`cases.rs`) as exact `f64` bit patterns.

#[path = "cases.rs"]
mod cases;

use std::fmt::Write as _;
use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    std::fs::copy("memory.x", out.join("memory.x")).expect("memory.x");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-link-arg=-Tlink.x");
    let cases = cases::cases();
    let mut s = String::new();
    let table = |s: &mut String, name: &str, rows: Vec<&Vec<f64>>| {
        let _ = writeln!(
            s,
            "/// `{name}` entries of the cases, as `f64` bit patterns.\n\
             pub const {name}: [[u64; {}]; {}] = [",
            rows[0].len(),
            rows.len()
        );
        for r in rows {
            s.push_str("    [");
            for v in r {
                let _ = write!(s, "0x{:016x}, ", v.to_bits());
            }
            s.push_str("],\n");
        }
        s.push_str("];\n");
    };
    table(
        &mut s,
        "TRACKING",
        cases.iter().map(|c| &c.tracking).collect(),
    );
    table(
        &mut s,
        "LYAPUNOV",
        cases.iter().map(|c| &c.lyapunov).collect(),
    );
    table(&mut s, "PLANAR", cases.iter().map(|c| &c.planar).collect());
    std::fs::write(out.join("cases.rs"), s).expect("cases.rs");
    println!("cargo:rerun-if-changed=cases.rs");
    println!("cargo:rerun-if-changed=memory.x");
}
