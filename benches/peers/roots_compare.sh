#!/usr/bin/env bash
# Runs the roots bench (which writes the polynomials and the Rust figures) and
# then numpy.roots on the same polynomials, and prints both side by side.
# Usage: bash benches/peers/roots_compare.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
py=$(bash "$here/setup-venv.sh" | tail -n 1)
out=$(mktemp -d)
export ROOTS_BENCH_DIR="$out"
(cd "$root" && cargo bench --bench poly -- --warm-up-time 1 --measurement-time 2 roots)
"$py" "$here/roots_numpy.py" "$out"
rm -rf "$out"
