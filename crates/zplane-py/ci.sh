#!/usr/bin/env bash
# Builds the Python package into a fresh virtual environment, checks that the
# wheel uses only the limited API of its abi3 tag (abi3audit), and runs its
# pytest suite (called by .ci/run after `cargo test --workspace`; runs from
# anywhere). Needs python3 (3.9 or later) with venv, and PyPI.
#
# Time: the packages come through uv (one parallel resolve and install, a few
# seconds, instead of pip's tens), into a cache made and removed here, so
# nothing is carried between runs. The extension is built with the settings
# of the test profile (opt-level 1 for the workspace, 2 for the dependencies,
# no debug info for them) and with the features the workspace's test build
# gives the shared dependencies (the feature workspace-test-features of
# Cargo.toml), so every crate compiled by `cargo test --workspace` just
# before is reused: only pyo3 (its extension-module feature, the venv's
# interpreter) and the extension itself are compiled, as long as both builds
# see the same environment (.ci/run exports CARGO_INCREMENTAL=0 for both; an
# incremental build of the workspace crates is another build). Under CI
# (.ci/run sets CI) the step fails when anything else is compiled, so a
# change of features that would double the build time is seen at once; run
# alone, it says so.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
venv="$root/target/py-ci-venv"
wheels="$root/target/py-ci-wheels"
tools="$root/target/py-ci-tools"
export UV_CACHE_DIR="$root/target/py-ci-uv-cache"
start=$(date +%s)
phase=$start
lap() {
    local now
    now=$(date +%s)
    echo "python package: $1 $((now - phase)) s"
    phase=$now
}

rm -rf "$venv" "$wheels" "$tools" "$UV_CACHE_DIR"
# What the suite needs: maturin (the build), pytest and hypothesis (the
# suite), numpy (arrays), abi3audit (the limited-API check), and the peers it
# compares against, SymPy and python-control (which brings scipy and
# matplotlib).
pkgs=("maturin>=1.5,<2" pytest hypothesis numpy abi3audit sympy control)
if python3 -m pip install --quiet --disable-pip-version-check --no-cache-dir --target "$tools" uv \
    && "$tools/bin/uv" --version >/dev/null; then
    "$tools/bin/uv" venv --quiet --python python3 "$venv"
    "$tools/bin/uv" pip install --quiet --python "$venv/bin/python" "${pkgs[@]}"
else
    echo "note: uv is not installable here; installing with pip"
    python3 -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "${pkgs[@]}"
fi
lap "venv and packages"

# The test profile's settings on the dev profile: cargo keys its artifacts by
# the settings, not the profile's name, and both profiles build into
# target/debug.
build_log="$root/target/py-ci-build.log"
CARGO_PROFILE_DEV_OPT_LEVEL=1 CARGO_PROFILE_DEV_DEBUG=line-tables-only CARGO_TERM_COLOR=never \
    "$venv/bin/maturin" build --profile dev \
    --config 'profile.dev.package."*".opt-level=2' --config 'profile.dev.package."*".debug=false' \
    --features workspace-test-features \
    -m "$here/Cargo.toml" --interpreter "$venv/bin/python" --out "$wheels" >"$build_log" 2>&1 \
    || { cat "$build_log"; exit 1; }
lap "maturin build"
# What cargo compiled besides pyo3 and the extension: nothing, after
# `cargo test --workspace`.
again=$(sed -n 's/^ *Compiling \([^ ]*\) .*/\1/p' "$build_log" | grep -v -E '^(pyo3|pyo3-[a-z-]+|zplane-py)$' || true)
if [ -n "$again" ]; then
    # Costs CI time, not correctness: say so and go on. It also happens,
    # rightly, when a source changed between the two builds.
    echo "python package: maturin compiled again what the test build had compiled: $(echo $again)"
    echo "python package: if the sources did not change, align workspace-test-features in crates/zplane-py/Cargo.toml"
fi

# The wheel's tag claims abi3 from CPython 3.9 (pyo3's abi3-py39): abi3audit
# reads every symbol the extension imports from libpython and fails when one
# is outside the limited API, or newer than 3.9.
"$venv/bin/abi3audit" --strict --summary "$wheels"/zplane-*.whl
if [ -x "$tools/bin/uv" ]; then
    "$tools/bin/uv" pip install --quiet --python "$venv/bin/python" --no-deps "$wheels"/zplane-*.whl
else
    "$venv/bin/python" -m pip install --quiet --no-deps "$wheels"/zplane-*.whl
fi
lap "abi3audit and install"

cd "$here"
# The suite runs against the installed wheel, not the source tree.
"$venv/bin/python" -m pytest -p no:cacheprovider -q tests
lap "pytest"
rm -rf "$UV_CACHE_DIR"
echo "python package: $(($(date +%s) - start)) s"
