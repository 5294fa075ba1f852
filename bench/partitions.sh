#!/usr/bin/env bash
# A decomposed OpenFOAM case written by blk in one go (`partitions = 8`)
# against blk's serial polyMesh followed by decomposePar (bench/README.md,
# "partitions.sh").
#
#   bash bench/partitions.sh            # pair3d box, ~2M hexes, 8 parts
#   N=104 K=34 bash bench/partitions.sh # ~10M hexes (needs ~12 GB, slow)
#   REPS=3 bash bench/partitions.sh     # median of 3 (default 1)
#
# Every timing is a whole process, wall clock, peak RSS from /usr/bin/time -v.
# Binary files on both routes (decomposePar: writeFormat binary). decomposePar
# uses method simple (2 2 2); blk its own recursive bisection. The interface
# faces of both are printed (decomposePar: "Number of processor faces").
set -euo pipefail
REPS=${REPS:-1}
N=${N:-61}
K=${K:-20}
PARTS=${PARTS:-8}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[ -x /usr/bin/time ] || apt-get install -y -q time >/dev/null
cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
BLK="$ROOT/target/release/blk"
# shellcheck source=../scripts/ci/openfoam-env.sh
. "$ROOT/scripts/ci/openfoam-env.sh"
SCRATCH=$(mktemp -d /tmp/blk-partitions.XXXXXX)
trap 'rm -rf "$SCRATCH"' EXIT
cd "$SCRATCH"

PRECISION=2
# shellcheck source=lib.sh
. "$ROOT/bench/lib.sh"

box="block H = box((0, 0, 0), (1, 1, 1))
refine H with pair3d(n = [$N, $N, $N, $N, $N, $N, $K])
print H.elements"
printf '%s\nwrite H "serial/constant/polyMesh" binary\n' "$box" >serial.blk
printf '%s\nwrite H "par/constant/polyMesh" binary partitions = %s\n' "$box" "$PARTS" >par.blk
mkdir -p serial/system
cat >serial/system/controlDict <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
startTime 0; endTime 1; deltaT 1; writeInterval 1;
writeFormat binary; writeCompression off;
EOF
cat >serial/system/decomposeParDict <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $PARTS;
method simple;
simpleCoeffs { n (2 2 $((PARTS / 4))); delta 0.001; }
EOF

run_timed blk_serial "$BLK" run serial.blk --out .
run_timed decomposePar decomposePar -case serial -force
run_timed blk_parts "$BLK" run par.blk --out .
cells=$(head -n1 log.blk_serial)
dp_faces=$(awk '/Number of processor faces/ { print $NF }' log.decomposePar | tail -n1)
dp_max=$(awk '/Max number of cells/ { print $6 }' log.decomposePar | tail -n1)
echo "cells: $cells, $PARTS partitions"
echo "blk serial polyMesh:          ${T_blk_serial} s, ${M_blk_serial} MB"
echo "decomposePar (simple 2x2x$((PARTS / 4))): ${T_decomposePar} s, ${M_decomposePar} MB; processor faces $dp_faces, max cells $dp_max"
echo "  serial + decomposePar:      $(awk -v a="$T_blk_serial" -v b="$T_decomposePar" 'BEGIN { printf "%.2f", a + b }') s"
echo "blk partitions = $PARTS:         ${T_blk_parts} s, ${M_blk_parts} MB; $(grep '^wrote' log.blk_parts)"
