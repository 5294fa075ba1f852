#!/usr/bin/env bash
# A 3D network of N³ blocks with R pattern-8 refinements (bench/network3d_gen.py):
# the mesh alone, then written as VTU and as a binary polyMesh; wall time and
# peak resident memory of the whole process (/usr/bin/time), and the node +
# cell arrays the mesh must hold (24 B per node, 32 B per hex) for the ratio.
# Usage: bash bench/network3d.sh [N=20] [D=10] [R=100]   (release build)
set -euo pipefail
cd "$(dirname "$0")/.."
N=${1:-20}; D=${2:-10}; R=${3:-100}
BLK=target/release/blk
[ -x "$BLK" ] || cargo build --release --quiet
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
python3 bench/network3d_gen.py "$N" "$D" "$R" > "$T/net.blk"
run() {
    local label=$1; shift
    /usr/bin/time -f "%e %M" -o "$T/time" "$BLK" run "$T/$label.blk" --out "$T" > "$T/out"
    read -r secs kib < "$T/time"
    printf '%-22s %8s s %8.0f MiB\n' "$label" "$secs" "$(echo "$kib / 1024" | bc -l)"
}
grep -v '^write' "$T/net.blk" > "$T/mesh.blk"
sed 's#"w/constant/polyMesh" binary#"w.vtu"#' "$T/net.blk" > "$T/vtu.blk"
cp "$T/net.blk" "$T/polymesh.blk"
echo "network of ${N}³ blocks, ${D}³ hexes each, $R refined by pair3d (pattern 8)"
run mesh
cells=$(head -1 "$T/out")
run vtu
run polymesh
nodes=$(( (N * D + 1) ** 3 ))
echo "hexes: $cells; node + cell arrays ≈ $(( (nodes * 24 + cells * 32) / 1048576 )) MiB (nodes of the plain grid, the refinements add a few)"
