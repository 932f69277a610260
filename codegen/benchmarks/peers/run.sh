#!/usr/bin/env bash
# Kirchhoff against wrenfold and SymForce on wrenfold's three benchmark functions, in one run,
# then the paper's law against CasADi (law.sh):
#   bash codegen/benchmarks/peers/run.sh [--samples N] [--rounds N]
# Makes a virtual environment under target/peers with the peers' pip packages, installs Eigen
# (the peers' generated C++ takes Eigen matrices) with apt-get when it is missing and this is
# root, and runs compare.py. The table is printed and written to target/peers/report.md.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
work="$root/target/peers"
mkdir -p "$work"
if [ ! -f /usr/include/eigen3/Eigen/Core ]; then
    if [ "$(id -u)" = 0 ]; then
        apt-get update -qq && apt-get install -y -qq libeigen3-dev g++ >/dev/null
    else
        echo "Eigen is missing: install libeigen3-dev (Debian) and run again" >&2
        exit 2
    fi
fi
if [ ! -x "$work/venv/bin/python" ]; then
    python3 -m venv "$work/venv"
fi
"$work/venv/bin/pip" install -q -r "$here/requirements.txt"
"$work/venv/bin/python" "$here/compare.py" --work "$work" "$@"
# the paper's law against CasADi (its own table: one function, C only)
PEERS_PYTHON="$work/venv/bin/python" bash "$here/law.sh"
