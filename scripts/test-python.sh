#!/usr/bin/env bash
# The Python package's tests (crates/pads-py/tests, pytest): results equal the CLI's JSON,
# errors, a trade grid sharded over a Dask LocalCluster of processes equal to the serial grid,
# the GIL released, the trade-study example. Builds the wheel first (scripts/python.sh, with
# the test builds' profile: the numbers are the release's, the build a quarter of its time) and
# the debug CLI the tests compare with.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

PADS_PY_PROFILE=dev bash scripts/python.sh
cargo build --quiet -p pads-cli
PADS_BIN="$ROOT/target/debug/pads" MPLBACKEND=Agg \
  "$PY_VENV/bin/python" -m pytest -q -p no:cacheprovider crates/pads-py/tests "$@"
