#!/usr/bin/env bash
# OpenFOAM polyMesh written by blk directly, against blockMesh making a
# mesh of the same size and against dd writing the same number of bytes,
# side by side in one run (bench/README.md, "polymesh.sh").
#
#   bash bench/polymesh.sh            # 1M cells: 2D (one cell thick) and 3D
#   REPS=5 bash bench/polymesh.sh     # repetitions per timing (median, default 3)
#
# Every timing is a whole process, wall clock, with the peak RSS from
# /usr/bin/time -v. blk writes binary polyMesh files (fsynced, renamed into
# place); blockMesh writes binary too (writeFormat binary). dd writes the
# total size of blk's five files with conv=fdatasync (one fsync at the end,
# blk does one per file). Scratch files live under /tmp.
set -euo pipefail
REPS=${REPS:-3}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[ -x /usr/bin/time ] || apt-get install -y -q time >/dev/null
cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
BLK="$ROOT/target/release/blk"
# shellcheck source=../scripts/ci/openfoam-env.sh
. "$ROOT/scripts/ci/openfoam-env.sh"
SCRATCH=$(mktemp -d /tmp/blk-polymesh.XXXXXX)
trap 'rm -rf "$SCRATCH"' EXIT
cd "$SCRATCH"

# shellcheck source=lib.sh
. "$ROOT/bench/lib.sh"

foam_case() { # foam_case DIR NX NY NZ
  mkdir -p "$1/system"
  cat >"$1/system/controlDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application blockMesh; startTime 0; endTime 1; deltaT 1; writeInterval 1;
writeFormat binary; writeCompression off;
EOF
  cat >"$1/system/blockMeshDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 $5) (1 0 $5) (1 1 $5) (0 1 $5));
blocks (hex (0 1 2 3 4 5 6 7) ($2 $3 $4) simpleGrading (1 1 1));
edges ();
boundary ();
EOF
}

# 2D: pair(n = [354 x6]) = 1 002 528 quads, one cell thick; blockMesh 1000 x 1000 x 1
cat >blk2d.blk <<'EOF'
block B = quad((0, 0), (1, 0), (1, 1), (0, 1))
refine B with pair(n = [354, 354, 354, 354, 354, 354])
write B "pm2d/constant/polyMesh" binary
EOF
# 3D: pair3d(n = [48 x6, 16]) = 994 752 hexes; blockMesh 100^3
cat >blk3d.blk <<'EOF'
block H = box((0, 0, 0), (1, 1, 1))
refine H with pair3d(n = [48, 48, 48, 48, 48, 48, 16])
write H "pm3d/constant/polyMesh" binary
EOF
foam_case bm2d 1000 1000 1 0.1
foam_case bm3d 100 100 100 1

run_timed blk2d "$BLK" run blk2d.blk --out out
B2=$(cat out/pm2d/constant/polyMesh/* | wc -c)
C2=$(grep -a -o 'nCells:[0-9]*' out/pm2d/constant/polyMesh/owner | cut -d: -f2)
run_timed blk3d "$BLK" run blk3d.blk --out out
B3=$(cat out/pm3d/constant/polyMesh/* | wc -c)
C3=$(grep -a -o 'nCells:[0-9]*' out/pm3d/constant/polyMesh/owner | cut -d: -f2)
run_timed bm2d blockMesh -case bm2d
run_timed bm3d blockMesh -case bm3d
run_timed dd2d dd if=/dev/zero of=dd2d.bin bs=1M count=$(( (B2 + 1048575) / 1048576 )) conv=fdatasync
run_timed dd3d dd if=/dev/zero of=dd3d.bin bs=1M count=$(( (B3 + 1048575) / 1048576 )) conv=fdatasync

printf '\n| mesh | tool | cells | seconds | peak RSS MB | s / blk |\n|---|---|---|---|---|---|\n'
row() { awk -v a="$4" -v b="$6" -v m="$1" -v t="$2" -v c="$3" -v r="$5" \
  'BEGIN { printf "| %s | %s | %s | %.3f | %s | %.2f |\n", m, t, c, a, r, a / b }'; }
row 2D "blk polyMesh (binary, $((B2 / 1048576)) MiB)" "$C2" "$T_blk2d" "$M_blk2d" "$T_blk2d"
row 2D "blockMesh 1000x1000x1 (binary)" 1000000 "$T_bm2d" "$M_bm2d" "$T_blk2d"
row 2D "dd same bytes, fdatasync" - "$T_dd2d" "$M_dd2d" "$T_blk2d"
row 3D "blk polyMesh (binary, $((B3 / 1048576)) MiB)" "$C3" "$T_blk3d" "$M_blk3d" "$T_blk3d"
row 3D "blockMesh 100^3 (binary)" 1000000 "$T_bm3d" "$M_bm3d" "$T_blk3d"
row 3D "dd same bytes, fdatasync" - "$T_dd3d" "$M_dd3d" "$T_blk3d"
