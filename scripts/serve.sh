#!/usr/bin/env bash
# `make serve`: scripts/serve.py with brotli available (the PyPI module, installed once if the
# Python in use lacks it; without it the server sends gzip).
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
ensure_brotli
exec python3 "$ROOT/scripts/serve.py" "$@"
