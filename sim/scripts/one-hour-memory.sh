#!/usr/bin/env bash
# Peak memory of a one-hour run (`--horizon 3600 --climb-rate 0`, 360,001 rows streamed to a
# ~290 MB CSV, plots from a decimated series). Fails if the peak resident set exceeds the limit.
#   bash sim/scripts/one-hour-memory.sh [LIMIT_MB]      (default 100; KIRCHHOFF=path to use a
#                                                        built command, else a release build)
set -euo pipefail
cd "$(dirname "$0")/../.."
limit_mb="${1:-100}"
if [ ! -x /usr/bin/time ]; then
    echo "error: /usr/bin/time is missing (Debian package 'time')" >&2
    exit 1
fi
bin="${KIRCHHOFF:-target/release/kirchhoff}"
if [ -z "${KIRCHHOFF:-}" ]; then
    cargo build --release -p kirchhoff-sim --bin kirchhoff
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
/usr/bin/time -v -o "$work/time.log" "$bin" \
    --horizon 3600 --climb-rate 0 --out "$work/hour" > "$work/summary.txt"
peak_kb="$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time.log")"
csv_mb="$(( $(stat -c %s "$work/hour/trajectory.csv") / 1000000 ))"
wall="$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$work/time.log")"
echo "one-hour run: peak resident set $(( peak_kb / 1024 )) MiB (limit ${limit_mb} MiB), CSV ${csv_mb} MB, wall ${wall}"
if [ "$peak_kb" -gt $(( limit_mb * 1024 )) ]; then
    echo "error: the one-hour run used more than ${limit_mb} MiB" >&2
    exit 1
fi
