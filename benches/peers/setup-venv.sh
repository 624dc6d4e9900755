#!/usr/bin/env bash
# Creates benches/peers/.venv with the peer libraries the comparison scripts
# time (numpy, scipy, sympy, python-control, python-flint), if it is absent.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -x "$here/.venv/bin/python" ]; then
  python3 -m venv "$here/.venv"
fi
"$here/.venv/bin/pip" install --quiet --disable-pip-version-check -r "$here/requirements.txt"
echo "$here/.venv/bin/python"
