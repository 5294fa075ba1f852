#!/usr/bin/env bash
# Install the third-party mesh readers used by blkmesh's test suite:
#   PyPI:   meshio, gmsh (Python API wheel, ships libgmsh.so), numpy,
#           scikit-fem (module skfem; pulls in scipy) for tests/py/fem_convergence.py
#   Debian: openfoam (blockMesh, checkMesh), openfoam-examples (the tutorials, read by
#           tests/import.rs) + the X/GL runtime libs libgmsh needs; chromium
#   npm:    web/package-lock.json (CodeMirror, esbuild, playwright-core)
# Idempotent: every step is skipped when its result is already there.
# Usage: bash scripts/ci/install-deps.sh        (as root, or with sudo available)
# Env:   BLK_SKIP_OPENFOAM=1  skip the Debian openfoam package
#        BLK_SKIP_FUZZ=1      skip g++ and cargo-fuzz (fuzz/run.sh)
#        BLK_SKIP_PY=1        skip the Python packages
#        BLK_SKIP_BROWSER=1   skip chromium and web/'s npm packages (tests/serve.rs)
set -euo pipefail

log() { printf '[install-deps] %s\n' "$*" >&2; }

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    log "not root and no sudo: apt steps will fail"; fi
fi
export DEBIAN_FRONTEND=noninteractive

PY="${PYTHON:-python3}"

# Runtime libraries that the gmsh wheel's libgmsh.so links against (readelf -d NEEDED):
# libGLU libGL libXrender libXcursor libXfixes libXext libXft libfontconfig libXinerama
# libX11 libgomp libz.
GMSH_LIBS=(libglu1-mesa libgl1 libxrender1 libxcursor1 libxfixes3 libxext6 libxft2
           libfontconfig1 libxinerama1 libx11-6 libgomp1 zlib1g)
# libopenfoam pulls in an MPI runtime; Debian's package is named plainly "openfoam".
FOAM_PKGS=(openfoam openfoam-examples)

APT_UPDATED=0
apt_update_once() {
  [ "$APT_UPDATED" = 1 ] && return 0
  # Only refresh when there are no lists at all, or when an install just failed.
  if [ "${1:-}" = force ] || ! ls /var/lib/apt/lists/*_Packages* >/dev/null 2>&1; then
    log "apt-get update"
    $SUDO apt-get update -qq >/dev/null 2>&1 || $SUDO apt-get update -qq
    APT_UPDATED=1
  fi
}

apt_install_missing() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' \
      || missing+=("$p")
  done
  [ "${#missing[@]}" -eq 0 ] && return 0
  apt_update_once
  log "apt-get install ${missing[*]}"
  local out; out=$(mktemp)
  if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >"$out" 2>&1; then
    apt_update_once force
    $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >"$out" 2>&1 \
      || { cat "$out" >&2; rm -f "$out"; return 1; }
  fi
  rm -f "$out"
}

# ---- system libs for gmsh -------------------------------------------------
apt_install_missing "${GMSH_LIBS[@]}"

# ---- Python packages -------------------------------------------------------
if [ "${BLK_SKIP_PY:-0}" != 1 ]; then
  if "$PY" -c 'import meshio, gmsh, numpy, skfem' >/dev/null 2>&1; then
    log "python: meshio/gmsh/numpy/skfem already importable"
  else
    log "pip install meshio gmsh numpy scikit-fem"
    pipout=$(mktemp)
    if ! PIP_ROOT_USER_ACTION=ignore "$PY" -m pip install --quiet --disable-pip-version-check \
         meshio gmsh numpy scikit-fem >"$pipout" 2>&1; then
      if grep -q externally-managed "$pipout"; then   # Debian system python (PEP 668)
        PIP_ROOT_USER_ACTION=ignore "$PY" -m pip install --quiet --disable-pip-version-check \
          --break-system-packages meshio gmsh numpy scikit-fem
      else
        cat "$pipout" >&2; rm -f "$pipout"; exit 1
      fi
    fi
    rm -f "$pipout"
  fi
  # gmsh must initialise headless (no DISPLAY).
  env -u DISPLAY "$PY" -c 'import gmsh; gmsh.initialize(); gmsh.option.setNumber("General.Terminal", 0); gmsh.finalize()' \
    || { log "gmsh python API fails to initialise"; exit 1; }
fi

# ---- OpenFOAM (Debian) -----------------------------------------------------
if [ "${BLK_SKIP_OPENFOAM:-0}" != 1 ]; then
  if command -v blockMesh >/dev/null 2>&1 && command -v checkMesh >/dev/null 2>&1; then
    log "openfoam: blockMesh/checkMesh already on PATH"
    apt_install_missing openfoam-examples
  else
    apt_install_missing "${FOAM_PKGS[@]}"
  fi
  # Smoke test: the binaries exist and WM_PROJECT_DIR can be found.
  # shellcheck source=/dev/null
  . "$(dirname "${BASH_SOURCE[0]}")/openfoam-env.sh"
  command -v blockMesh >/dev/null && command -v checkMesh >/dev/null \
    || { log "blockMesh/checkMesh not found after install"; exit 1; }
  [ -f "${WM_PROJECT_DIR:-/nonexistent}/etc/controlDict" ] \
    || { log "WM_PROJECT_DIR=${WM_PROJECT_DIR:-<unset>} has no etc/controlDict"; exit 1; }
fi

# ---- the page of `blk serve` in a browser (tests/serve.rs) ----------------
# Debian's chromium, and web/'s npm packages (CodeMirror to rebuild the
# editor bundle, playwright-core to drive chromium) from package-lock.json.
if [ "${BLK_SKIP_BROWSER:-0}" != 1 ]; then
  apt_install_missing chromium
  command -v node >/dev/null 2>&1 || apt_install_missing nodejs npm
  WEB="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../web" && pwd)"
  if [ -d "$WEB/node_modules/playwright-core" ] && [ -d "$WEB/node_modules/esbuild" ]; then
    log "web: node_modules already there"
  else
    log "npm ci (web/)"
    (cd "$WEB" && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi

# ---- fuzzing (fuzz/run.sh): a C++ compiler builds libFuzzer; cargo-fuzz ---
if [ "${BLK_SKIP_FUZZ:-0}" != 1 ]; then
  command -v c++ >/dev/null 2>&1 || apt_install_missing g++
  if ! command -v cargo-fuzz >/dev/null 2>&1; then
    log "cargo install cargo-fuzz"
    cargo install --quiet cargo-fuzz --locked --version 0.13.2
  fi
fi

log "done"
