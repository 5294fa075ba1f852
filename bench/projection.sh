#!/usr/bin/env bash
# The cost of projection (issue 15), whole processes, medians of REPS
# (default 3): a 2D block edge of N nodes projected onto a circle against
# the same edge as an arc about the centre and straight; and a box whose
# top face of P × P cells is projected onto a sphere, onto an STL of the
# sphere (an icosphere of 20,480 triangles) and left flat.
#   bash bench/projection.sh [N] [P]
set -euo pipefail
N=${1:-1000000}
P=${2:-1000}
REPS=${REPS:-3}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cargo build --release --quiet --manifest-path "$ROOT/Cargo.toml"
BLK="$ROOT/target/release/blk"
W=$(mktemp -d /tmp/blk-projection.XXXXXX)
trap 'rm -rf "$W"' EXIT
python3 - "$W" "$N" "$P" <<'PY'
import sys, math
w, n, p = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
quad = "let r = 0.5 * sqrt(2) / 2\nblock A = quad((r, -r), (1.5, -1.5), (1.5, 1.5), (r, r)) divisions [1, %d, 1, %d]\n" % (n, n)
for name, edge in [("circle", "project(circle((0, 0), 0.5))"), ("arc", "arc(centre = (0, 0))"), ("line", "uniform()")]:
    open(f"{w}/{name}.blk", "w").write(quad + f"edge A[3] = {edge}\nwrite A \"{name}.msh\" binary\n")
# an icosphere of radius 3 about (0.5, 0.5, -2), 20,480 triangles
t = (1 + 5 ** 0.5) / 2
v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
def unit(a):
    l = math.sqrt(sum(x * x for x in a)); return tuple(x / l for x in a)
v = [unit(a) for a in v]
f = [(0,11,5),(0,5,1),(0,1,7),(0,7,10),(0,10,11),(1,5,9),(5,11,4),(11,10,2),(10,7,6),(7,1,8),(3,9,4),(3,4,2),(3,2,6),(3,6,8),(3,8,9),(4,9,5),(2,4,11),(6,2,10),(8,6,7),(9,8,1)]
tris = [tuple(v[i] for i in t) for t in f]
for _ in range(5):
    nxt = []
    for a, b, c in tris:
        ab, bc, ca = (unit(tuple(x + y for x, y in zip(a, b))), unit(tuple(x + y for x, y in zip(b, c))), unit(tuple(x + y for x, y in zip(c, a))))
        nxt += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    tris = nxt
R, C = 3.0, (0.5, 0.5, -2.0)
with open(f"{w}/dome.stl", "w") as o:
    o.write("solid dome\n")
    for tri in tris:
        o.write("facet normal 0 0 0\nouter loop\n")
        for q in tri:
            o.write("vertex %r %r %r\n" % tuple(C[i] + R * q[i] for i in range(3)))
        o.write("endloop\nendfacet\n")
    o.write("endsolid dome\n")
box = f"block H = box((0, 0, 0), (1, 1, 1)) divisions [{p}, {p}, 1]\n"
# corners on the dome: the box's top corners lifted onto the sphere (and onto the STL)
for name, surf in [("sphere", "sphere((0.5, 0.5, -2), 3)"), ("stl", 'surface("dome.stl")'), ("flat", None)]:
    if surf is None:
        s = box
    else:
        s = f"let S = {surf}\n"
        tops = [(0, 0), (1, 0), (1, 1), (0, 1)]
        lo = ", ".join("(%d, %d, 0)" % c for c in tops)
        hi = ", ".join("project((%d, %d, 1), S)" % c for c in tops)
        s += f"block H = hex({lo}, {hi}) divisions [{p}, {p}, 1]\nface H[5] = project(S)\n"
    open(f"{w}/{name}.blk", "w").write(s + f"write H \"{name}.vtu\"\n")
PY
cd "$W"
source "$ROOT/bench/lib.sh"
echo "an edge of $N nodes (circle, arc, straight), then a face of $P × $P cells (sphere, STL, flat):" >&2
for r in circle arc line sphere stl flat; do run_timed "$r" "$BLK" run "$r.blk" --out .; done
awk -v c="$T_circle" -v a="$T_arc" -v l="$T_line" -v s="$T_sphere" -v t="$T_stl" -v f="$T_flat" -v n="$N" -v p="$P" 'BEGIN {
  printf "edge of %d nodes: projected %.3f s, arc %.3f s, straight %.3f s: %.3g projected nodes/s (over the straight run)\n", n, c, a, l, n / (c - l)
  q = (p + 1) * (p + 1)
  printf "face of %d nodes: sphere %.3f s, STL %.3f s, flat %.3f s: %.3g sphere and %.3g STL face nodes/s (over the flat run)\n", q, s, t, f, q / (s - f), q / (t - f)
}'
