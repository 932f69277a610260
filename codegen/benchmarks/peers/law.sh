#!/usr/bin/env bash
# The paper's law with its Jacobian: Kirchhoff's generated C against CasADi's, in one run.
#   bash codegen/benchmarks/peers/law.sh [ROUNDS]   (run.sh calls it with its virtual environment)
# Exports Kirchhoff's C (`kirchhoff-generate export --lang c`), generates CasADi's from
# gen_casadi.py, builds law.c with gcc -O2 -ffp-contract=off and prints a table of operations,
# time per call and agreement, also written to target/peers/law.md.
# (the generator runs in the test profile, which `cargo test --workspace` has built already)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
work="$root/target/peers/law"
python="${PEERS_PYTHON:-$root/target/peers/venv/bin/python}"
mkdir -p "$work"
(cd "$root" && cargo run -q --profile test -p kirchhoff-generated-functions -- export --lang c --scalar f64 --out "$work" >/dev/null)
"$python" "$here/gen_casadi.py" "$work" >/dev/null
gcc -O2 -ffp-contract=off -std=c99 -w -I"$work" "$here/law.c" "$work/kirchhoff_generated_f64.c" \
    "$work/cas_control_law.c" "$work/cas_control_law_cse.c" -lm -o "$work/law"
k_ops="$(cd "$root" && cargo run -q --profile test -p kirchhoff-generated-functions -- ops | awk '$1 == "control_law_jacobian" { print $2 }')"
"$work/law" "${1:-30}" > "$work/times.tsv"
"$python" - "$work" "$k_ops" <<'PY'
import json, pathlib, sys
work, k_ops = pathlib.Path(sys.argv[1]), sys.argv[2]
ops = json.loads((work / "cas_ops.json").read_text())
count = {"kirchhoff C": k_ops, "casadi": ops["cas_control_law"], "casadi cse": ops["cas_control_law_cse"]}
rows = [l.split("\t") for l in (work / "times.tsv").read_text().splitlines()]
base = float(rows[0][1])
out = ["| implementation | operations | time per call (ns) | relative to Kirchhoff | largest difference from Kirchhoff (relative) |",
       "| --- | ---: | ---: | ---: | ---: |"]
for name, ns, diff in rows:
    out.append(f"| {name} | {count[name]} | {float(ns):.1f} | {float(ns) / base:.2f} | {diff} |")
text = "\n".join(out)
(work / "law.md").write_text(text + "\n")
print(text)
PY
