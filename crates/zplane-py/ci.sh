#!/usr/bin/env bash
# Builds the Python package into a fresh virtual environment and runs its
# pytest suite (called by .ci/run; runs from anywhere). Needs python3 (3.9 or
# later) with venv, and PyPI for maturin, pytest, hypothesis and numpy.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
venv="$root/target/py-ci-venv"
wheels="$root/target/py-ci-wheels"
start=$(date +%s)

rm -rf "$venv" "$wheels"
python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --upgrade pip
"$venv/bin/python" -m pip install --quiet "maturin>=1.5,<2" pytest hypothesis numpy
# python-control and SymPy are the peers the suite compares against where
# they are installed; their tests are skipped otherwise.
"$venv/bin/python" -m pip install --quiet sympy control scipy || echo "note: sympy/control not installed; their comparisons are skipped"

CARGO_PROFILE_DEV_DEBUG=0 "$venv/bin/maturin" build --profile dev \
    -m "$here/Cargo.toml" --interpreter "$venv/bin/python" --out "$wheels" --quiet
"$venv/bin/python" -m pip install --quiet "$wheels"/zplane-*.whl

cd "$here"
# The suite runs against the installed wheel, not the source tree.
"$venv/bin/python" -m pytest -p no:cacheprovider -q tests
echo "python package: $(( $(date +%s) - start )) s"
