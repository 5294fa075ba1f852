# shellcheck shell=bash
# Source me:  . scripts/ci/openfoam-env.sh
# Makes Debian's OpenFOAM (package "openfoam") usable non-interactively:
#   - puts blockMesh/checkMesh on PATH if they are not already,
#   - exports WM_PROJECT_DIR (the dir holding etc/controlDict; without it
#     the OpenFOAM binaries abort while reading the global controlDict),
#   - exports WM_PROJECT, WM_PROJECT_VERSION (read from $WM_PROJECT_DIR/etc/bashrc)
#     and WM_PROJECT_USER_DIR (not needed by blockMesh/checkMesh, harmless).
# Debian bookworm: package openfoam 1912.200626 (OpenFOAM.com v1912), binaries in
# /usr/bin, project dir /usr/share/openfoam. We do NOT source etc/bashrc (it
# rewrites PATH/LD_LIBRARY_PATH for a source-tree layout and is noisy).
# Sets OPENFOAM_ENV_OK=1 on success, 0 otherwise. Never exits the caller's shell.

_blk_foam_find_project_dir() {
  local d f
  # 1. already set and valid
  if [ -n "${WM_PROJECT_DIR:-}" ] && [ -f "$WM_PROJECT_DIR/etc/controlDict" ]; then
    printf '%s\n' "$WM_PROJECT_DIR"; return 0
  fi
  # 2. ask dpkg where the packaged etc/controlDict is
  if command -v dpkg >/dev/null 2>&1; then
    for p in openfoam libopenfoam; do
      f=$(dpkg -L "$p" 2>/dev/null | grep -E '/etc/controlDict$' | head -n1 || true)
      if [ -n "$f" ] && [ -f "$f" ]; then dirname "$(dirname "$f")"; return 0; fi
    done
  fi
  # 3. well-known locations
  for d in /usr/share/openfoam /usr/lib/openfoam/openfoam* /opt/openfoam* /usr/lib/openfoam; do
    if [ -f "$d/etc/controlDict" ]; then printf '%s\n' "$d"; return 0; fi
  done
  return 1
}

_blk_foam_find_bin_dir() {
  local f
  if command -v blockMesh >/dev/null 2>&1; then return 0; fi
  if command -v dpkg >/dev/null 2>&1; then
    f=$(dpkg -L openfoam 2>/dev/null | grep -E '/blockMesh$' | head -n1 || true)
    if [ -n "$f" ] && [ -x "$f" ]; then dirname "$f"; return 0; fi
  fi
  for f in /usr/lib/openfoam/*/bin/blockMesh /usr/lib/openfoam/bin/blockMesh /opt/openfoam*/platforms/*/bin/blockMesh; do
    if [ -x "$f" ]; then dirname "$f"; return 0; fi
  done
  return 1
}

OPENFOAM_ENV_OK=0
if _blk_foam_dir=$(_blk_foam_find_project_dir); then
  export WM_PROJECT_DIR="$_blk_foam_dir"
  export WM_PROJECT="${WM_PROJECT:-OpenFOAM}"
  export WM_PROJECT_USER_DIR="${WM_PROJECT_USER_DIR:-${TMPDIR:-/tmp}/openfoam-user}"
  if [ -z "${WM_PROJECT_VERSION:-}" ] && [ -f "$WM_PROJECT_DIR/etc/bashrc" ]; then
    WM_PROJECT_VERSION=$(sed -n 's/^export WM_PROJECT_VERSION=\([^[:space:]]*\).*/\1/p' "$WM_PROJECT_DIR/etc/bashrc" | head -n1)
  fi
  [ -n "${WM_PROJECT_VERSION:-}" ] && export WM_PROJECT_VERSION
  _blk_foam_bin=$(_blk_foam_find_bin_dir || true)
  if [ -n "$_blk_foam_bin" ]; then
    case ":$PATH:" in *":$_blk_foam_bin:"*) ;; *) export PATH="$_blk_foam_bin:$PATH" ;; esac
  fi
  if command -v blockMesh >/dev/null 2>&1 && command -v checkMesh >/dev/null 2>&1; then
    OPENFOAM_ENV_OK=1
  fi
  unset _blk_foam_bin
fi
unset _blk_foam_dir
unset -f _blk_foam_find_project_dir _blk_foam_find_bin_dir
export OPENFOAM_ENV_OK
