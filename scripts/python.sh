#!/usr/bin/env bash
# Builds the Python package `pads` (crates/pads-py: PyO3 + maturin) as a wheel in target/wheels/
# and installs it into the venv target/python-venv (installing the venv and maturin if needed).
# One abi3 wheel serves every CPython ≥ 3.9. Cargo's cache makes a rebuild with no change a
# few seconds. PADS_PY_PROFILE=dev builds it with the test builds' profile (the numeric crates
# optimised, no whole-program link: a minute instead of four cold; the same numbers), as the
# test suite does; the default is the release wheel users get.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

ensure_python_venv
export PATH="$HOME/.cargo/bin:$PATH"
version="$(awk -F'"' '/^version = / { print $2; exit }' Cargo.toml)"
rm -f target/wheels/pads-"$version"-*.whl
"$PY_VENV/bin/maturin" build --quiet --profile "${PADS_PY_PROFILE:-release}" -m crates/pads-py/Cargo.toml --out target/wheels \
  --interpreter "$PY_VENV/bin/python"
wheel="$(ls target/wheels/pads-"$version"-*.whl)"
"$PY_VENV/bin/pip" install --quiet --disable-pip-version-check --no-deps --force-reinstall "$wheel"
echo "python: $wheel installed into $PY_VENV" >&2
