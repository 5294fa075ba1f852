#!/usr/bin/env bash
# The 100³ hex box side by side (issue 12, peers): blk to binary .msh and to
# OpenFOAM polyMesh, Gmsh (Python API: a transfinite, recombined box, binary
# .msh) and OpenFOAM blockMesh (one block, polyMesh). Whole processes, wall
# clock, median of REPS (default 3); peak RSS by /usr/bin/time.
#   bash bench/box3d.sh [N]        # N³ hexes (default 100)
set -euo pipefail
N=${1:-100}
REPS=${REPS:-3}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
BLK="$ROOT/target/release/blk"
W=$(mktemp -d /tmp/blk-box3d.XXXXXX)
trap 'rm -rf "$W"' EXIT
cat > "$W/box.blk" <<BLK
block H = box((0, 0, 0), (1, 1, 1)) divisions [$N, $N, $N]
write H "box.msh" binary
BLK
cat > "$W/boxfoam.blk" <<BLK
block H = box((0, 0, 0), (1, 1, 1)) divisions [$N, $N, $N]
write H "foam/constant/polyMesh" binary
BLK
cat > "$W/gmsh_box.py" <<PY
import gmsh, sys, time
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setNumber("Mesh.Binary", 1)
gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
gmsh.model.occ.synchronize()
for _, c in gmsh.model.getEntities(1):
    gmsh.model.mesh.setTransfiniteCurve(c, $N + 1)
for _, s in gmsh.model.getEntities(2):
    gmsh.model.mesh.setTransfiniteSurface(s)
    gmsh.model.mesh.setRecombine(2, s)
for _, v in gmsh.model.getEntities(3):
    gmsh.model.mesh.setTransfiniteVolume(v)
gmsh.model.mesh.generate(3)
gmsh.write(sys.argv[1])
gmsh.finalize()
PY
mkdir -p "$W/bm/system" "$W/bm/constant"
cat > "$W/bm/system/blockMeshDict" <<FOAM
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
convertToMeters 1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) ($N $N $N) simpleGrading (1 1 1));
edges ();
boundary ();
FOAM
cat > "$W/bm/system/controlDict" <<FOAM
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application blockMesh; startFrom startTime; startTime 0; stopAt endTime; endTime 1;
deltaT 1; writeControl timeStep; writeInterval 1; writeFormat binary; writePrecision 17;
FOAM
median() { sort -n | sed -n "$(( (REPS + 1) / 2 ))p"; }
run() { # label, command...
  local label=$1; shift
  local ts=() rss=0
  for _ in $(seq "$REPS"); do
    local s=$EPOCHREALTIME
    /usr/bin/time -f %M -o "$W/rss" "$@" > "$W/log" 2>&1 || { echo "$label failed:"; tail -3 "$W/log"; return; }
    local e=$EPOCHREALTIME
    ts+=("$(python3 -c "print(f'{$e - $s:.3f}')")")
    rss=$(cat "$W/rss")
  done
  printf '%-40s %8s s %8s MB\n' "$label" "$(printf '%s\n' "${ts[@]}" | median)" "$((rss / 1024))"
}
cd "$W"
run "blk box to binary .msh" "$BLK" run box.blk --out "$W/o1"
run "blk box to polyMesh (binary)" "$BLK" run boxfoam.blk --out "$W/o2"
if python3 -c "import gmsh" 2>/dev/null; then
  run "Gmsh python: transfinite box, binary .msh" python3 gmsh_box.py "$W/g.msh"
fi
if bash -c ". $ROOT/scripts/ci/openfoam-env.sh; command -v blockMesh" >/dev/null 2>&1; then
  run "blockMesh (binary polyMesh)" bash -c ". $ROOT/scripts/ci/openfoam-env.sh; blockMesh -case $W/bm"
fi
