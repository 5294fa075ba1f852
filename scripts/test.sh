#!/usr/bin/env bash
# The whole test suite on a fresh machine: installs the third-party readers
# the tests use (meshio, gmsh, OpenFOAM), then runs every Rust test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ci/install-deps.sh
cargo test "$@"
