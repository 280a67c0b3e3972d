# shellcheck shell=bash
# Toolchain helpers for the wasm build, the wasm tests and the browser tests. Sourced by the
# other scripts; every function is idempotent (it installs only what is missing).
#
#   ensure_apt PKG...        Debian packages (apt-get update once per run, only when needed)
#   ensure_wasm_bindgen      wasm-bindgen CLI at exactly the version in Cargo.lock
#   ensure_wasm_toolchain    a Rust toolchain that builds wasm32-unknown-unknown; sets WASM_CARGO
#                            (an array: the cargo command) and exports the variables it needs
#   ensure_node              node and npm

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WASM_TARGET=wasm32-unknown-unknown
_APT_UPDATED=0

_sudo() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

ensure_apt() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  command -v apt-get >/dev/null || { echo "need the Debian packages: ${missing[*]}" >&2; return 1; }
  if [ "$_APT_UPDATED" -eq 0 ]; then
    _sudo apt-get update -q
    _APT_UPDATED=1
  fi
  echo "installing ${missing[*]}" >&2
  _sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# The wasm-bindgen version the workspace locks (the CLI must match it exactly).
wasm_bindgen_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' "$ROOT/Cargo.lock"
}

ensure_wasm_bindgen() {
  local want have
  want="$(wasm_bindgen_version)"
  export PATH="$HOME/.cargo/bin:$PATH"
  have="$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)"
  if [ "$have" != "$want" ]; then
    echo "installing wasm-bindgen-cli $want (found: ${have:-none}; a few minutes, once)" >&2
    _native_cargo install wasm-bindgen-cli --version "$want"
  fi
}

# A cargo for host tools: rustup's if present, else Debian's.
_native_cargo() {
  if command -v cargo >/dev/null; then cargo "$@"; else /usr/bin/cargo "$@"; fi
}

ensure_wasm_toolchain() {
  if command -v rustup >/dev/null && rustup target list --installed 2>/dev/null | grep -qx "$WASM_TARGET"; then
    # A rustup toolchain with the wasm32 standard library.
    WASM_CARGO=(cargo)
    export WASM_TARGET_DIR="$ROOT/target"
    WASM_BUILD_STD=()
  else
    # Debian's web toolchain: rustc-web builds the standard library for wasm32 from rust-web-src
    # (-Z build-std, enabled on a stable compiler by RUSTC_BOOTSTRAP); rust-lld from rust-web-llvm.
    ensure_apt rustc-web cargo-web rust-web-src
    WASM_CARGO=(env RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 /usr/bin/cargo)
    # The linker: rustup's rust-lld when a rustup toolchain is present, else Debian's (whose
    # /usr/bin/rust-lld from rust-web-llvm points at lld-22).
    local lld=""
    if command -v rustc >/dev/null; then
      lld="$(rustc --print sysroot 2>/dev/null)/lib/rustlib/x86_64-unknown-linux-gnu/bin/rust-lld"
    fi
    if [ ! -x "$lld" ]; then
      ensure_apt rust-web-llvm lld-22
      lld=/usr/bin/rust-lld
    fi
    export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_LINKER="$lld"
    # A separate target directory: the host toolchain's artefacts are not compatible.
    export WASM_TARGET_DIR="$ROOT/target/wasm-build-std"
    WASM_BUILD_STD=(-Z build-std=std,panic_abort)
  fi
}

ensure_node() {
  command -v node >/dev/null && command -v npm >/dev/null && return 0
  ensure_apt nodejs npm
}

# The brotli module for scripts/serve.py (optional there: gzip without it), pinned.
BROTLI_VERSION=1.1.0
ensure_brotli() {
  python3 -c 'import brotli' 2>/dev/null && return 0
  echo "installing the Python module brotli $BROTLI_VERSION (for compressed responses)" >&2
  python3 -m pip install --quiet --disable-pip-version-check "brotli==$BROTLI_VERSION" \
    || echo "brotli not installed: the server sends gzip" >&2
}

# The Python virtual environment of the Python package's build and tests (target/python-venv),
# with the pinned packages of crates/pads-py/requirements-dev.txt (maturin, numpy, pytest,
# dask[distributed], matplotlib), reinstalled only when that file changes. Sets PY_VENV.
PY_VENV="$ROOT/target/python-venv"
ensure_python_venv() {
  command -v python3 >/dev/null || ensure_apt python3
  if [ ! -x "$PY_VENV/bin/python" ]; then
    python3 -c 'import ensurepip, venv' 2>/dev/null || ensure_apt python3-venv
    python3 -m venv "$PY_VENV"
  fi
  local req="$ROOT/crates/pads-py/requirements-dev.txt" stamp="$PY_VENV/.requirements.sha256" want
  want="$(sha256sum "$req" | cut -d' ' -f1)"
  if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "installing the Python build and test packages into $PY_VENV (once)" >&2
    "$PY_VENV/bin/pip" install --quiet --disable-pip-version-check -r "$req"
    echo "$want" >"$stamp"
  fi
}
