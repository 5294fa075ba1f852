#!/usr/bin/env bash
# Large-mesh benchmark (issue 4, performance part): blk vs Gmsh vs OpenFOAM
# blockMesh vs dd, side by side, for a 2D mesh of ~1M elements (default) or
# ~10M elements (`--10m`).
#
#   bash bench/large_mesh.sh          # ~1M elements
#   bash bench/large_mesh.sh --10m    # ~10M elements
#   REPS=5 bash bench/large_mesh.sh   # repetitions per timing (default 3, median taken)
#   SKIP_FOAM=1 / SKIP_GMSH=1          # leave a tool out (blockMesh needs ~1.2 GB per 1M cells)
#
# Every timing is a whole process, wall clock (bash EPOCHREALTIME around
# `/usr/bin/time -v`, which gives the peak RSS). For Gmsh the table also
# shows the mesh+write time measured inside the Python process (without
# interpreter start-up and `import gmsh`); the ratio uses that in-process
# time, which favours Gmsh. blk always fsyncs its output (atomic write), so
# `dd conv=fdatasync` is the comparable write-bandwidth limit; plain `dd`
# (page cache only) is shown too. Scratch files live under /tmp and are
# removed at the end.
set -euo pipefail

SIZE=1m
case "${1:-}" in
  "") ;;
  --10m) SIZE=10m ;;
  --1m) SIZE=1m ;;
  *) echo "usage: $0 [--1m|--10m]" >&2; exit 2 ;;
esac
REPS=${REPS:-3}
TARGET=1000000
[ "$SIZE" = 10m ] && TARGET=10000000

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PY=${PYTHON:-python3}

# --- tools ------------------------------------------------------------------
if ! [ -x /usr/bin/time ]; then
  echo "installing the Debian 'time' package (for /usr/bin/time -v)" >&2
  if [ "$(id -u)" = 0 ]; then apt-get install -y -q time >/dev/null || { apt-get update -q && apt-get install -y -q time >/dev/null; }
  else sudo apt-get install -y -q time >/dev/null; fi
fi
echo "building blk (release) ..." >&2
cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
BLK="$ROOT/target/release/blk"
# shellcheck source=../scripts/ci/openfoam-env.sh
. "$ROOT/scripts/ci/openfoam-env.sh"
HAVE_GMSH=0
[ "${SKIP_GMSH:-0}" = 1 ] || { "$PY" -c 'import gmsh' 2>/dev/null && HAVE_GMSH=1; }
[ "${SKIP_FOAM:-0}" = 1 ] && OPENFOAM_ENV_OK=0

SCRATCH=$(mktemp -d /tmp/blk-large-mesh.XXXXXX)
trap 'rm -rf "$SCRATCH"' EXIT
cd "$SCRATCH"

# --- sizes ------------------------------------------------------------------
# pair template with all six internal numbers equal to k: 8 k^2 elements
K=$(awk -v t="$TARGET" 'BEGIN { printf "%d", sqrt(t / 8) + 0.5 }')
# a square k x k grid for Gmsh and blockMesh with about as many cells
S=$(awk -v t="$TARGET" 'BEGIN { printf "%d", sqrt(t) + 0.5 }')
GRID_CELLS=$((S * S))

recipe() { # recipe FILE STATEMENT
  {
    echo 'block B = quad((0, 0), (1, 0), (1, 1), (0, 1))'
    echo "refine B with pair(n = [$K, $K, $K, $K, $K, $K])"
    echo "$2"
  } >"$1"
}
recipe gen.blk 'print [B.elements, B.nodes, B.min_element_angle]'
recipe msh.blk 'write B "mesh.msh" binary'
recipe vtu.blk 'write B "mesh.vtu"'

read -r BLK_CELLS BLK_NODES < <("$BLK" run gen.blk --out out | tr -d '[],' | awk '{ print $1, $2 }')
ARRAY_BYTES=$(( (BLK_NODES + BLK_CELLS) * 16 ))

# --- measurement helpers ----------------------------------------------------
median() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

# run_timed NAME CMD... : REPS runs; sets T_<NAME> (median s) and M_<NAME> (median peak RSS MB)
run_timed() {
  local name=$1; shift
  local ts=() ms=() i t0 t1 rss
  for ((i = 0; i < REPS; i++)); do
    t0=$EPOCHREALTIME
    /usr/bin/time -v -o "time.$name.txt" "$@" >"log.$name.txt" 2>&1
    t1=$EPOCHREALTIME
    ts+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }')")
    rss=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "time.$name.txt")
    ms+=("$(awk -v k="$rss" 'BEGIN { printf "%.1f", k / 1024 }')")
  done
  printf -v "T_$name" '%s' "$(printf '%s\n' "${ts[@]}" | median)"
  printf -v "M_$name" '%s' "$(printf '%s\n' "${ms[@]}" | median)"
  echo "  $name: times ${ts[*]} s, peak RSS ${ms[*]} MB" >&2
}
mb() { awk -v b="$1" 'BEGIN { printf "%.1f", b / 1048576 }'; }
fsize() { stat -c %s "$1"; }

echo "blk: pair n = [$K x6] -> $BLK_CELLS cells, $BLK_NODES nodes; grid ${S}x$S = $GRID_CELLS cells; $REPS reps" >&2

# --- blk --------------------------------------------------------------------
run_timed blk_gen "$BLK" run gen.blk --out out
run_timed blk_msh "$BLK" run msh.blk --out out
F_blk_msh=$(fsize out/mesh.msh)
run_timed blk_vtu "$BLK" run vtu.blk --out out
F_blk_vtu=$(fsize out/mesh.vtu)
rm -rf out

# --- Gmsh -------------------------------------------------------------------
cat >gmsh_quads.py <<'EOF'
import sys, time
import gmsh
s, path = int(sys.argv[1]), sys.argv[2]
gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setNumber("Mesh.Binary", 1)
gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
t0 = time.perf_counter()
g = gmsh.model.geo
p = [g.addPoint(x, y, 0) for x, y in [(0, 0), (1, 0), (1, 1), (0, 1)]]
l = [g.addLine(p[i], p[(i + 1) % 4]) for i in range(4)]
surf = g.addPlaneSurface([g.addCurveLoop(l)])
g.synchronize()
for c in l:
    gmsh.model.mesh.setTransfiniteCurve(c, s + 1)
gmsh.model.mesh.setTransfiniteSurface(surf)
gmsh.model.mesh.setRecombine(2, surf)
gmsh.model.mesh.generate(2)
t1 = time.perf_counter()
gmsh.write(path)
t2 = time.perf_counter()
types, tags, _ = gmsh.model.mesh.getElements(2)
quads = sum(len(t) for t in tags)
gmsh.finalize()
print(f"gmsh_inproc {t2 - t0:.4f} mesh {t1 - t0:.4f} write {t2 - t1:.4f} quads {quads}")
EOF
if [ "$HAVE_GMSH" = 1 ]; then
  run_timed gmsh "$PY" gmsh_quads.py "$S" gmsh.msh
  # in-process mesh+write time: median over REPS extra runs of the script
  gin=()
  for ((i = 0; i < REPS; i++)); do
    gin+=("$("$PY" gmsh_quads.py "$S" gmsh.msh | awk '{ print $2 }')")
  done
  T_gmsh_in=$(printf '%s\n' "${gin[@]}" | median)
  echo "  gmsh in-process mesh+write: ${gin[*]} s" >&2
  F_gmsh=$(fsize gmsh.msh)
  rm -f gmsh.msh
else
  echo "Gmsh skipped (SKIP_GMSH=1 or no gmsh python module)" >&2
fi

# --- OpenFOAM blockMesh -----------------------------------------------------
foam_header() { # foam_header CLASS OBJECT
  printf 'FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       %s;\n    object      %s;\n}\n' "$1" "$2"
}
if [ "${OPENFOAM_ENV_OK:-0}" = 1 ]; then
  mkdir -p foam/system
  { foam_header dictionary controlDict
    printf 'startTime 0;\nendTime 1;\ndeltaT 1;\nwriteInterval 1;\nwriteFormat binary;\nwriteCompression off;\n'
  } >foam/system/controlDict
  { foam_header dictionary blockMeshDict
    cat <<EOF
scale 1;
vertices
(
    (0 0 0) (1 0 0) (1 1 0) (0 1 0)
    (0 0 0.1) (1 0 0.1) (1 1 0.1) (0 1 0.1)
);
blocks
(
    hex (0 1 2 3 4 5 6 7) ($S $S 1) simpleGrading (1 1 1)
);
edges ();
boundary
(
    walls { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) ); }
    frontAndBack { type empty; faces ( (0 3 2 1) (4 5 6 7) ); }
);
EOF
  } >foam/system/blockMeshDict
  run_timed foam blockMesh -case foam
  F_foam=$(du -sb foam/constant/polyMesh | awk '{ print $1 }')
  rm -rf foam
else
  echo "blockMesh skipped (SKIP_FOAM=1 or OpenFOAM not usable)" >&2
fi

# --- dd: the write-bandwidth limit for blk's .msh size ----------------------
DD_COUNT=$(( (F_blk_msh + 1048575) / 1048576 ))
run_timed dd_sync dd if=/dev/zero of=dd.bin bs=1M count="$DD_COUNT" conv=fdatasync
run_timed dd_cache dd if=/dev/zero of=dd.bin bs=1M count="$DD_COUNT"
F_dd=$(fsize dd.bin)
rm -f dd.bin

# --- table --------------------------------------------------------------------
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
BOUND_MB=$(awk -v b="$ARRAY_BYTES" 'BEGIN { printf "%.1f", 1.5 * b / 1048576 }')
echo
echo "date $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, median of $REPS"
echo "blk node+cell arrays: $(mb "$ARRAY_BYTES") MB (16 B/node + 16 B/cell); 1.5x bound: $BOUND_MB MB"
echo
printf '| %-30s | %10s | %8s | %12s | %8s | %12s |\n' tool cells seconds "peak RSS MB" "file MB" "s / blk msh"
printf '|%s|%s|%s|%s|%s|%s|\n' "$(printf -- '-%.0s' {1..32})" "$(printf -- '-%.0s' {1..12})" "$(printf -- '-%.0s' {1..10})" "$(printf -- '-%.0s' {1..14})" "$(printf -- '-%.0s' {1..10})" "$(printf -- '-%.0s' {1..14})"
row() { printf '| %-30s | %10s | %8s | %12s | %8s | %12s |\n' "$@"; }
row "blk generate (no write)" "$BLK_CELLS" "$T_blk_gen" "$M_blk_gen" - "$(ratio "$T_blk_gen" "$T_blk_msh")"
row "blk .msh binary" "$BLK_CELLS" "$T_blk_msh" "$M_blk_msh" "$(mb "$F_blk_msh")" 1.00
row "blk .vtu (appended raw)" "$BLK_CELLS" "$T_blk_vtu" "$M_blk_vtu" "$(mb "$F_blk_vtu")" "$(ratio "$T_blk_vtu" "$T_blk_msh")"
if [ "$HAVE_GMSH" = 1 ]; then
  row "Gmsh mesh+write (in-process)" "$GRID_CELLS" "$T_gmsh_in" - "$(mb "$F_gmsh")" "$(ratio "$T_gmsh_in" "$T_blk_msh")"
  row "Gmsh python process" "$GRID_CELLS" "$T_gmsh" "$M_gmsh" "$(mb "$F_gmsh")" "$(ratio "$T_gmsh" "$T_blk_msh")"
fi
if [ "${OPENFOAM_ENV_OK:-0}" = 1 ]; then
  row "blockMesh binary" "$GRID_CELLS" "$T_foam" "$M_foam" "$(mb "$F_foam")" "$(ratio "$T_foam" "$T_blk_msh")"
fi
row "dd conv=fdatasync" - "$T_dd_sync" "$M_dd_sync" "$(mb "$F_dd")" "$(ratio "$T_dd_sync" "$T_blk_msh")"
row "dd (page cache)" - "$T_dd_cache" "$M_dd_cache" "$(mb "$F_dd")" "$(ratio "$T_dd_cache" "$T_blk_msh")"
echo
[ "$HAVE_GMSH" = 1 ] && echo "Gmsh (in-process) / blk msh: $(ratio "$T_gmsh_in" "$T_blk_msh")x   (target >= 10)"
[ "${OPENFOAM_ENV_OK:-0}" = 1 ] && echo "blockMesh / blk msh:         $(ratio "$T_foam" "$T_blk_msh")x"
echo "blk msh / dd fdatasync:      $(ratio "$T_blk_msh" "$T_dd_sync")x   (target <= 2)"
echo "blk msh / dd page cache:     $(ratio "$T_blk_msh" "$T_dd_cache")x"
echo "blk peak RSS / arrays:       msh $(ratio "$M_blk_msh" "$(mb "$ARRAY_BYTES")")x, vtu $(ratio "$M_blk_vtu" "$(mb "$ARRAY_BYTES")")x   (target <= 1.5)"
