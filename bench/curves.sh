#!/usr/bin/env bash
# The cost of curved edges (issue 15): scripts/airfoil.blk scaled to about
# 1M cells (every division number × K, default 11) and written to binary
# .msh, against the same blocking with every curve made straight (the
# splines and arcs replaced by straight edges with the same distributions);
# and the nodes/s of spline and polyline edges alone: a 2D block whose
# edge 0 is a spline (polyline) through 40 points with N nodes, against a
# straight one.
# Whole processes, wall clock, median of REPS (default 3).
#   bash bench/curves.sh [K] [N]
set -euo pipefail
K=${1:-11}
N=${2:-1000000}
REPS=${REPS:-3}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
BLK="$ROOT/target/release/blk"
W=$(mktemp -d /tmp/blk-curves.XXXXXX)
trap 'rm -rf "$W"' EXIT
cp -r "$ROOT/scripts/data" "$W/"
python3 - "$ROOT/scripts/airfoil.blk" "$W" "$K" "$N" <<'PY'
import re, sys, math
src, out, k, n = open(sys.argv[1]).read(), sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
src = re.sub(r"divisions \[([0-9, ]+)\]",
             lambda m: "divisions [" + ", ".join(str(int(x) * k) for x in m.group(1).split(",")) + "]", src)
body = [l for l in src.splitlines() if not l.startswith(("write ", "print ", "boundary \"frontAndBack", "block S ="))]
curved = "\n".join(body) + '\nprint mesh\nwrite mesh "airfoil.msh" binary\n'
straight = re.sub(r'spline\(points\("[^"]*", from = \d+, to = \d+\)(, )?', "graded(", curved)
straight = straight.replace("graded()", "uniform()")
straight = re.sub(r"arc\(centre = c\)", "uniform()", straight)
straight = re.sub(r"arc\(\([^)]*\)\)", "uniform()", straight)
assert "= spline(" not in straight and "= arc(" not in straight, straight
open(f"{out}/curved.blk", "w").write(curved)
open(f"{out}/straight.blk", "w").write(straight)
pts = ", ".join(f"({(i + 1) / 41:.6f}, {-0.2 * math.sin(math.pi * (i + 1) / 41):.6f}, 0)" for i in range(40))
pts = ", ".join(f"({(i + 1) / 41:.6f}, {-0.2 * math.sin(math.pi * (i + 1) / 41):.6f})" for i in range(40))
for name, edge in [("spline", f"spline([{pts}])"), ("polyline", f"polyline([{pts}])"), ("line", "uniform()")]:
    open(f"{out}/{name}.blk", "w").write(
        f"block A = quad((0, 0), (1, 0), (1, 1), (0, 1)) divisions [{n}, 1, {n}, 1]\n"
        f"edge A[0] = {edge}\nwrite A \"{name}.msh\" binary\n")
PY
# the same template numbers in both airfoils (choose's work depends on the
# geometry): the curved run's choices, given as n = […]
"$BLK" run "$W/curved.blk" --out "$W" | sed -n 's/^  \([A-Z]*\): pair_apart (\(corner = [0-9]*\)\(, mirror\)\{0,1\}), N = .*, n = \(\[[0-9, ]*\]\).*/\1|\2|\3|\4/p' > "$W/choices"
python3 - "$W" <<'PY'
import sys
w = sys.argv[1]
ch = [l.strip().split("|") for l in open(f"{w}/choices") if l.strip()]
assert ch, "no choices"
for f in ("curved", "straight"):
    s = open(f"{w}/{f}.blk").read()
    for name, corner, mirror, n in ch:
        m = ", mirror = true" if mirror else ""
        s = s.replace(f"refine {name} with pair_apart(choose = max_min_angle)", f"refine {name} with pair_apart(n = {n}, {corner}{m})")
    assert "choose" not in s.split("#")[0] or "choose =" not in s, s
    open(f"{w}/{f}.blk", "w").write(s)
PY
cd "$W"
source "$ROOT/bench/lib.sh"
echo "airfoil × $K (curved vs straight), then a block edge of $N nodes:" >&2
run_timed curved "$BLK" run curved.blk --out .
run_timed straight "$BLK" run straight.blk --out .
run_timed spline "$BLK" run spline.blk --out .
run_timed polyline "$BLK" run polyline.blk --out .
run_timed line "$BLK" run line.blk --out .
cells=$("$BLK" run curved.blk --out . >/dev/null && python3 -c "import meshio; print(len(meshio.read('airfoil.msh').cells_dict['quad']))")
awk -v c="$T_curved" -v s="$T_straight" -v sp="$T_spline" -v pl="$T_polyline" -v l="$T_line" -v n="$N" -v cells="$cells" 'BEGIN {
  printf "airfoil, %d cells: curved %.3f s, straight %.3f s: curves add %.1f %%\n", cells, c, s, 100 * (c - s) / s
  printf "block edge of %d nodes: spline %.3f s, polyline %.3f s, straight %.3f s\n", n, sp, pl, l
  printf "spline nodes/s (over the straight run): %.3g; polyline: %.3g\n", n / (sp - l), n / (pl - l)
}'
