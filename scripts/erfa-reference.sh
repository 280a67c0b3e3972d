#!/usr/bin/env bash
# Regenerates crates/pads-core/tests/data/erfa_aberration.json with ERFA (PyPI pyerfa), the
# reference of crates/pads-core/tests/apparent_places.rs. Installs pyerfa into a virtual
# environment under target/ (once) and runs scripts/erfa_reference.py.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=target/erfa-venv
if ! "$venv/bin/python" -c "import erfa" 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet "pyerfa>=2.0"
fi
"$venv/bin/python" scripts/erfa_reference.py > crates/pads-core/tests/data/erfa_aberration.json
echo "wrote crates/pads-core/tests/data/erfa_aberration.json"
